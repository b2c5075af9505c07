"""The CLI's face options: --expression, --au, --animate, and what `check` lists (run as a subprocess)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENE = str(ROOT / "tests" / "scenes" / "makehuman.yaml")


def mimika(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "game", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)


def test_render_expression_and_au(tmp_path):
    out = tmp_path / "joy.png"
    r = mimika("render", SCENE, "--out", str(out), "--size", "64x64", "--samples", "0",
               "--expression", "joy=0.8", "--au", "AU1L=0.5", "--au", "AU26")
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 0


def test_face_option_errors_exit_2_without_traceback(tmp_path):
    out = str(tmp_path / "x.png")
    r = mimika("render", SCENE, "--out", out, "--expression", "jy")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "mimika: --expression: unknown expression 'jy' (did you mean 'joy'?)" in r.stderr
    r = mimika("render", SCENE, "--out", out, "--au", "AU12Q=0.5")
    assert r.returncode == 2 and "--au: unknown action unit 'AU12Q' (did you mean 'AU12'?)" in r.stderr
    r = mimika("render", SCENE, "--out", out, "--au", "AU12=lots")
    assert r.returncode == 2 and "--au AU12: expected a number, got 'lots'" in r.stderr


def test_animate_writes_every_frame_and_reports_timeline_errors(tmp_path):
    timeline = tmp_path / "t.yaml"
    timeline.write_text("fps: 2\nkeys:\n  - {time: 0, face: {}}\n  - {time: 1, face: {surprise: 1}}\n")
    pattern = tmp_path / "frames" / "f_%03d.png"
    r = mimika("render", SCENE, "--animate", str(timeline), "--out", str(pattern), "--size", "48x48",
               "--samples", "0")
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in (tmp_path / "frames").iterdir()) == ["f_000.png", "f_001.png", "f_002.png"]
    assert "3/3" in r.stderr  # the progress bar finished
    timeline.write_text("keys:\n  - {time: 0, face: {jy: 1}}\n")
    r = mimika("render", SCENE, "--animate", str(timeline), "--out", str(pattern))
    assert r.returncode == 2 and f"{timeline}:2: unknown action unit, expression or muscle 'jy'" in r.stderr
    r = mimika("render", SCENE, "--animate", str(timeline), "--out", str(tmp_path / "one.png"))
    assert r.returncode == 2 and "--out: with --animate" in r.stderr


def test_check_lists_action_units_and_expressions():
    r = mimika("check", SCENE)
    assert r.returncode == 0, r.stderr
    assert "zygomatic_major_R" in r.stdout and "AU12 (R/L): lip corner puller" in r.stdout
    assert "expression joy:" in r.stdout
