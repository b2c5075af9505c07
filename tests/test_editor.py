"""The real editor window on a virtual X screen, driven by real key and mouse events (xdotool)."""

from __future__ import annotations

import contextlib
import os
import re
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


def wait_for(predicate, timeout: float, what: str, proc: subprocess.Popen | None = None):
    end = time.time() + timeout
    while time.time() < end:
        if proc is not None and proc.poll() is not None:
            pytest.fail(f"the editor exited with {proc.returncode} while waiting for {what}: {proc.communicate()[1]}")
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    if proc is not None:
        proc.kill()
        pytest.fail(f"timed out waiting for {what}; editor output: {proc.communicate()}")
    pytest.fail(f"timed out waiting for {what}")


@contextlib.contextmanager
def editor_process(display: str, *args: str):
    """``mimika edit ARGS`` on the virtual screen; killed on the way out if a test failed before Esc."""
    env = {**os.environ, "DISPLAY": display, "PYTHONPATH": str(ROOT)}
    env.pop("PYGLET_HEADLESS", None)
    proc = subprocess.Popen([sys.executable, "-m", "game", "edit", *args], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        yield proc
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()


def quit_editor(display: str, proc: subprocess.Popen) -> tuple[str, str]:
    xdo(display, "key", "Escape")
    return proc.communicate(timeout=30)


def test_editor_keys_mouse_screenshots_and_quit(display, tmp_path):
    shots = tmp_path / "shots"
    faces = tmp_path / "faces.yaml"
    with editor_process(display, str(SCENES / "makehuman.yaml"), "--size", "640x480", "--screenshots",
                        str(shots), "--faces", str(faces), "--no-plugins") as proc:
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
                             else None, 60, f"screenshot {count}", proc)
            time.sleep(0.3)
            return np.asarray(Image.open(files[-1])).astype(np.int16)

        neutral = shot(1)
        assert neutral.shape == (480, 640, 3)
        xdo(display, "keydown", "q")
        time.sleep(1.5)
        xdo(display, "keyup", "q")
        raised = shot(2)
        changed = np.abs(raised - neutral).max(axis=2) > 12  # a brow that does not crease shades gently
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

        xdo(display, "key", "Home")
        xdo(display, "key", "1")  # the first expression preset
        time.sleep(0.5)
        assert np.abs(shot(5) - neutral).max(axis=2).mean() > 0.5, "a preset must change the face"
        xdo(display, "key", "F5")
        wait_for(lambda: faces.exists(), 20, "the saved face", proc)
        xdo(display, "key", "c")
        time.sleep(0.3)
        out, err = quit_editor(display, proc)
    assert proc.returncode == 0, err
    assert "Traceback" not in err
    assert re.search(r"^\d+ frames, \d+\.\d+ s, \d+\.\d fps$", out, flags=re.M), out
    assert len(list(shots.glob("*.jpg"))) == 5
    assert "face_" in faces.read_text() and "expressions:" in faces.read_text()


