"""`python -m benchmarks --quick` runs end to end and prints sane tables (no timing asserts: machines differ)."""

from __future__ import annotations

import os
import re
import subprocess
import sys

from tests.conftest import ROOT


def test_quick_benchmarks_print_every_figure(tmp_path):
    out = tmp_path / "bench.md"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, "-m", "benchmarks", "--quick", "--out", str(out)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    text = out.read_text()
    assert text == proc.stdout.rstrip("\n") + "\n" or text.strip() in proc.stdout
    for heading in ("## Machine and libraries", "## Goals at a glance", "## 1.", "## 2.", "## 3.", "## 4.", "## 5."):
        assert heading in text, heading
    assert "GL renderer" in text and "numpy" in text
    # every table row has as many cells as its header
    for block in re.findall(r"(?:^\|.*\|\n)+", text, flags=re.MULTILINE):
        rows = block.strip().splitlines()
        widths = {len(r.strip("|").split("|")) for r in rows}
        assert len(widths) == 1, block
    # timings are printed as positive numbers, and no figure produced NaN
    assert "nan" not in text.lower().replace("nanosecond", "")
    medians = [float(m) for m in re.findall(r"\| (\d+\.\d+) \(\d+\.\d+–\d+\.\d+\)", text)]
    assert medians and all(m >= 0.0 for m in medians)
    assert re.search(r"\*\*(met|not met)\*\*|not measured", text)


def test_unknown_figure_is_a_usage_error():
    proc = subprocess.run([sys.executable, "-m", "benchmarks", "--only", "9"], cwd=ROOT,
                          env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "unknown figure" in proc.stderr
