"""The ``mimika`` command: edit, check, render, head.

Every user-facing failure prints ``mimika: file:line: message`` (or ``--option: message``) and exits 2 with
no traceback; ``--debug`` shows one.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import traceback
from collections.abc import Callable
from pathlib import Path

from engine.errors import MimikaError, UsageError
from game import DEFAULT_SCENE

EXIT_USAGE = 2
MAX_SIZE = 8192


def parse_size(text: str) -> tuple[int, int]:
    parts = text.lower().split("x")
    try:
        width, height = (int(p) for p in parts)
    except ValueError:
        raise UsageError(f"expected WIDTHxHEIGHT such as 800x600, got '{text}'", "--size") from None
    if not (16 <= width <= MAX_SIZE and 16 <= height <= MAX_SIZE):
        raise UsageError(f"width and height must be between 16 and {MAX_SIZE} pixels, got '{text}'", "--size")
    return width, height


def parse_number(text: str, option: str, low: float = -math.inf, high: float = math.inf) -> float:
    try:
        value = float(text)
    except ValueError:
        raise UsageError(f"expected a number, got '{text}'", option) from None
    if not math.isfinite(value):
        raise UsageError(f"expected a finite number, got '{text}'", option)
    if not low <= value <= high:
        raise UsageError(f"must be between {low:g} and {high:g}, got {value:g}", option)
    return value


def parse_assignment(text: str, option: str) -> tuple[str, float]:
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise UsageError(f"expected NAME=VALUE, got '{text}'", option)
    return name.strip(), parse_number(value, f"{option} {name.strip()}")


def check_output(path: Path, option: str = "--out", suffixes: tuple[str, ...] = (".png", ".jpg", ".jpeg")) -> None:
    if path.suffix.lower() not in suffixes:
        raise UsageError(f"the file name must end in {', '.join(suffixes)}, got '{path}'", option)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise UsageError(f"folder '{folder}' does not exist", option)
    if not os.access(folder, os.W_OK):
        raise UsageError(f"folder '{folder}' is not writable", option)


# -- commands ---------------------------------------------------------------------------------------------------

def cmd_check(args: argparse.Namespace) -> int:
    from engine.scene import load_scene
    from game.keymap import reserved

    scene = load_scene(args.scene, reserved())
    for warning in scene.warnings:
        print(f"mimika: warning: {warning}", file=sys.stderr)
    spec = scene.spec
    print(f"{spec.path}: valid — {len(scene.mesh.rest)} positions, {len(scene.mesh.vertex_pos)} render vertices, "
          f"{len(scene.mesh.triangles)} triangles, {len(spec.deformers)} zones/muscles")
    for d, basis in zip(spec.deformers, scene.bases, strict=True):
        keys = "/".join(k for k in (d.increase, d.decrease) if k) or "-"
        print(f"  {d.section[:-1]:<6} {d.name:<20} {d.type:<10} {basis.count:>6} vertices  keys {keys}")
    facs = spec.facs
    if facs.action_units or facs.expressions:
        print(f"  {len(facs.action_units)} action units, {len(facs.expressions)} expressions:")
        for line in facs.describe():
            print(f"    {line}")
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    width, height = parse_size(args.size)
    yaw = parse_number(args.yaw, "--yaw", -3600, 3600) if args.yaw is not None else None
    pitch = parse_number(args.pitch, "--pitch", -89, 89) if args.pitch is not None else None
    if not 1 <= args.frames <= 100_000:
        raise UsageError(f"must be between 1 and 100000, got {args.frames}", "--frames")
    assignments = [parse_assignment(text, "--set") for text in args.set]
    out = Path(args.out)
    clip = out.suffix.lower() in (".gif", ".mp4")
    if clip or args.turntable:
        from game.animate import check_clip

        check_clip(args, out, clip)
    elif args.animate is None:
        check_output(out)
    else:
        from game.faces import check_pattern

        check_pattern(args.out)

    from engine.scene import load_scene
    from game.keymap import reserved

    scene = load_scene(args.scene, reserved())
    for warning in scene.warnings:
        print(f"mimika: warning: {warning}", file=sys.stderr)

    from engine.gl.context import use_headless

    use_headless(True)
    from engine.components import RenderSettings
    from engine.gl.context import create_window
    from engine.gl.systems import add_gl_systems
    from engine.runtime import make_app, render_offscreen
    from engine.world import camera, set_contraction
    from engine.yamlio import atomic_write_bytes
    from game.screenshots import encode

    window = create_window(16, 16, visible=False, samples=0)
    try:
        app = make_app(scene)
        add_gl_systems(app)
        from engine.plugins import add_plugins

        add_plugins(app, scene.spec.path, scene.spec.systems, trust=args.trust, entry_points=not args.no_plugins)
        from game.faces import face_terms, pose

        faces = face_terms(args.expression, args.au, scene.spec.facs)
        if faces:
            pose(scene.spec.facs, faces)
        for name, value in assignments:
            spec = scene.spec.deformer(name)
            if spec is not None and not spec.range[0] <= value <= spec.range[1]:
                raise UsageError(f"{value:g} is outside the range [{spec.range[0]:g}, {spec.range[1]:g}] of "
                                 f"'{name}'", "--set")
            set_contraction(name, value)
        cam = camera()
        if yaw is not None:
            cam.yaw = yaw
        if pitch is not None:
            cam.pitch = pitch
        settings = app.get(RenderSettings)
        settings.mode = args.mode
        settings.show_zones = args.zones
        if clip or args.turntable:
            from game.animate import render_command_clip

            print(render_command_clip(app, args, (width, height),
                                      lambda: ((pose(scene.spec.facs, faces) if faces else None),
                                               [set_contraction(n, v) for n, v in assignments])))
            app.stop()
            return 0
        if args.animate is not None:
            from game.faces import render_animation

            count = render_animation(app, scene.spec.facs, args.animate, args.out, width, height, args.samples,
                                     faces, assignments)
            app.stop()
            print(f"wrote {count} frames to {args.out}")
            return 0
        pixels = render_offscreen(app, width, height, frames=args.frames, samples=args.samples)
        try:
            atomic_write_bytes(out, encode(pixels, out.suffix))
        except OSError as exc:
            raise UsageError(f"cannot write '{out}': {exc.strerror}", "--out") from None
        app.stop()
    finally:
        window.close()
    print(f"wrote {out} ({width}x{height})")
    return 0


def cmd_edit(args: argparse.Namespace) -> int:
    from engine.scene import load_scene
    from game.keymap import reserved

    scene = load_scene(args.scene, reserved())
    for warning in scene.warnings:
        print(f"mimika: warning: {warning}", file=sys.stderr)
    from game.editor import run_editor

    width, height = parse_size(args.size)
    return run_editor(scene, width, height, Path(args.screenshots), frames=args.frames, trust=args.trust,
                      plugins=not args.no_plugins, faces_file=Path(args.faces))


def cmd_head(args: argparse.Namespace) -> int:
    import game.head

    return game.head.main(args.rest)


# -- argument parsing -------------------------------------------------------------------------------------------

class _Parser(argparse.ArgumentParser):
    """argparse exits 2 on bad usage already; this keeps its message on one 'mimika:' line."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        print(f"mimika: {message}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE)


