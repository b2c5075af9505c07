"""The mimika command: exit codes, messages (file:line or option), no tracebacks, real output files."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from tests.conftest import ROOT, SCENES
from tests.helpers import GRID_SCENE, grid_scene

MH = str(SCENES / "makehuman.yaml")


def mimika(*args: str, cwd=None) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "game", *args], capture_output=True, text=True, cwd=cwd or ROOT,
                          env=env, timeout=120)


def assert_user_error(result: subprocess.CompletedProcess, fragment: str) -> None:
    assert result.returncode == 2, result.stderr
    assert fragment in result.stderr, result.stderr
    assert "Traceback" not in result.stderr


def test_check_lists_zones_with_vertex_counts():
    result = mimika("check", MH)
    assert result.returncode == 0, result.stderr
    for name in ("brow_R", "brow_inner", "brow_L", "lip_corner_R", "lip_corner_L"):
        line = next(line for line in result.stdout.splitlines() if f" {name} " in line)
        assert "vertices" in line and int(line.split()[3]) > 10


def test_check_reports_file_line(tmp_path):
    path = grid_scene(tmp_path, GRID_SCENE.replace("    shape: triangle", "    shape: trianlge"))
    assert_user_error(mimika("check", str(path)), "scene.yaml:10: unknown shape 'trianlge'")


def test_debug_shows_traceback(tmp_path):
    path = grid_scene(tmp_path, GRID_SCENE.replace("    shape: triangle", "    shape: trianlge"))
    result = mimika("check", str(path), "--debug")
    assert result.returncode == 2 and "Traceback" in result.stderr


def test_debug_before_the_command_works_too(tmp_path):
    result = mimika("--debug", "check", str(tmp_path / "missing.yaml"))
    assert result.returncode == 2 and "Traceback" in result.stderr and "file not found" in result.stderr


def test_render_frames_a_landmark_from_a_distance(tmp_path):
    """--target LANDMARK --distance D: the nose tip fills the middle of a close view."""
    wide, close = tmp_path / "wide.png", tmp_path / "close.png"
    for out, extra in ((wide, []), (close, ["--target", "nose_tip", "--distance", "0.25"])):
        result = mimika("render", "--out", str(out), "--size", "96x96", "--no-plugins", "--mode", "clay", *extra)
        assert result.returncode == 0, result.stderr
    a, b = (np.asarray(Image.open(p).convert("L")).astype(int) for p in (wide, close))
    background = a[0, 0]
    assert (np.abs(b - background) > 10).mean() > 0.95, "close up, the face fills the frame"
    assert (np.abs(a - background) > 10).mean() < 0.7


def test_render_writes_image(tmp_path):
    out = tmp_path / "face.png"
    result = mimika("render", MH, "--out", str(out), "--size", "160x120", "--set", "brow_R=0.5",
                    "--yaw", "20", "--frames", "3")
    assert result.returncode == 0, result.stderr
    image = np.asarray(Image.open(out))
    assert image.shape == (120, 160, 3)
    assert image.std() > 10  # a head, not a blank frame


def test_render_jpg_and_modes(tmp_path):
    for mode in ("wireframe", "clay"):
        out = tmp_path / f"{mode}.jpg"
        result = mimika("render", MH, "--out", str(out), "--size", "64x64", "--mode", mode, "--zones")
        assert result.returncode == 0, result.stderr
        assert Image.open(out).format == "JPEG"


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--size", "0x0"], "--size: width and height must be between 16 and 8192"),
        (["--size", "100000x100000"], "--size: width and height must be between"),
        (["--size", "banana"], "--size: expected WIDTHxHEIGHT"),
        (["--yaw", "nan"], "--yaw: expected a finite number"),
        (["--pitch", "120"], "--pitch: must be between -89 and 89"),
        (["--set", "nose=1"], "--set: the scene has no zone or muscle named 'nose'"),
        (["--set", "brow_r=0.1"], "did you mean 'brow_R'"),
        (["--set", "brow_R"], "--set: expected NAME=VALUE"),
        (["--set", "brow_R=7"], "--set: 7 is outside the range"),
        (["--frames", "0"], "--frames: must be between 1 and 100000"),
    ],
)
def test_render_rejects_bad_options(tmp_path, args, fragment):
    assert_user_error(mimika("render", MH, "--out", str(tmp_path / "x.png"), *args), fragment)


def test_render_rejects_bad_output_paths(tmp_path):
    assert_user_error(mimika("render", MH, "--out", str(tmp_path / "x.bmp")), "--out: the file name must end in")
    assert_user_error(mimika("render", MH, "--out", str(tmp_path / "no" / "x.png")), "--out: folder")
    locked = tmp_path / "locked"
    locked.mkdir(mode=0o500)
    if os.geteuid() != 0:  # root may write anywhere
        assert_user_error(mimika("render", MH, "--out", str(locked / "x.png")), "not writable")


def test_missing_scene_file():
    assert_user_error(mimika("check", "nowhere.yaml"), "nowhere.yaml: file not found")


def test_unknown_command_and_help():
    result = mimika("frobnicate")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    for command in ("render", "check", "edit"):
        assert mimika(command, "--help").returncode == 0
