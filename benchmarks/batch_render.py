"""Figure 5: headless batch rendering throughput at 512×512, PNG encoding and file write included.

mimika workers (1 or 2 processes, each its own EGL context): set every contraction of the default scene to a
new random value, ``render_offscreen`` (4× MSAA, as ``mimika render``), encode PNG, write the file. pyrender
(if it runs here: PyOpenGL with PYOPENGL_PLATFORM=egl) renders the same head mesh, undeformed (it cannot deform
in a shader; re-uploading vertices would only slow it further), same camera and size, 4× MSAA, PNG + write.
Throughput = images / (last worker's end − first worker's start) after every worker finished its setup
(a barrier), so start-up is reported apart.
"""

from __future__ import annotations

import functools
import io
import multiprocessing as mp
import os
import tempfile
import time
from pathlib import Path

from benchmarks.harness import Goal, Section, Table

SIZE = 512
GOAL = 40.0


def _fast_png(pixels) -> bytes:
    """PNG at zlib level 1: the same pixels, a larger file, several times less CPU than pillow's default 6."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(pixels[..., :3]).save(buf, format="PNG", compress_level=1)
    return buf.getvalue()


def _mimika_worker(count: int, barrier, out: str, queue, fast: bool = False) -> None:
    t0 = time.monotonic()
    from engine.gl.context import use_headless

    use_headless(True)
    import numpy as np

    from benchmarks.synthetic import DEFAULT_SCENE
    from engine.ecs.runtime import make_app
    from engine.ecs.world import contraction, names
    from engine.gl.context import create_window
    from engine.gl.offscreen import render_offscreen
    from engine.gl.systems import add_gl_systems
    from engine.scene.build import load_scene
    from game.screenshots import encode

    scene = load_scene(DEFAULT_SCENE)
    window = create_window(16, 16, visible=False, samples=0)
    app = make_app(scene)
    add_gl_systems(app)
    render_offscreen(app, SIZE, SIZE)  # first frame: shader JIT, influence upload
    rng = np.random.default_rng(os.getpid())
    ranges = {d.name: d.range for d in scene.spec.deformers}
    setup = time.monotonic() - t0
    barrier.wait()
    start = time.monotonic()
    for i in range(count):
        for name in names():
            con = contraction(name)
            assert con is not None
            con.set(rng.uniform(*ranges[name]))
        pixels = render_offscreen(app, SIZE, SIZE, samples=0 if fast else 4)
        Path(out, f"{os.getpid()}-{i}.png").write_bytes(_fast_png(pixels) if fast else encode(pixels, ".png"))
    queue.put((setup, start, time.monotonic(), count))
    app.stop()
    window.close()


def _pyrender_worker(count: int, barrier, out: str, queue) -> None:
    t0 = time.monotonic()
    os.environ["PYOPENGL_PLATFORM"] = "egl"
    import numpy as np
    import pyrender
    import trimesh

    from benchmarks.synthetic import default_scene
    from engine.ecs.world import camera
    from game.screenshots import encode

    scene = default_scene()
    mesh = scene.mesh
    tm = trimesh.Trimesh(mesh.rest, mesh.triangles, process=False)
    prs = pyrender.Scene(bg_color=[0.2, 0.2, 0.22, 1.0], ambient_light=[0.2, 0.2, 0.2])
    prs.add(pyrender.Mesh.from_trimesh(tm, smooth=True))
    from engine.ecs.runtime import make_app

    app = make_app(scene)  # only for the same orbit camera as mimika's
    cam = camera()
    pose = np.linalg.inv(cam.view())
    prs.add(pyrender.PerspectiveCamera(yfov=np.radians(cam.fov), aspectRatio=1.0), pose=pose)
    prs.add(pyrender.DirectionalLight(intensity=3.0), pose=pose)
    renderer = pyrender.OffscreenRenderer(SIZE, SIZE)
    renderer.render(prs)
    setup = time.monotonic() - t0
    barrier.wait()
    start = time.monotonic()
    for i in range(count):
        colour, _ = renderer.render(prs)
        Path(out, f"{os.getpid()}-{i}.png").write_bytes(encode(colour, ".png"))
    queue.put((setup, start, time.monotonic(), count))
    renderer.delete()
    app.stop()


def throughput(worker, processes: int, count: int) -> dict:
    ctx = mp.get_context("spawn")  # a fresh interpreter per worker: GL platform choice and contexts are global
    barrier, queue = ctx.Barrier(processes), ctx.Queue()
    with tempfile.TemporaryDirectory() as out:
        procs = [ctx.Process(target=worker, args=(count, barrier, out, queue)) for _ in range(processes)]
        for p in procs:
            p.start()
        results = [queue.get(timeout=600) for _ in procs]
        for p in procs:
            p.join(60)
        images = len(list(Path(out).glob("*.png")))
    start = min(r[1] for r in results)
    end = max(r[2] for r in results)
    return {"processes": processes, "images": images, "rate": images / (end - start),
            "setup": max(r[0] for r in results)}


def pyrender_available() -> str | None:
    """None if pyrender can render headless here, else why not."""
    try:
        import pyrender  # noqa: F401
    except Exception as exc:  # ImportError, or PyOpenGL failing to load a platform
        return f"pyrender not importable ({type(exc).__name__}: {exc})"
    return None


def run(quick: bool) -> Section:
    count = 3 if quick else 60
    section = Section("5. Headless batch rendering throughput", __doc__.split("\n", 2)[2].strip())
    rows, ours = [], {}
    for procs in (1, 2):
        r = throughput(_mimika_worker, procs, count)
        ours[procs] = r
        rows.append(["mimika (deformed, 4× MSAA)", str(procs), str(r["images"]), f"{r['rate']:.1f}",
                     f"{r['setup']:.2f}"])
    if not quick:
        r = throughput(functools.partial(_mimika_worker, fast=True), 2, count)
        rows.append(["mimika, no MSAA, PNG level 1", "2", str(r["images"]), f"{r['rate']:.1f}", f"{r['setup']:.2f}"])
    why = pyrender_available()
    if why is None:
        for procs in (1,) if quick else (1, 2):
            try:
                r = throughput(_pyrender_worker, procs, count)
                rows.append(["pyrender (undeformed, 4× MSAA)", str(procs), str(r["images"]), f"{r['rate']:.1f}",
                             f"{r['setup']:.2f}"])
            except Exception as exc:  # a renderer that fails here is a result to report, not a crash
                section.notes.append(f"pyrender with {procs} worker(s) failed: {type(exc).__name__}: {exc}")
    else:
        section.notes.append(f"pyrender skipped: {why}. `pip install pyrender` (bench extra) to compare.")
    section.tables.append(Table(["renderer", "workers", "images", "images/s", "setup s (slowest worker)"], rows,
                                f"{SIZE}×{SIZE} PNG, {count} images per worker"))
    section.goals.append(Goal("≥ 40 images/s with 2 workers (PNG included), `render_offscreen` at 4× MSAA (mimika "
                              "render's path; `mimika dataset`: Datasets)", "≥ 40/s", f"{ours[2]['rate']:.1f}/s",
                              ours[2]["rate"] >= GOAL))
    return section
