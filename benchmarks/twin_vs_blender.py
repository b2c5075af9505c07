"""Figure 2: the CPU twin (engine/evaluate.py) vs Blender's shape keys, on the same mesh and displacements.

Blender gets one relative shape key per synthetic muscle (rest + the muscle's displacement at contraction 1).
Per frame every key value changes; Blender's time is setting the values + ``depsgraph.update()`` + reading the
evaluated positions back into numpy (``foreach_get``). The twin's time is ``evaluate_positions`` (positions only,
the same work) and ``evaluate`` (positions and normals), each returning a fresh numpy array — its readback.
Both see the same contraction sequence; the last frame's positions are compared (Blender stores float32).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks import synthetic
from benchmarks.harness import Goal, Section, Stat, Table, ratio
from engine.deform.evaluate import evaluate, evaluate_positions

SCRIPT = Path(__file__).with_name("blender_shapekeys.py")
GOAL_RATIO = 20.0


def cases(quick: bool) -> list[tuple[int, int]]:
    if quick:
        return [(10_000, 8)]
    return [(10_000, 32), (100_000, 8), (100_000, 32), (100_000, 64), (1_000_000, 32)]


def find_blender(choice: str | None) -> str | None:
    if choice == "none":
        return None
    return shutil.which(choice or "blender")


def _twin(mesh, influence, frames: np.ndarray, warmup: int) -> tuple[Stat, Stat, np.ndarray]:
    pos_only, full = [], []
    last = mesh.rest
    for i, c in enumerate(frames):
        t0 = time.perf_counter()
        last = evaluate_positions(mesh.rest, influence, c)
        t1 = time.perf_counter()
        evaluate(mesh.rest, mesh.normals, influence, c)
        t2 = time.perf_counter()
        if i >= warmup:
            pos_only.append(t1 - t0)
            full.append(t2 - t1)
    return Stat(pos_only), Stat(full), last


def run(quick: bool, blender: str | None, workdir: Path | None = None) -> Section:
    frames, warmup = (5, 1) if quick else (20, 2)
    section = Section("2. CPU twin vs Blender shape keys", __doc__.split("\n", 2)[2].strip())
    exe = find_blender(blender)
    tmp = Path(tempfile.mkdtemp(prefix="mimika-blender-", dir=workdir))
    jobs, twins = [], []
    for size, count in cases(quick):
        mesh, bases, influence = synthetic.rig(size, count)
        seq = np.random.default_rng(size + count).uniform(0.0, 1.0, (frames + warmup, count))
        pos_only, full, last = _twin(mesh, influence, seq, warmup)
        twins.append((len(mesh.rest), count, pos_only, full, last))
        npz = tmp / f"case{len(jobs)}.npz"
        arrays = {f"index{m}": b.index for m, b in enumerate(bases)}
        arrays.update({f"delta{m}": b.delta for m, b in enumerate(bases)})
        np.savez(npz, rest=mesh.rest, tris=mesh.triangles, muscles=count, contractions=seq, **arrays)
        jobs.append({"npz": str(npz), "warmup": warmup, "result": str(tmp / f"result{len(jobs)}.npy")})
    blender_out = None
    if exe is None:
        section.notes.append("**Blender not found** (`blender` is not on PATH, or `--blender none`): the Blender "
                             "columns are skipped. Install it for this figure only: "
                             "`apt-get install -y blender python3-numpy`.")
    else:
        job = tmp / "job.json"
        job.write_text(json.dumps({"cases": jobs, "out": str(tmp / "out.json")}))
        proc = subprocess.run([exe, "-b", "--factory-startup", "--python", str(SCRIPT), "--", str(job)],
                              capture_output=True, text=True, timeout=1800)
        if proc.returncode != 0 or not (tmp / "out.json").exists():
            section.notes.append(f"**Blender failed** (exit {proc.returncode}): {proc.stderr[-500:]}")
        else:
            blender_out = json.loads((tmp / "out.json").read_text())
    rows = []
    for k, (size, count, pos_only, full, last) in enumerate(twins):
        row = [f"{size:,}", str(count), pos_only.ms(2), full.ms(2)]
        if blender_out is not None:
            bl = Stat(blender_out["results"][k]["times"])
            diff = np.abs(np.load(jobs[k]["result"]) - last).max()
            row += [bl.ms(1), ratio(pos_only.median, bl.median), ratio(full.median, bl.median), f"{diff:.1e}",
                    f"{blender_out['results'][k]['setup_s']:.1f}"]
            twins[k] = (size, count, pos_only, full, bl)
        rows.append(row)
    headers = ["positions", "muscles", "twin positions ms", "twin positions+normals ms"]
    if blender_out is not None:
        headers += [f"Blender {blender_out['version']} ms", "gain (positions)", "gain (pos+normals)",
                    "max abs diff", "Blender setup s"]
    section.tables.append(Table(headers, rows, f"median (IQR) over {frames} frames; each muscle moves "
                                               f"{synthetic.COVERAGE:.0%} of the positions"))
    big = [t for t in twins if t[0] >= 90_000]
    if blender_out is None:
        section.goals.append(Goal("twin ≥ 20× faster than Blender at ≥ 100k positions", "≥ 20×",
                                  "Blender not run", None))
    elif not big:
        section.goals.append(Goal("twin ≥ 20× faster than Blender at ≥ 100k positions", "≥ 20×",
                                  "not run (--quick uses 10k only)", None))
    else:
        worst = min(t[4].median / t[2].median for t in big)
        section.goals.append(Goal("twin ≥ 20× faster than Blender at ≥ 100k positions (positions, worst case)",
                                  "≥ 20×", f"{worst:.1f}×", worst >= GOAL_RATIO))
        worst_full = min(t[4].median / t[3].median for t in big)
        section.goals.append(Goal("the same with normals too (more work than Blender does)", "≥ 20×",
                                  f"{worst_full:.1f}×", worst_full >= GOAL_RATIO))
    shutil.rmtree(tmp, ignore_errors=True)
    return section
