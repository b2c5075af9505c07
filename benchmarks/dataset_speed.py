"""Dataset throughput: images/s of ``mimika dataset`` with 1 and 2 local workers and with local Ray.

(python -m benchmarks.dataset_speed [--count 200] [--size 256x256]). Each configuration renders a fresh folder
through the real command (sampling, render, PNG encode, atomic write, labels), timed end to end, start-up
included; ``images/s`` is count / wall time. Figures: docs/benchmarks.md, "Datasets".
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(out: Path, count: int, size: str, extra: list[str]) -> float:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "game", "dataset", "--out", str(out), "--count", str(count), "--size", size,
                    "--quiet", *extra], check=True, cwd=ROOT, env=env, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=200)
    parser.add_argument("--size", default="256x256")
    args = parser.parse_args(argv)
    cases = [("local, 1 worker", ["--workers", "1"]), ("local, 2 workers", ["--workers", "2"])]
    if importlib.util.find_spec("ray") is not None:
        cases.append(("Ray (local, 2 CPUs), 2 actors", ["--backend", "ray", "--workers", "2"]))
    # Other processes may share the cores: the load average says how much they competed.
    print(f"{args.count} images of {args.size}, {os.cpu_count()} CPUs, load average before "
          f"{' / '.join(f'{x:.1f}' for x in os.getloadavg())}")
    print("| backend | wall (s) | images/s |\n|---|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for i, (label, extra) in enumerate(cases):
            seconds = run(Path(tmp) / f"ds{i}", args.count, args.size, extra)
            print(f"| {label} | {seconds:.1f} | {args.count / seconds:.1f} |", flush=True)
    print(f"load average after {' / '.join(f'{x:.1f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
