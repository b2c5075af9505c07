"""Figure 3: editor frame rate at 1280×720 under llvmpipe (Xvfb + GLX), every contraction changing every frame.

The editor (default head, textured, HUD on; antialiasing as ``mimika edit`` picks it: FXAA on a software
renderer, 4× MSAA on a GPU) against a bare pyglet program drawing the same render vertices with a plain lit
shader in a window without multisampling (the floor), and both with 4× MSAA for reference. Each runs in its own
process on a private Xvfb screen (benchmarks/probe_editor.py), unthrottled; the first frames (shader JIT,
uploads) are dropped; the runs alternate so a change in the machine's load hits them alike.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from benchmarks.harness import Goal, Section, Stat, Table

ROOT = Path(__file__).resolve().parents[1]
WIDTH, HEIGHT = 1280, 720
WARMUP = 10


def _xvfb() -> tuple[subprocess.Popen, str]:
    number = next(n for n in range(120, 400) if not os.path.exists(f"/tmp/.X{n}-lock")
                  and not os.path.exists(f"/tmp/.X11-unix/X{n}"))
    server = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", f"{WIDTH}x{HEIGHT}x24", "-nolisten", "tcp"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    end = time.time() + 20
    while time.time() < end and not os.path.exists(f"/tmp/.X11-unix/X{number}"):
        time.sleep(0.1)
    time.sleep(0.3)
    return server, f":{number}"


def _probe(which: str, frames: int, display: str) -> dict:
    env = {**os.environ, "DISPLAY": display, "PYTHONPATH": str(ROOT)}
    env.pop("PYGLET_HEADLESS", None)
    proc = subprocess.run([sys.executable, "-m", "benchmarks.probe_editor", which, str(frames + WARMUP), str(WIDTH),
                           str(HEIGHT)], capture_output=True, text=True, env=env, cwd=ROOT, timeout=600)
    if proc.returncode != 0:
        raise RuntimeError(f"probe_editor {which} failed: {proc.stderr[-800:]}")
    data = json.loads(proc.stdout.strip().splitlines()[-1])
    data["stat"] = Stat(data["times"][WARMUP:])
    return data


def run(quick: bool) -> Section:
    section = Section("3. Editor frame rate vs a bare pyglet program", __doc__.split("\n", 2)[2].strip())
    if shutil.which("Xvfb") is None:
        section.notes.append("**Xvfb not found**: skipped (`apt-get install xvfb`).")
        section.goals.append(Goal("editor ≥ 60 fps at 1280×720", "≥ 60 fps", "not run (no Xvfb)", None))
        return section
    frames = 20 if quick else 150
    names = {"bare": "bare pyglet, plain shader, no MSAA (floor)", "editor": "mimika editor, all contractions "
             "moving (auto: FXAA here)", "bare-msaa": "bare pyglet, 4× MSAA", "editor-msaa": "mimika editor, 4× MSAA",
             "editor-none": "mimika editor, no antialiasing"}
    server, display = _xvfb()
    if quick:  # the test suite: the two that the goals compare
        names = {k: v for k, v in names.items() if k in ("bare", "editor")}
    runs: dict[str, list[dict]] = {k: [] for k in names}
    try:
        for _ in range(1 if quick else 2):
            for which in names:
                runs[which].append(_probe(which, frames // (1 if quick else 2), display))
    finally:
        server.terminate()
        server.wait(10)
    data = {k: {"stat": Stat([t for r in v for t in r["times"][WARMUP:]]), "renderer": v[0]["renderer"]}
            for k, v in runs.items()}
    rows = [[label, data[k]["stat"].ms(1), f"{1.0 / data[k]['stat'].median:.1f}"] for k, label in names.items()]
    fps = 1.0 / data["editor"]["stat"].median
    bare_fps = 1.0 / data["bare"]["stat"].median
    share = fps / bare_fps
    rows.append(["editor fps / bare fps (both as shipped: FXAA vs no AA)", f"{share:.2f}", ""])
    section.tables.append(Table(["program", "frame ms, median (IQR)", "fps (1/median)"], rows,
                                f"{frames} frames after {WARMUP} warm-up each, {WIDTH}×{HEIGHT}, "
                                f"{data['editor']['renderer']}"))
    section.goals.append(Goal("editor ≥ 60 fps at 1280×720", "≥ 60 fps", f"{fps:.1f} fps", fps >= 60.0))
    section.goals.append(Goal("editor ≥ 0.9× the bare program's fps (no MSAA)", "≥ 0.9×", f"{share:.2f}×",
                              share >= 0.9))
    return section
