"""Plugin systems: ordering, trust, discovery through entry points, and fault isolation."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

from engine.ecs.app import App, System, schedule
from engine.ecs.plugins import add_plugins
from engine.ecs.runtime import make_app
from engine.ecs.world import contraction
from engine.scene.build import load_scene
from tests.conftest import ROOT
from tests.helpers import GRID_SCENE, grid_scene


class Named(System):
    def __init__(self, name: str, before=(), after=(), plugin=False) -> None:
        self.name, self.before, self.after, self.plugin = name, tuple(before), tuple(after), plugin


def test_schedule_honours_before_and_after():
    systems = [Named("input"), Named("selection", after=["input"]), Named("deformation", after=["selection"]),
               Named("render", after=["deformation"]), Named("late", after=["render"]),
               Named("early", before=["input"]), Named("mid", plugin=True)]
    order = [s.name for s in schedule(systems)]
    assert order.index("early") < order.index("input") < order.index("mid") < order.index("selection")
    assert order[-1] == "late"


def test_schedule_rejects_cycles_and_unknown_names():
    with pytest.raises(ValueError, match="circular"):
        schedule([Named("a", after=["b"]), Named("b", after=["a"])])
    with pytest.raises(ValueError, match="unknown system 'zzz'"):
        schedule([Named("a", before=["zzz"])])


@pytest.fixture
def grid_app(tmp_path):
    scene = load_scene(grid_scene(tmp_path, GRID_SCENE + "systems: ['tests.plugin_samples:SineBrows']\n"))
    app = make_app(scene)
    yield app, scene
    app.stop()


def test_scene_systems_do_not_run_untrusted(grid_app, monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    app, scene = grid_app
    report = add_plugins(app, scene.spec.path, scene.spec.systems, trust=False, entry_points=False)
    assert report.loaded == [] and "--trust" in report.skipped[0] and "trusted.yaml" in report.skipped[0]
    assert any("was not run" in m for m in app.messages)


def test_allow_list_trusts_a_scene(grid_app, monkeypatch, tmp_path):
    app, scene = grid_app
    config = tmp_path / "config" / "mimika"
    config.mkdir(parents=True)
    (config / "trusted.yaml").write_text(f"trusted:\n  - {scene.spec.path.resolve()}\n")
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    report = add_plugins(app, scene.spec.path, scene.spec.systems, trust=False, entry_points=False)
    assert report.loaded == ["sine_brows"]


def test_trusted_plugin_drives_a_zone(grid_app):
    app, scene = grid_app
    add_plugins(app, scene.spec.path, scene.spec.systems, trust=True, entry_points=False)
    for _ in range(30):  # half a second at 60 fps: sin(π/2) peak
        app.step(1 / 60)
    assert contraction("rect").value == pytest.approx(0.4, abs=0.01)


@pytest.mark.parametrize(("reference", "name"), [("tests.plugin_samples:Crashes", "crashes"),
                                                 ("tests.plugin_samples:CrashesOnStart", "crashes_on_start")])
def test_a_crashing_plugin_is_disabled_not_fatal(grid_app, reference, name):
    app, scene = grid_app
    add_plugins(app, scene.spec.path, [reference, "tests.plugin_samples:SineBrows"], trust=True,
                entry_points=False)
    for _ in range(30):
        app.step(1 / 60)
    assert list(app.disabled) == [name]
    assert any("disabled" in m and "raised" in m for m in app.messages)
    assert contraction("rect").value == pytest.approx(0.4, abs=0.01)  # the other plugin kept running


@pytest.mark.parametrize(("reference", "fragment"), [
    ("tests.plugin_samples:BadOrder", "unknown system 'no_such_system'"),
    ("tests.plugin_samples:not_a_system", "not an engine.ecs.app.System"),
    ("tests.no_such_module:X", "No module named"),
])
def test_broken_plugins_are_reported_and_left_out(grid_app, reference, fragment):
    app, scene = grid_app
    report = add_plugins(app, scene.spec.path, [reference], trust=True, entry_points=False)
    assert report.loaded == [] and fragment in report.failed[0]
    app.step(1 / 60)


def _fake_distribution(folder, entry: str, group: str = "mimika.systems", name: str = "sine") -> None:
    info = folder / f"mimika_test_{name}-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: mimika-test-{name}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[{group}]\n{name} = {entry}\n")


def test_entry_point_plugins_run_in_render(tmp_path):
    """Discovery through the 'mimika.systems' entry point group, and plugins running under `mimika render`."""
    site = tmp_path / "site"
    _fake_distribution(site, "tests.plugin_samples:Crashes")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(site)])}
    scene = grid_scene(tmp_path)
    result = subprocess.run([sys.executable, "-m", "game", "render", str(scene), "--out", str(tmp_path / "a.png"),
                             "--size", "64x64", "--frames", "3"], capture_output=True, text=True, env=env,
                            cwd=ROOT, timeout=120)
    assert result.returncode == 0, result.stderr
    assert "plugin systems loaded: crashes (installed)" in result.stderr
    assert "plugin system 'crashes' disabled" in result.stderr
    listed = subprocess.run([sys.executable, "-m", "game", "check", str(scene)], capture_output=True, text=True,
                            env=env, cwd=ROOT, timeout=120)
    assert "installed plugin system sine (runs unless --no-plugins)" in listed.stdout
    result = subprocess.run([sys.executable, "-m", "game", "render", str(scene), "--out", str(tmp_path / "b.png"),
                             "--size", "64x64", "--no-plugins"], capture_output=True, text=True, env=env,
                            cwd=ROOT, timeout=120)
    assert result.returncode == 0 and "crashes" not in result.stderr


def test_app_without_plugins_still_steps():
    app = App()
    app.add_system(Named("only"))
    app.step(0.1)
    assert app.order()[0].name == "only"
    app.stop()


def test_docs_tutorial_plugin_is_about_30_lines():
    source = textwrap.dedent((ROOT / "tests" / "plugin_samples.py").read_text())
    start = source.index("class SineBrows")
    end = source.index("class Crashes")
    assert len(source[start:end].strip().splitlines()) <= 30


def test_a_broken_deformer_package_is_reported_and_the_rest_works(tmp_path):
    """Two installed deformer packages, one that fails to import and one whose kind takes a built-in name: both
    are reported on stderr, every other kind still works, and a scene naming the broken shape says why."""
    site = tmp_path / "site"
    _fake_distribution(site, "no_such_module_anywhere:BLOB", "mimika.deformers", "blob")
    _fake_distribution(site, "tests.plugin_samples:TAKEN_NAME", "mimika.deformers", "taken")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(site)])}
    scene = grid_scene(tmp_path)

    def check(path) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "game", "check", str(path)], capture_output=True, text=True,
                              env=env, cwd=ROOT, timeout=120)

    result = check(scene)
    assert result.returncode == 0, result.stderr
    assert ("deformer plugin 'blob' (no_such_module_anywhere:BLOB) not loaded: ModuleNotFoundError"
            in result.stderr)
    assert "deformer plugin 'taken' (tests.plugin_samples:TAKEN_NAME) not loaded: ValueError: a deformer kind " \
           "named 'rectangle' exists already" in result.stderr
    broken = tmp_path / "broken.yaml"
    broken.write_text(scene.read_text().replace("shape: rectangle", "shape: blob", 1))
    result = check(broken)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "unknown shape 'blob'" in result.stderr and "no_such_module_anywhere" in result.stderr.splitlines()[-1]


@pytest.mark.parametrize("text, where, message", [
    ("trusted: 5\n", 1, "'trusted' must be a list of names, got '5'"),
    ("trusted:\n  - [a]\n", 2, "'trusted' must be a non-empty text, got a list"),
    ("trusts: [a]\n", 1, "unknown key 'trusts' in the allow list (did you mean 'trusted'?)"),
    ("trusted: [\n", 2, "YAML syntax error"),
    ("- a\n", 1, "the allow list must be a mapping"),
])
def test_a_malformed_allow_list_is_a_clear_error(tmp_path, text, where, message):
    """The allow list decides what code runs: a broken one is never guessed at (exit 2, file:line)."""
    config = tmp_path / "config" / "mimika"
    config.mkdir(parents=True)
    (config / "trusted.yaml").write_text(text)
    scene = grid_scene(tmp_path, GRID_SCENE + "systems: [tests.plugin_samples:SineBrows]\n")
    env = {**os.environ, "PYTHONPATH": str(ROOT), "XDG_CONFIG_HOME": str(tmp_path / "config")}
    result = subprocess.run([sys.executable, "-m", "game", "render", str(scene), "--out", str(tmp_path / "a.png"),
                             "--size", "32x32", "--no-plugins"], capture_output=True, text=True, env=env, cwd=ROOT,
                            timeout=120)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert f"trusted.yaml:{where}: " in result.stderr and message in result.stderr, result.stderr
