"""Figure 3: editor frame rate at 1280×720 under llvmpipe (Xvfb + GLX), every contraction changing every frame.

The editor (default head, textured, HUD on, 4× MSAA window) against a bare pyglet program drawing the same
render vertices with a plain lit shader in the same window config. Each runs in its own process on a private
Xvfb screen (benchmarks/probe_editor.py), unthrottled; the first frames (shader JIT, uploads) are dropped.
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
    server, display = _xvfb()
    try:
        bare = _probe("bare", frames, display)
        ed = _probe("editor", frames, display)
    finally:
        server.terminate()
        server.wait(10)
    rows = []
    for name, d in (("bare pyglet, plain shader", bare), ("mimika editor, all contractions moving", ed)):
        rows.append([name, d["stat"].ms(1), f"{1.0 / d['stat'].median:.1f}"])
    slow = ed["stat"].median / bare["stat"].median
    rows.append(["editor / bare frame time", f"{slow:.2f}×", ""])
    section.tables.append(Table(["program", "frame ms, median (IQR)", "fps (1/median)"], rows,
                                f"{frames} frames after {WARMUP} warm-up, {WIDTH}×{HEIGHT}, {ed['renderer']}"))
    fps = 1.0 / ed["stat"].median
    section.goals.append(Goal("editor ≥ 60 fps at 1280×720", "≥ 60 fps", f"{fps:.1f} fps", fps >= 60.0))
    section.goals.append(Goal("editor frame time ≤ 1.15× the bare program's", "≤ 1.15×", f"{slow:.2f}×",
                              slow <= 1.15))
    return section
