"""Datasets: reproducible plausible sampling, config errors with file:line, real renders, labels, resume."""

from __future__ import annotations

import importlib.util
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

from engine.core.errors import SceneError
from engine.scene.spec import load_scene_spec
from game.dataset.sampling import load_config, sample
from tests.conftest import DEFAULT_SCENE, ROOT
from tests.test_cli import assert_user_error, mimika


@pytest.fixture(scope="module")
def spec():
    return load_scene_spec(DEFAULT_SCENE)


def test_sampling_is_reproducible_and_respects_config(spec):
    config = load_config(None, spec)
    first = [sample(config, spec.facs, 5, i) for i in range(300)]
    again = [sample(config, spec.facs, 5, i) for i in (299, 3, 0)]  # any order: a function of (seed, index)
    assert [s.terms for s in again] == [first[i].terms for i in (299, 3, 0)]
    assert sample(config, spec.facs, 6, 3).terms != first[3].terms
    expressions = 0
    for s in first:
        units = {t.rstrip("RL") if t[:-1] in config.units else t for t in s.terms if not t.startswith("expression ")}
        for group in config.exclusions:
            assert len(units & group) <= 1, (s.terms, group)
        expressions += s.expression is not None
        if s.expression is None:
            assert config.active[0] <= len(units) <= config.active[1]
        for term, value in s.terms.items():
            base = term.rstrip("RL") if term[:-1] in config.units else term
            if base in config.units:
                low, high = config.units[base]
                assert low <= value <= high
        assert -30 <= s.view["yaw"] <= 30 and 0.9 <= s.view["distance"] <= 1.15
    assert 50 < expressions < 130  # probability 0.3 of 300
    assert any(t[-1] in "RL" and t[:-1] in config.units for s in first for t in s.terms)  # one-sided units


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("units:\n  AU12: [0.2, 1]\n  AU99: [0, 1]\n", "cfg.yaml:3: 'AU99' is no action unit"),
        ("units:\n  AU12: [1, 0.2]\n", "cfg.yaml:2: 'AU12' is reversed or empty"),
        ("units:\n  AU12: [0, 1]\nexclusions:\n  - [AU12, AU15]\n", "cfg.yaml:4: exclusion names 'AU15'"),
        ("units:\n  AU12: [0, 1]\nview:\n  yaww: [0, 1]\n", "cfg.yaml:4: unknown key 'yaww' in 'view'"),
        ("units:\n  AU12: [0, 1]\nactive: [0.5, 2]\n", "cfg.yaml:3: 'active' must be two whole numbers"),
    ],
)
def test_config_errors_say_file_and_line(tmp_path, spec, text, fragment):
    path = tmp_path / "cfg.yaml"
    path.write_text(text)
    with pytest.raises(SceneError) as err:
        load_config(path, spec)
    assert fragment in str(err.value)


def _labels(folder):
    return [json.loads(line) for line in (folder / "labels.jsonl").read_text().splitlines()]


def test_dataset_renders_labels_and_resumes(tmp_path):
    out = tmp_path / "ds"
    common = ["dataset", "--out", str(out), "--size", "48x48", "--samples", "0", "--seed", "3"]
    result = mimika(*common, "--count", "10", "--workers", "2")
    assert result.returncode == 0, result.stderr
    assert "10 rendered, 0 already there" in result.stdout
    assert "img/s" in result.stderr  # the progress bar
    labels = _labels(out)
    assert [lab["index"] for lab in labels] == list(range(10))
    for lab in labels:
        image = np.asarray(Image.open(out / lab["image"]))
        assert image.shape == (48, 48, 3) and image.std() > 5
        assert set(lab) >= {"au", "expression", "view", "light", "contractions"}
    first = np.asarray(Image.open(out / labels[4]["image"]))
    (out / labels[4]["image"]).unlink()  # a lost image is rendered again, identically
    result = mimika(*common, "--count", "12")
    assert result.returncode == 0, result.stderr
    assert "3 rendered, 9 already there" in result.stdout
    assert [lab["index"] for lab in _labels(out)] == list(range(12))
    assert _labels(out)[:10] == labels
    assert np.abs(np.asarray(Image.open(out / labels[4]["image"])).astype(int) - first).max() <= 2

    assert_user_error(mimika(*common[:-1], "4", "--count", "12"), "other settings (seed 3 → 4)")


def test_interrupted_dataset_keeps_whole_images_and_resumes(tmp_path):
    out = tmp_path / "ds"
    args = [sys.executable, "-m", "game", "dataset", "--out", str(out), "--size", "48x48", "--samples", "0",
            "--count", "200", "--quiet"]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen(args, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while time.time() < deadline and len(list((out / "images").glob("*.png"))) < 3:
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "Traceback" not in stderr, stderr
    done = sorted((out / "images").glob("*.png"))
    assert 3 <= len(done) < 200
    assert len(_labels(out)) == len(done)  # labels of what is there, written on the way out
    for path in done:
        Image.open(path).load()  # every image that exists is complete
    result = mimika("dataset", "--out", str(out), "--size", "48x48", "--samples", "0", "--count", str(len(done) + 2))
    assert result.returncode == 0, result.stderr
    assert f"2 rendered, {len(done)} already there" in result.stdout


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--count", "0"], "--count: must be between 1"),
        (["--count", "5", "--workers", "0"], "--workers: must be between 1 and 256"),
        (["--count", "5", "--config", "nope.yaml"], "--config: file 'nope.yaml' not found"),
        (["--count", "5", "--size", "1x1"], "--size: width and height must be between"),
    ],
)
def test_dataset_option_errors(tmp_path, args, fragment):
    assert_user_error(mimika("dataset", "--out", str(tmp_path / "ds"), *args), fragment)


@pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="Ray is an optional extra: pip install '.[ray]'")
def test_ray_backend_renders_the_same_dataset(tmp_path):
    """A local Ray with 2 CPUs runs the same render task as the process pool: the same images come out."""
    common = ["dataset", "--size", "48x48", "--samples", "0", "--count", "8", "--quiet"]
    local = mimika(*common, "--out", str(tmp_path / "local"))
    assert local.returncode == 0, local.stderr
    ray = mimika(*common, "--out", str(tmp_path / "ray"), "--backend", "ray", "--workers", "2")
    assert ray.returncode == 0, ray.stderr
    assert "8 rendered" in ray.stdout and "ray worker" in ray.stdout
    assert _labels(tmp_path / "ray") == _labels(tmp_path / "local")
    a = np.asarray(Image.open(tmp_path / "ray" / "images" / "000005.png")).astype(int)
    b = np.asarray(Image.open(tmp_path / "local" / "images" / "000005.png")).astype(int)
    assert np.abs(a - b).max() <= 2
