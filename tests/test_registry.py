"""The deformer kinds' registry (engine.deform.registry)."""

from __future__ import annotations

import subprocess
import sys

from tests.conftest import ROOT

THREADS = """
import sys
from concurrent.futures import ThreadPoolExecutor
from engine.scene.spec import load_scene_spec

def read(_):
    return len(load_scene_spec(sys.argv[1]).deformers)

with ThreadPoolExecutor(8) as pool:
    print(set(pool.map(read, range(8))))
"""


def test_scenes_read_in_threads_see_every_kind():
    """A fresh process reading scenes from several threads at once: each sees every built-in kind. The registry
    used to mark a package loaded before importing its modules, so a second thread read 'unknown type sheet'."""
    out = subprocess.run([sys.executable, "-c", THREADS, str(ROOT / "data" / "default.yaml")], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    counts = eval(out.stdout.strip())  # noqa: S307 - our own process's printed set of ints
    assert len(counts) == 1 and next(iter(counts)) > 50