def test_editing_the_yaml_of_a_running_editor_adds_a_zone(display, tmp_path):
    """Save a new zone into the scene of a running editor: within a second it is selected and drawn."""
    shutil.copytree(SCENES, tmp_path / "tests" / "scenes")
    (tmp_path / "data").symlink_to(ROOT / "data")  # the scene names ../../data/facs.yaml
    scene = tmp_path / "tests" / "scenes" / "makehuman.yaml"
    original = scene.read_text().replace("../../../shared", str(ROOT.parent / "shared"))
    scene.write_text(original)
    shots = tmp_path / "shots"
    with editor_process(display, str(scene), "--size", "480x480", "--screenshots", str(shots),
                        "--no-plugins") as proc:
        window = wait_for(lambda: xdo(display, "search", "--onlyvisible", "--name", "mimika").split(), 60,
                          "the editor window", proc)[0]
        xdo(display, "windowfocus", window)
        xdo(display, "key", "n")  # show zones
        time.sleep(0.5)
        xdo(display, "key", "p")
        first = wait_for(lambda: sorted(shots.glob("*.jpg")), 60, "the first screenshot", proc)[0]
        time.sleep(0.3)
        zone = ("  - name: chin\n    shape: rectangle\n"
                "    corners: [[-0.25, 6.35, 1.1], [0.25, 6.35, 1.1], [0.25, 6.55, 1.7], [-0.25, 6.55, 1.7]]\n")
        edited = original.replace("\nzones:\n", "\nzones:\n" + zone, 1)
        scene.write_text(edited)
        time.sleep(1.0)
        xdo(display, "key", "p")
        files = wait_for(lambda: sorted(shots.glob("*.jpg")) if len(list(shots.glob("*.jpg"))) > 1 else None, 60,
                         "the second screenshot", proc)
        time.sleep(0.3)
        before = np.asarray(Image.open(first)).astype(np.int16)
        after = np.asarray(Image.open(files[-1])).astype(np.int16)
        changed = np.nonzero(np.abs(after - before).max(axis=2) > 40)
        assert len(changed[0]) > 100, "the new zone's overlay must appear"
        assert changed[0].min() > 140, "only the chin area (below the eyes) may change"
        out, err = quit_editor(display, proc)
    assert "scene reloaded: chin" in err


def test_edit_animate_plays_a_timeline_in_the_window(display, tmp_path):
    """`mimika edit --animate`: the window shows the timeline's face (here joy, held from t = 0), looping."""
    timeline = tmp_path / "joy.yaml"
    timeline.write_text("keys:\n  - {time: 0, face: {joy: 1.0}}\n  - {time: 1, face: {joy: 1.0}}\n")
    shots = {}
    for name, extra in (("still", []), ("animated", ["--animate", str(timeline)])):
        folder = tmp_path / name
        with editor_process(display, "--size", "320x320", "--screenshots", str(folder), "--no-plugins",
                            *extra) as proc:
            window = wait_for(lambda: xdo(display, "search", "--onlyvisible", "--name", "mimika").split(), 60,
                              "the editor window", proc)[0]
            xdo(display, "windowfocus", window)
            xdo(display, "key", "h")  # hide the HUD: only the face is compared
            time.sleep(1.0)
            xdo(display, "key", "p")
            files = wait_for(lambda folder=folder: sorted(folder.glob("*.jpg")), 60, "the screenshot", proc)
            time.sleep(0.3)
            shots[name] = np.asarray(Image.open(files[-1])).astype(np.int16)
            out, err = quit_editor(display, proc)
        assert proc.returncode == 0 and "Traceback" not in err, err
    changed = np.abs(shots["animated"] - shots["still"]).max(axis=2) > 25
    rows = np.nonzero(changed.any(axis=1))[0]
    assert changed.sum() > 50 and rows.mean() > 160, "the animated face smiles (the lower half changes)"


def _window(display: str, proc: subprocess.Popen) -> str:
    window = wait_for(lambda: xdo(display, "search", "--onlyvisible", "--name", "mimika").split(), 60,
                      "the editor window", proc)[0]
    xdo(display, "mousemove", "--window", window, "320", "20")
    xdo(display, "windowfocus", window)
    time.sleep(1.0)
    return window


def _shooter(display: str, shots, proc: subprocess.Popen):
    def shot() -> np.ndarray:
        count = len(list(shots.glob("*.jpg"))) + 1
        xdo(display, "key", "p")
        files = wait_for(lambda: sorted(shots.glob("*.jpg")) if len(list(shots.glob("*.jpg"))) >= count
                         else None, 60, f"screenshot {count}", proc)
        time.sleep(0.3)
        return np.asarray(Image.open(files[-1])).astype(np.int16)
    return shot


def _hold(display: str, key: str, seconds: float) -> None:
    xdo(display, "keydown", key)
    time.sleep(seconds)
    xdo(display, "keyup", key)


