"""Render every expression preset of a scene into a labelled grid (python -m benchmarks.render_expressions).

    python -m benchmarks.render_expressions tests/scenes/makehuman.yaml docs/images/expressions_makehuman.png \\
        --size 320 --distance 0.65 --target nose_tip
"""

from __future__ import annotations

import argparse
from pathlib import Path

from engine.gl.context import use_headless

use_headless(True)


def main(argv: list[str] | None = None) -> int:
    from PIL import Image, ImageDraw

    from engine.ecs.runtime import make_app
    from engine.ecs.world import apply_face, camera
    from engine.gl.context import create_window
    from engine.gl.offscreen import render_offscreen
    from engine.gl.systems import add_gl_systems
    from engine.scene.build import load_scene

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--size", type=int, default=320)
    ap.add_argument("--yaw", type=float, default=15.0)
    ap.add_argument("--distance", type=float, default=None, help="camera distance in head sizes")
    ap.add_argument("--target", default="", help="landmark the camera looks at (default: the scene's target)")
    ap.add_argument("--only", default="", help="comma-separated expressions (default: all, after neutral)")
    args = ap.parse_args(argv)
    window = create_window(16, 16, visible=False)
    scene = load_scene(args.scene)
    app = make_app(scene)
    add_gl_systems(app)
    cam = camera()
    cam.yaw = args.yaw
    if args.distance:
        cam.distance = args.distance
    if args.target:
        import numpy as np

        cam.target = np.asarray(scene.spec.landmarks[args.target], dtype=np.float64)
    names = [n for n in args.only.split(",") if n] or ["neutral", *scene.spec.facs.expressions]
    tiles = []
    for name in names:
        apply_face(scene.spec.facs, {} if name == "neutral" else {name: 1.0})
        img = Image.fromarray(render_offscreen(app, args.size, args.size)[..., :3])
        ImageDraw.Draw(img).text((8, 6), name, fill=(255, 255, 255))
        tiles.append(img)
    cols = min(4, len(tiles))
    rows = (len(tiles) + cols - 1) // cols
    grid = Image.new("RGB", (cols * args.size, rows * args.size), (40, 42, 46))
    for i, tile in enumerate(tiles):
        grid.paste(tile, ((i % cols) * args.size, (i // cols) * args.size))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    grid.save(args.out)
    window.close()
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
