"""``mimika render``: an image, an image sequence, a GIF or an MP4 of a scene without a window."""

from __future__ import annotations

import argparse
from pathlib import Path

from engine.core.errors import UsageError
from game import DEFAULT_SCENE
from game.options import (
    add_view_options,
    check_output,
    check_pattern,
    load_scene_reporting,
    parse_assignment,
    parse_size,
    parse_view,
)


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    render = sub.add_parser("render", parents=[common, plugins], help="render an image without a window")
    render.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML")
    render.add_argument("--out", required=True, help="output .png or .jpg; with --animate/--turntable also .gif, .mp4")
    render.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="contraction of a zone or muscle (repeatable)")
    render.add_argument("--size", default="800x800", help="image size WxH (default 800x800)")
    render.add_argument("--mode", choices=("textured", "wireframe", "clay"), default="textured")
    render.add_argument("--zones", action="store_true", help="draw the zones as translucent overlays")
    add_view_options(render)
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
    render.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    width, height = parse_size(args.size)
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
        check_pattern(args.out)

    from game.keymap import reserved

    scene = load_scene_reporting(args.scene, reserved())
    view = parse_view(args, scene)

    from game.headless import command_app

    with command_app(scene, args.trust, not args.no_plugins) as app:
        from engine.core.yamlio import atomic_write_bytes
        from engine.ecs.components import RenderSettings
        from engine.ecs.world import camera, set_contraction
        from engine.gl.offscreen import render_offscreen
        from game.faces import face_terms, pose
        from game.screenshots import encode

        faces = face_terms(args.expression, args.au, scene.spec.facs)
        if faces:
            pose(scene.spec.facs, faces)
        for name, value in assignments:
            spec = scene.spec.deformer(name)
            if spec is not None and not spec.range[0] <= value <= spec.range[1]:
                raise UsageError(f"{value:g} is outside the range [{spec.range[0]:g}, {spec.range[1]:g}] of "
                                 f"'{name}'", "--set")
            set_contraction(name, value, "--set")
        settings = app.get(RenderSettings)
        view.apply(camera(), settings)
        settings.mode = args.mode
        settings.show_zones = args.zones
        if clip or args.turntable:
            from game.animate import render_command_clip

            print(render_command_clip(app, args, (width, height),
                                      lambda: ((pose(scene.spec.facs, faces) if faces else None),
                                               [set_contraction(n, v, "--set") for n, v in assignments])))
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
    print(f"wrote {out} ({width}x{height})")
    return 0