def test_panel_keys_and_drawing_a_zone(display, tmp_path):
    """One editor session (its start-up is most of the cost), on a copy of the bundled scene.

    The panel: Tab / Shift+Tab select a control (lip_corner_R, the fourth), PageUp raises it: only the right
    mouth corner (image left) changes; Backspace zeroes it; `/AU12` + Enter + PageUp drives both zygomatic
    majors through the FACS library: both corners move, and the Q typed into the filter raises no brow.

    Zone drawing: Z + four clicks on the cheek + Enter appends a rectangle to the scene file (the rest of the
    file as it was), reloaded live, listed by `mimika check` with its vertices; clicking its outline selects it."""
    for name in ("head", "facs.yaml"):
        (tmp_path / name).symlink_to(ROOT / "data" / name)
    scene = tmp_path / "scene.yaml"
    original = (ROOT / "data" / "default.yaml").read_text()
    scene.write_text(original)
    shots = tmp_path / "shots"
    with editor_process(display, str(scene), "--size", "640x480", "--screenshots", str(shots),
                        "--no-plugins") as proc:
        window = _window(display, proc)
        shot = _shooter(display, shots, proc)
        neutral = shot()
        xdo(display, "key", "--delay", "40", "--repeat", "4", "Tab")
        xdo(display, "key", "shift+Tab")
        xdo(display, "key", "--delay", "40", "--repeat", "12", "Prior")  # 5% of the range a press: to the top
        raised = np.abs(shot() - neutral).max(axis=2) > 16
        rows, cols = np.nonzero(raised)
        assert raised.sum() > 100, "PageUp must raise the selected control (lip_corner_R)"
        assert rows.min() > 240 and cols.max() < 330, "only the right mouth corner (image left) may change"
        xdo(display, "key", "BackSpace")
        time.sleep(0.3)
        assert np.abs(shot() - neutral).max() < 12, "Backspace zeroes the selected control"
        xdo(display, "key", "slash")
        xdo(display, "type", "--delay", "60", "AU12q")  # while the filter is open Q types: no brow moves
        xdo(display, "key", "BackSpace")
        xdo(display, "key", "Return")
        xdo(display, "key", "--delay", "40", "--repeat", "10", "Prior")  # AU12 to 0.5
        _hold(display, "Prior", 0.5)  # and on while held, at 1 per second
        smile = np.abs(shot() - neutral).max(axis=2) > 25
        rows, cols = np.nonzero(smile)
        assert smile.sum() > 100, "AU12 at PageUp must change the face"
        assert rows.min() > 240, "a smile moves only the lower face (not the brow Q would raise)"
        assert (cols < 300).sum() > 20 and (cols > 340).sum() > 20, "both mouth corners move"
        xdo(display, "key", "x")

        xdo(display, "key", "z")
        for x, y in [(253, 253), (293, 253), (293, 287), (253, 287)]:
            xdo(display, "mousemove", "--window", window, str(x), str(y))
            xdo(display, "click", "1")
            time.sleep(0.2)
        xdo(display, "key", "Return")
        wait_for(lambda: "drawn_1" in scene.read_text(), 30, "the zone in the YAML", proc)
        time.sleep(1.0)  # the scene watcher polls 4 times a second
        xdo(display, "key", "n")
        time.sleep(0.3)
        xdo(display, "mousemove", "--window", window, "273", "253")  # on the top edge of its outline
        xdo(display, "click", "1")
        time.sleep(0.5)
        out, err = quit_editor(display, proc)
    assert proc.returncode == 0 and "Traceback" not in err, err
    assert "selected AU12" in err
    saved = scene.read_text()
    head, muscles = original.split("# --- muscles", 1)
    assert saved.startswith(head.rstrip("\n") + "\n") and saved.endswith("# --- muscles" + muscles), \
        "the zone goes at the end of zones:, every other line stays"
    assert "  - name: drawn_1\n    shape: rectangle\n" in saved
    assert "keys: {increase: U, decrease: J}" in saved
    assert "scene reloaded: drawn_1" in err and "selected zone drawn_1" in err
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    check = subprocess.run([sys.executable, "-m", "game", "check", str(scene)], capture_output=True, text=True,
                           env=env, timeout=120)
    assert check.returncode == 0, check.stderr
    line = next(ln for ln in check.stdout.splitlines() if "drawn_1" in ln)
    assert int(re.search(r"(\d+) vertices", line).group(1)) > 20, line
