"""Dataset throughput: images/s of ``mimika dataset`` end to end, and where a worker's time goes.

(python -m benchmarks.dataset_speed [--count 200] [--size 512x512] [--identities 10] [--ray]). Each case renders a
fresh folder through the real command with its defaults (2 workers, PNG, masks, 68 landmarks, labels) or the
options named, timed end to end, start-up included; ``images/s`` is count / wall time, ``CPU ms/image`` the whole
command's CPU time (its processes and their threads, ``getrusage`` of the children) per image, which says what idle
cores would give (2 cores: 2000 / ms images/s) whatever else shares them now. ``--identities`` runs the
identity case twice on a fresh cache: cold (heads generated) and warm (cached). Then one worker's CPU time per
stage, measured in-process with ``time.process_time`` (all threads of the process, so llvmpipe's too: it is the
cost, whatever else shares the cores). Figures: docs/benchmarks.md, "Datasets".
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(out: Path, count: int, size: str, extra: list[str]) -> tuple[float, float]:
    """Wall seconds and CPU seconds (all of the command's processes) of one ``mimika dataset`` run."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "game", "dataset", "--out", str(out), "--count", str(count), "--size", size,
                    "--quiet", *extra], check=True, cwd=ROOT, env=env, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)  # the pool's workers are reaped by the command
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def stages(size: tuple[int, int], images: int = 30) -> dict[str, float]:
    """Milliseconds of CPU per image for each step of one worker (the steps of DatasetWorker.render_one)."""
    from engine.gl.context import use_headless

    use_headless(True)
    from PIL import Image

    from engine.deform.evaluate import evaluate_positions_at
    from engine.gl.lights import DEFAULT_LIGHTS
    from game import DEFAULT_SCENE
    from game.dataset import backdrop
    from game.dataset.projection import intrinsics, linear_depth_near, project, to_camera, visible
    from game.dataset.sampling import sample
    from game.dataset.worker import DatasetWorker, Job, _write_all, composite, expose, exposed, gains

    with tempfile.TemporaryDirectory() as tmp:
        job = Job(scenes=(str(DEFAULT_SCENE),), identities=("{}",), config=None, seed=0, width=size[0],
                  height=size[1], samples=0, mode="textured", out=tmp, suffix=".png")
        worker = DatasetWorker(job)
        worker.render([0])
        head = worker.head
        assert head is not None
        cost: dict[str, float] = {}
        clock = time.process_time

        def tick(key: str, start: float) -> float:
            now = clock()
            cost[key] = cost.get(key, 0.0) + now - start
            return now

        r = head.renderer
        for i in range(1, images + 1):
            t = clock()
            s = sample(head.config, head.scene.spec.facs, 0, i)
            r.set_face(s.contractions)
            back_gain, head_gain = gains(s)
            r.set_view(s.view["yaw"], s.view["pitch"], s.view["distance"],
                       exposed(backdrop.clear_colour(s.backdrop, (), size), back_gain), s.view["roll"])
            expose(r.gl, DEFAULT_LIGHTS, head_gain)
            t = tick("sample + set face, view and gains", t)
            colour = r.render()
            t = tick("colour + mask draw, colour read", t)
            classes = head.target.read_classes()
            depth = head.target.read_depth()
            t = tick("mask + depth read (same draw)", t)
            view, projection = r.camera.view(), r.camera.projection(size[0] / size[1])
            assert head.landmarks is not None
            points = evaluate_positions_at(head.scene.mesh.rest, head.state.influence, head.state.contractions,
                                           head.landmarks)
            cam_points = to_camera(view, points)
            uv = project(cam_points, intrinsics(r.camera.fov, *size))
            visible(uv, cam_points, linear_depth_near(depth, projection, uv), 0.3)
            t = tick("68 points: deformed (their rows), depth-tested", t)
            pixels = composite(colour, classes, backdrop.pixels(s.backdrop, (), size), back_gain)
            t = tick("backdrop (gradients: through their gains)", t)
            _write_all([(Path(tmp) / "x.png", pixels, ".png")])
            t = tick("PNG encode + atomic write", t)
            Image.fromarray(pixels).save(Path(tmp) / "p.png", format="PNG", compress_level=1)
            t = tick("(Pillow's PNG level 1 instead, as before)", t)
            _write_all([(Path(tmp) / "x.jpg", pixels, ".jpg")])
            t = tick("(JPEG encode + write instead)", t)
            _write_all([(Path(tmp) / "m.png", classes, "L")])
            t = tick("mask PNG + write", t)
            worker.render_one(i)
            t = tick("render_one, all of it (no writes)", t)
        worker.close()
    return {k: v / images * 1000.0 for k, v in cost.items()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=200)
    parser.add_argument("--size", default="512x512")
    parser.add_argument("--identities", type=int, default=0, help="also time N generated identities, cold and warm")
    parser.add_argument("--ray", action="store_true", help="also the Ray backend (when installed)")
    args = parser.parse_args(argv)
    cases = [("defaults (2 workers, PNG)", []), ("--format jpg", ["--format", "jpg"]),
             ("--workers 1", ["--workers", "1"])]
    if args.ray:
        cases.append(("--backend ray --workers 2", ["--backend", "ray", "--workers", "2"]))
    # Other processes may share the cores: the load average says how much they competed.
    print(f"{args.count} images of {args.size}, {os.cpu_count()} CPUs, load average before "
          f"{' / '.join(f'{x:.1f}' for x in os.getloadavg())}")
    print("| case | wall (s) | images/s | CPU ms/image |\n|---|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for i, (label, extra) in enumerate(cases):
            seconds, cpu = run(Path(tmp) / f"ds{i}", args.count, args.size, extra)
            print(f"| {label} | {seconds:.1f} | {args.count / seconds:.1f} | {cpu / args.count * 1000:.1f} |",
                  flush=True)
        if args.identities:
            extra = ["--identities", str(args.identities), "--cache", str(Path(tmp) / "cache")]
            for label in ("cold cache", "warm cache"):
                seconds, cpu = run(Path(tmp) / f"id_{label[:4]}", args.count, args.size, extra)
                print(f"| --identities {args.identities}, {label} | {seconds:.1f} | {args.count / seconds:.1f} | "
                      f"{cpu / args.count * 1000:.1f} |", flush=True)
    print(f"load average after {' / '.join(f'{x:.1f}' for x in os.getloadavg())}")
    width, height = (int(v) for v in args.size.split("x"))
    print("\none worker, CPU ms per image (all its threads):")
    for key, ms in stages((width, height)).items():
        print(f"  {key:40s} {ms:6.1f}")
    print(json.dumps({"load_average": os.getloadavg()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
