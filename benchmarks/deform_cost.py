"""Figure 1: per-frame CPU cost of changing every contraction, GPU path vs CPU recompute + upload.

GPU path (what the editor does): rotation uniforms + ``Renderer.set_deformation`` (M floats) + ``Renderer.draw``.
Baseline: ``engine.deform.evaluate.evaluate`` (the sparse numpy twin: positions and normals, the same output as the
shader) + expanding to render vertices + glBufferSubData of both + drawing with a plain shader.
Each frame starts with an idle pipeline (glFinish, untimed). Three clocks per frame:
- **API-only**: the same calls, but every glDrawElements draws 0 indices — what our code and the driver's
  per-call work cost on the CPU, i.e. the CPU cost with a hardware GPU, which shades vertices itself.
- **submit**: real draws, clock stopped when the calls return (no glFinish). llvmpipe runs the *vertex shader
  on the calling thread inside glDrawElements* (only rasterisation is deferred to its worker threads), so on
  this machine "submit" grows with the vertex count for both paths.
- **frame**: after glFinish — everything, with the 'GPU' being these same 2 CPU cores.
"""

from __future__ import annotations

import time

import numpy as np
from pyglet import gl

from benchmarks import synthetic
from benchmarks.glplain import PlainMesh
from benchmarks.harness import Goal, Section, Stat, Table, ratio
from engine.deform.evaluate import evaluate, rotation_uniforms
from engine.geometry.camera import OrbitCamera
from engine.gl.framebuffer import Offscreen
from engine.gl.renderer import Renderer

WIDTH, HEIGHT = 1280, 720
GOAL_MS = 0.2
GOAL_RATIO = 100.0


def _camera(mesh) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = mesh.rest.min(axis=0), mesh.rest.max(axis=0)
    cam = OrbitCamera(mesh.frame, 0.5 * (lo + hi), mesh.size, 0.0, 0.0, 1.6, 30.0)
    return cam.view(), cam.projection(WIDTH / HEIGHT)


def _frames(frame_fn, contractions: np.ndarray, warmup: int) -> tuple[Stat, Stat]:
    submit, total = [], []
    for i, c in enumerate(contractions):
        gl.glFinish()
        t0 = time.perf_counter()
        frame_fn(c)
        t1 = time.perf_counter()
        gl.glFinish()
        t2 = time.perf_counter()
        if i >= warmup:
            submit.append(t1 - t0)
            total.append(t2 - t0)
    return Stat(submit), Stat(total)


_REAL_DRAW = gl.glDrawElements


def _no_draw(mode: int, count: int, kind: int, offset) -> None:
    _REAL_DRAW(mode, 0, kind, offset)


def measure(size: int, muscles: int, frames: int, warmup: int = 3) -> dict:
    mesh, _, influence = synthetic.rig(size, muscles)
    view, proj = _camera(mesh)
    rng = np.random.default_rng(size + muscles)
    contractions = rng.uniform(0.0, 1.0, (frames + warmup, muscles))
    target = Offscreen(WIDTH, HEIGHT)
    renderer = Renderer(mesh, [])
    renderer.gpu.upload_influence(influence)
    vp = mesh.vertex_pos
    plain = PlainMesh(mesh.rest[vp], mesh.normals[vp], mesh.indices)
    target.bind()

    def gpu_frame(c: np.ndarray) -> None:
        mats, pivots = rotation_uniforms(influence, c)
        renderer.set_deformation(c, mats, pivots)
        renderer.draw(view, proj, "clay", False, (0.2, 0.2, 0.22))

    def cpu_frame(c: np.ndarray) -> None:
        pos, nrm = evaluate(mesh.rest, mesh.normals, influence, c)
        plain.upload(pos[vp], nrm[vp])
        plain.draw(view, proj)

    try:
        gpu = _frames(gpu_frame, contractions, warmup)
        cpu = _frames(cpu_frame, contractions, warmup)
        gl.glDrawElements = _no_draw  # both modules call it as gl.glDrawElements
        try:
            gpu_api = _frames(gpu_frame, contractions, warmup)[0]
            cpu_api = _frames(cpu_frame, contractions, warmup)[0]
        finally:
            gl.glDrawElements = _REAL_DRAW
    finally:
        plain.delete()
        renderer.delete()
        target.delete()
    return {"size": len(mesh.rest), "muscles": muscles, "entries": len(influence.position), "gpu": gpu, "cpu": cpu,
            "gpu_api": gpu_api, "cpu_api": cpu_api}


def run(quick: bool) -> Section:
    frames = 5 if quick else 25
    # llvmpipe shades 1M vertices in about a second per frame: fewer frames there keep the run in minutes.
    results = [measure(n, m, frames if n < 500_000 else 10) for n in synthetic.sizes(quick)
               for m in synthetic.muscle_counts(quick)]
    rows = []
    for r in results:
        (gs, gt), (cs, ct), ga, ca = r["gpu"], r["cpu"], r["gpu_api"], r["cpu_api"]
        rows.append([f"{r['size']:,}", str(r["muscles"]), f"{r['entries']:,}", ga.ms(3), ca.ms(2),
                     ratio(ga.median, ca.median), gs.ms(1), cs.ms(1), gt.ms(1), ct.ms(1), ratio(gt.median, ct.median)])
    table = Table(["positions", "muscles", "influence entries", "GPU path API-only CPU ms", "baseline API-only CPU ms",
                   "CPU gain", "GPU path submit ms (llvmpipe)", "baseline submit ms (llvmpipe)",
                   "GPU path frame ms", "baseline frame ms", "frame gain"],
                  rows, f"median (IQR) over {frames} frames (10 at 1M), {WIDTH}×{HEIGHT}, "
                        "every contraction new each frame")
    section = Section(
        "1. Per-frame cost of changing every contraction",
        __doc__.split("\n", 2)[2].strip(),
        [table],
    )
    key = next((r for r in results if r["size"] >= 900_000 and r["muscles"] == 32), None)
    if key is None:
        section.goals.append(Goal("submit ≤ 0.2 ms at 1M positions, 32 muscles", "≤ 0.2 ms",
                                  "not run (--quick uses 10k only)", None))
        section.goals.append(Goal("≥ 100× less CPU than the baseline at 1M, 32", "≥ 100×", "not run (--quick)", None))
    else:
        ga, ca, gs = key["gpu_api"], key["cpu_api"], key["gpu"][0]
        section.goals.append(Goal("CPU per frame ≤ 0.2 ms at 1M positions, 32 muscles (API-only)", "≤ 0.2 ms",
                                  f"{ga.median * 1e3:.3f} ms", ga.median * 1e3 <= GOAL_MS))
        section.goals.append(Goal("≥ 100× less CPU than the baseline at 1M, 32 (API-only)", "≥ 100×",
                                  ratio(ga.median, ca.median), ca.median / ga.median >= GOAL_RATIO))
        section.goals.append(Goal("the same, counting llvmpipe's vertex shading (submit)", "≤ 0.2 ms",
                                  f"{gs.median * 1e3:.1f} ms", gs.median * 1e3 <= GOAL_MS))
    return section
