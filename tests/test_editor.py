"""The real editor window on a virtual X screen, driven by real key and mouse events (xdotool)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

from tests.conftest import ROOT, SCENES


@pytest.fixture(scope="module")
def display(tmp_path_factory):
    """A private Xvfb screen (24-bit: 16-bit screens render black under llvmpipe)."""
    for tool in ("Xvfb", "xdotool"):
        if shutil.which(tool) is None:
            pytest.fail(f"{tool} is missing: run ./dev.sh test, which installs xvfb and xdotool")
    number = next(n for n in range(90, 200) if not os.path.exists(f"/tmp/.X{n}-lock")
                  and not os.path.exists(f"/tmp/.X11-unix/X{n}"))
    log = open(tmp_path_factory.mktemp("xvfb") / "xvfb.log", "w")  # noqa: SIM115
    server = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1280x720x24", "-nolisten", "tcp"],
                              stdout=log, stderr=log)
    name = f":{number}"
    wait_for(lambda: server.poll() is not None or xdo(name, "getmouselocation"), 30, "Xvfb to start")
    assert server.poll() is None, "Xvfb exited; see its log"
    yield name
    server.terminate()
    server.wait(10)
    log.close()


def xdo(display: str, *args: str) -> str:
    env = {**os.environ, "DISPLAY": display}
    return subprocess.run(["xdotool", *args], env=env, capture_output=True, text=True, timeout=30).stdout


def wait_for(predicate, timeout: float, what: str):
    end = time.time() + timeout
    while time.time() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    pytest.fail(f"timed out waiting for {what}")


def test_editor_keys_mouse_screenshots_and_quit(display, tmp_path):
    shots = tmp_path / "shots"
    env = {**os.environ, "DISPLAY": display, "PYTHONPATH": str(ROOT)}
    env.pop("PYGLET_HEADLESS", None)
    proc = subprocess.Popen([sys.executable, "-m", "game", "edit", str(SCENES / "makehuman.yaml"), "--size",
                             "640x480", "--screenshots", str(shots)], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        def find_window():
            if proc.poll() is not None:
                pytest.fail(f"the editor exited with {proc.returncode}: {proc.communicate()[1]}")
            return xdo(display, "search", "--onlyvisible", "--name", "mimika").split()

        window = wait_for(find_window, 60, "the editor window")[0]
        xdo(display, "mousemove", "--window", window, "320", "240")
        xdo(display, "windowfocus", window)
        time.sleep(1.0)

        def shot(count: int) -> np.ndarray:
            xdo(display, "key", "p")
            files = wait_for(lambda: sorted(shots.glob("*.jpg")) if len(list(shots.glob("*.jpg"))) >= count
                             else None, 20, f"screenshot {count}")
            time.sleep(0.3)
            return np.asarray(Image.open(files[-1])).astype(np.int16)

        neutral = shot(1)
        assert neutral.shape == (480, 640, 3)
        xdo(display, "keydown", "q")
        time.sleep(0.8)
        xdo(display, "keyup", "q")
        raised = shot(2)
        changed = np.abs(raised - neutral).max(axis=2) > 25
        assert changed.sum() > 50, "holding Q must raise the right brow"
        rows = np.nonzero(changed.any(axis=1))[0]
        assert rows.max() < 240, "only the upper face (brow) may change"

        xdo(display, "key", "x")
        time.sleep(0.3)
        assert np.abs(shot(3) - neutral).max() < 12, "X must reset to the neutral face"

        xdo(display, "mousedown", "1")
        for step in range(1, 11):
            xdo(display, "mousemove", "--window", window, str(320 + 12 * step), "240")
            time.sleep(0.03)
        xdo(display, "mouseup", "1")
        time.sleep(0.3)
        assert np.abs(shot(4) - neutral).max(axis=2).mean() > 5, "left drag must rotate the view"

        xdo(display, "key", "c")
        time.sleep(0.3)
        xdo(display, "key", "Escape")
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, err
    assert "Traceback" not in err
    assert "mean fps" in out
    assert len(list(shots.glob("*.jpg"))) == 4