def build_parser() -> argparse.ArgumentParser:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--debug", action="store_true", help="show tracebacks for errors")
    plugins = argparse.ArgumentParser(add_help=False)
    plugins.add_argument("--trust", action="store_true",
                         help="run the plugin systems the scene names (scene files cannot run code otherwise)")
    plugins.add_argument("--no-plugins", action="store_true", help="do not load installed plugin systems")
    parser = _Parser(prog="mimika", description="A muscle-driven facial-expression editor.", parents=[common])
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)

    edit = sub.add_parser("edit", parents=[common, plugins], help="open the editor window (the default command)")
    edit.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML (default: bundled head)")
    edit.add_argument("--size", default="1280x720", help="window size WxH (default 1280x720)")
    edit.add_argument("--screenshots", default="screenshots", help="folder for P screenshots")
    edit.add_argument("--faces", default="expressions.yaml", help="YAML file F5 saves faces into")
    edit.add_argument("--frames", type=int, default=0, help=argparse.SUPPRESS)  # tests: quit after N frames
    edit.set_defaults(func=cmd_edit)

    check = sub.add_parser("check", parents=[common], help="validate a scene and list its zones and muscles")
    check.add_argument("scene", help="scene YAML")
    check.set_defaults(func=cmd_check)

    render = sub.add_parser("render", parents=[common, plugins], help="render an image without a window")
    render.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML")
    render.add_argument("--out", required=True, help="output .png or .jpg; with --animate/--turntable also .gif, .mp4")
    render.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="contraction of a zone or muscle (repeatable)")
    render.add_argument("--size", default="800x800", help="image size WxH (default 800x800)")
    render.add_argument("--mode", choices=("textured", "wireframe", "clay"), default="textured")
    render.add_argument("--zones", action="store_true", help="draw the zones as translucent overlays")
    render.add_argument("--yaw", help="camera yaw in degrees (positive: toward the head's left side)")
    render.add_argument("--pitch", help="camera pitch in degrees (positive: from above)")
    render.add_argument("--frames", type=int, default=1, help="frames of the systems to run before capturing")
    render.add_argument("--samples", type=int, choices=(0, 2, 4, 8), default=4, help="multisampling")
    render.add_argument("--expression", action="append", default=[], metavar="NAME[=I]",
                        help="an expression preset of the scene, intensity I (default 1; repeatable)")
    render.add_argument("--au", action="append", default=[], metavar="AU[=I]",
                        help="a FACS action unit, e.g. AU12=0.8, AU12L for one side (repeatable)")
    render.add_argument("--animate", metavar="TIMELINE.yaml",
                        help="render a key-frame timeline; --out is then a pattern such as frames/f_%%04d.png")
    render.add_argument("--turntable", action="store_true",
                        help="turn the camera once around the head (over the timeline, or 4 s without one)")
    render.add_argument("--fps", help="frames per second of a clip (default: the timeline's, else 30)")
    render.set_defaults(func=cmd_render)

    head = sub.add_parser("head", parents=[common], help="regenerate the bundled parametric head",
                          add_help=False)
    head.add_argument("rest", nargs=argparse.REMAINDER)
    head.set_defaults(func=cmd_head)

    from game import dataset, export  # their options live with them (docs/export.md)

    export.add_parser(sub, [common], str(DEFAULT_SCENE))
    dataset.add_parser(sub, [common], str(DEFAULT_SCENE))
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0].startswith("-") and argv[0] not in ("-h", "--help"):
        argv = ["edit", *argv]
    if argv[0] == "head":  # argparse's REMAINDER drops a leading option (`head --check`): hand over directly
        import game.head

        return game.head.main(argv[1:])
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        args = parser.parse_args(["edit"])
    func: Callable[[argparse.Namespace], int] = args.func
    try:
        return func(args)
    except MimikaError as exc:
        if args.debug:
            traceback.print_exc()
        print(f"mimika: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `mimika check … | head`: the reader left; not an error worth a traceback
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
