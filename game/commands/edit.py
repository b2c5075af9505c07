"""``mimika edit``: the editor window on a scene (the default command)."""

from __future__ import annotations

import argparse
from pathlib import Path

from engine.core.errors import UsageError
from game import DEFAULT_SCENE
from game.options import add_view_options, load_scene_reporting, parse_size, parse_view


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    edit = sub.add_parser("edit", parents=[common, plugins], help="open the editor window (the default command)")
    edit.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML (default: bundled head)")
    edit.add_argument("--size", default="1280x720", help="window size WxH (default 1280x720)")
    edit.add_argument("--screenshots", default="screenshots", help="folder for P screenshots")
    edit.add_argument("--faces", default="expressions.yaml", help="YAML file F5 saves faces into")
    add_view_options(edit)
    edit.add_argument("--animate", metavar="TIMELINE.yaml", help="play a key-frame timeline in the window, looping")
    edit.add_argument("--antialias", choices=("auto", "msaa", "fxaa", "none"), default="auto",
                      help="edge smoothing: auto = 4x MSAA on a GPU, FXAA on a software renderer (default auto)")
    edit.add_argument("--say", metavar="TEXT", help="a line the face speaks, with sound, on F12 (docs/speech.md)")
    edit.add_argument("--frames", type=int, default=0, metavar="N",
                      help="draw exactly N frames, then quit and print 'N frames, S s, F fps' (measuring)")
    edit.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from game.keymap import reserved

    width, height = parse_size(args.size)
    scene = load_scene_reporting(args.scene, reserved())
    view = parse_view(args, scene)
    timeline = None
    if args.animate is not None:
        if not Path(args.animate).is_file():
            raise UsageError(f"file '{args.animate}' not found", "--animate")
        from engine.face.animation import Timeline

        timeline = Timeline.load(args.animate, scene.spec.facs)
    from game.editor import run_editor

    return run_editor(scene, width, height, Path(args.screenshots), frames=args.frames, trust=args.trust,
                      plugins=not args.no_plugins, faces_file=Path(args.faces), view=view,
                      timeline=timeline, antialias=args.antialias, say=args.say)
