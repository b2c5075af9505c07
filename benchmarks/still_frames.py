"""Figure 6: a face that holds still is deformed once, not every frame (engine/gl/renderer.py).

Every frame draws positions that transform feedback deformed into a buffer with one run of the muscle loop per
vertex, and the normals a second pass made of them. When no contraction changed since the last frame (the camera
turns, the editor redraws for a key or the mouse) neither pass runs again. Synthetic heads (benchmarks/synthetic.py),
32 muscles, clay mode, 1280×720 offscreen, no MSAA; each frame ends with glFinish. "moving": every contraction new
each frame (both passes, then the draw); "still": the same contractions as the frame before (the draw alone). Both
images are compared: they must be identical.
"""

from __future__ import annotations

import time

import numpy as np
from pyglet import gl

from benchmarks import synthetic
from benchmarks.deform_cost import HEIGHT, WIDTH, _camera
from benchmarks.harness import Goal, Section, Stat, Table
from engine.deform.evaluate import rotation_uniforms
from engine.gl.framebuffer import Offscreen
from engine.gl.renderer import Renderer

MUSCLES = 32


def measure(size: int, frames: int) -> dict:
    mesh, _, influence = synthetic.rig(size, MUSCLES)
    view, proj = _camera(mesh)
    rng = np.random.default_rng(size)
    target = Offscreen(WIDTH, HEIGHT)
    renderer = Renderer(mesh, [])
    renderer.gpu.upload_influence(influence)
    target.bind()

    def frame(c: np.ndarray) -> float:
        gl.glFinish()
        t0 = time.perf_counter()
        mats, pivots = rotation_uniforms(influence, c)
        renderer.set_deformation(c, mats, pivots)
        renderer.draw(view, proj, "clay", False, (0.2, 0.2, 0.22))
        gl.glFinish()
        return time.perf_counter() - t0

    try:
        moving, still = [], []
        held = rng.uniform(0.0, 1.0, MUSCLES)
        frame(held)
        frame(held)  # the capture itself, untimed: it happens once per pose
        for _ in range(frames):
            moving.append(frame(rng.uniform(0.0, 1.0, MUSCLES)))
        frame(held)
        first = target.read()
        frame(held)
        same = np.array_equal(first, target.read())
        for _ in range(frames):
            still.append(frame(held))
    finally:
        renderer.delete()
        target.delete()
    return {"size": len(mesh.rest), "moving": Stat(moving), "still": Stat(still), "same": same}


def run(quick: bool) -> Section:
    section = Section("6. Still frames: deform once, draw many", __doc__.split("\n", 2)[2].strip())
    sizes = [10_000] if quick else [100_000, 1_000_000]
    results = [measure(n, 3 if quick else (10 if n < 500_000 else 5)) for n in sizes]
    rows = [[f"{r['size']:,}", r["moving"].ms(1), r["still"].ms(1),
             f"{r['moving'].median / r['still'].median:.1f}×", "yes" if r["same"] else "**NO**"] for r in results]
    section.tables.append(Table(["positions", "moving frame ms", "still frame ms", "gain", "same pixels"], rows,
                                f"median (IQR), {MUSCLES} muscles, {WIDTH}×{HEIGHT}"))
    big = results[-1]
    section.goals.append(Goal(f"a still frame at {big['size']:,} positions is cheaper than a moving one", "> 1×",
                              f"{big['moving'].median / big['still'].median:.1f}×",
                              big["moving"].median > big["still"].median and big["same"]))
    return section
