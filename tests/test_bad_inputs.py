"""The bad-input corpus (tests/bad_inputs/cases.yaml): every mistake a user can make gives exit status 2, a
message that names the file and line (or the option) and what was expected, and no traceback.

Cases run in-process through ``game.cli.main`` (fast); those marked ``subprocess: true`` also run as a real
``python -m game`` to prove the exit status the shell sees. A sample of the scene-file cases is replayed as live
edits of a running scene (engine.ecs.reload) to show the editor's HUD gets the same message instead of a crash.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pytest
import yaml

from game.cli import main
from tests.helpers import GRID_SCENE, grid_obj
from tests.test_cli import mimika

HERE = Path(__file__).resolve().parent / "bad_inputs"
MANIFEST = yaml.safe_load((HERE / "cases.yaml").read_text(encoding="utf-8"))
CASES: list[dict[str, Any]] = MANIFEST["cases"]
IDS = [case["id"] for case in CASES]


@pytest.fixture(autouse=True)
def keep_session_context(gl_window):
    """In-process renders open and close their own window, which leaves no GL context current; later tests
    share the session's hidden window, so make it current again."""
    yield
    gl_window.switch_to()


def scene_text(case: dict[str, Any]) -> str:
    scene = case.get("scene")
    if scene is None:
        return GRID_SCENE
    if isinstance(scene, str):
        return (HERE / "files" / scene[1:]).read_text(encoding="latin-1") if scene.startswith("@") else scene
    text = GRID_SCENE
    for old, new in scene.get("replace", []):
        assert old in text, f"{case['id']}: '{old}' is not in GRID_SCENE"
        text = text.replace(old, new, 1)
    return text + scene.get("append", "")


def prepare(case: dict[str, Any], folder: Path) -> list[str]:
    """Write the case's files into ``folder``; return its command line."""
    files: dict[str, str] = case.get("files", {})
    if "grid.obj" not in files:
        grid_obj(folder / "grid.obj")
    for name, content in files.items():
        target = folder / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if content.startswith("@"):
            shutil.copyfile(HERE / "files" / content[1:], target)
        else:
            target.write_text(content, encoding="utf-8")
    scene = case.get("scene")
    if isinstance(scene, str) and scene.startswith("@"):  # copied as bytes: some are deliberately not UTF-8
        shutil.copyfile(HERE / "files" / scene[1:], folder / "scene.yaml")
    else:
        (folder / "scene.yaml").write_text(scene_text(case), encoding="utf-8")
    args: list[Any] = case.get("args", ["check", "{scene}"])
    flat = [a for item in args for a in (item if isinstance(item, list) else [item])]  # YAML aliases nest lists
    return [str(a).format(scene=folder / "scene.yaml", tmp=folder) for a in flat]


def test_corpus_is_big_and_well_formed():
    assert len(CASES) >= 50
    assert len(set(IDS)) == len(IDS), "case ids must be unique"
    for case in CASES:
        assert case["expect"], case["id"]
        assert set(case) <= {"id", "scene", "files", "args", "expect", "exit", "subprocess"}, case["id"]


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_bad_input(case, tmp_path, capsys):
    argv = prepare(case, tmp_path)
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    err = capsys.readouterr().err
    assert code == case.get("exit", 2), err
    assert "Traceback" not in err
    for fragment in case["expect"]:
        assert fragment in err, f"{case['id']}: expected {fragment!r} in:\n{err}"
    if code == 2 and argv[0] != "frobnicate":
        # one 'mimika: ' line says it all: where (file:line or --option) and what was expected
        assert any(line.startswith("mimika: ") for line in err.splitlines()), err
    assert not (tmp_path / "pwned.txt").exists()


@pytest.mark.parametrize("case", [c for c in CASES if c.get("subprocess")], ids=lambda c: c["id"])
def test_bad_input_real_exit_status(case, tmp_path):
    result = mimika(*prepare(case, tmp_path))
    assert result.returncode == case.get("exit", 2), result.stderr
    assert "Traceback" not in result.stderr
    for fragment in case["expect"]:
        assert fragment in result.stderr


def _live_cases() -> list[dict[str, Any]]:
    """Scene-file mistakes that can be made while the editor runs: edits of GRID_SCENE checked by `check`."""
    return [c for c in CASES if isinstance(c.get("scene", {}), dict) and "files" not in c and "args" not in c
            and c.get("exit", 2) == 2]


def test_live_reload_shows_the_corpus_errors(tmp_path):
    """The same mistakes saved into a running scene: the HUD's error names the same file:line and problem, the
    running scene is kept, and fixing the file clears the error."""
    import os
    import time

    from engine.ecs.reload import ReloadStatus, SceneWatcher
    from engine.ecs.runtime import make_app
    from engine.ecs.world import names
    from engine.scene.build import load_scene
    from game.keymap import reserved

    cases = _live_cases()
    assert len(cases) >= 30
    path = tmp_path / "scene.yaml"
    grid_obj(tmp_path / "grid.obj")
    path.write_text(GRID_SCENE)
    app = make_app(load_scene(path, reserved()))
    watcher = SceneWatcher(reserved(), interval=0.0)
    app.add_system(watcher)
    app.step(1 / 60)
    status = app.get(ReloadStatus)
    stamp = time.time()

    def save(text: str) -> None:
        nonlocal stamp
        path.write_text(text)
        stamp += 2  # a new mtime every save, whatever the file system's timestamp resolution
        os.utime(path, (stamp, stamp))
        app.step(1 / 60)

    try:
        for case in cases:
            save(scene_text(case))
            assert status.error, case["id"]
            assert "Traceback" not in status.error
            if "needs a restart" not in status.error:  # mesh edits are refused whole, with their own message
                for fragment in case["expect"]:
                    assert fragment in status.error, f"{case['id']}: {fragment!r} not in {status.error!r}"
            assert names() == ["rect", "tri", "overlap"], case["id"]  # the running scene is untouched
            save(GRID_SCENE)
            assert status.error is None, case["id"]
    finally:
        app.stop()
