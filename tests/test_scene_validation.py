"""Scene files: every mistake is reported as file:line: message, unknown keys included."""

from __future__ import annotations

from pathlib import Path

import pytest

from engine.core.errors import SceneError
from engine.scene.build import load_scene
from engine.scene.spec import load_scene_spec
from tests.helpers import GRID_SCENE, grid_scene, write


def error_of(folder: Path, text: str) -> str:
    path = grid_scene(folder, text)
    with pytest.raises(SceneError) as info:
        load_scene(path, {"X": "the editor (reset)"})
    return str(info.value)


def test_valid_grid_scene_loads(tmp_path):
    scene = load_scene(grid_scene(tmp_path))
    assert [d.name for d in scene.spec.deformers] == ["rect", "tri", "overlap"]
    assert all(b.count > 0 for b in scene.bases)


@pytest.mark.parametrize(
    ("edit", "line", "fragment"),
    [
        (("  - name: rect\n", "  - name: rect\n    colour: red\n"), 6, "unknown key 'colour'"),
        (("    shape: rectangle\n", "    shape: rectangel\n"), 6, "did you mean 'rectangle'"),
        (("    keys: {increase: Q", "    keyz: {increase: Q"), 8, "did you mean 'keys'"),
        (("  select: [front]\n", "  select: [fronts]\n"), 3, "did you mean 'front'"),
        (("  obj: grid.obj", "  obj: missing.obj"), 2, "not found"),
        (("increase: Q,", "increase: X,"), 8, "already bound to the editor"),
        (("decrease: F}", "decrease: Q}"), 12, "key Q is already bound to 'rect'"),
        (("decrease: F}", "decrease: QQ}"), 12, "'QQ' is not a key name"),
        (("- name: overlap", "- name: tri"), 13, "duplicate name 'tri'"),
        (("  - name: rect\n", "  - name: rect\n    range: [1, -1]\n"), 6, "reversed"),
        (("  - name: rect\n", "  - name: rect\n    rate: fast\n"), 6, "'rate' must be a number"),
        (("  - name: rect\n", "  - name: rect\n    rate: .nan\n"), 6, "finite"),
        (("[0.8, -0.7, -0.2]]", "[1.6, 0.5, -0.2]]"), 11, "collinear"),
        (("[0.8, -0.7, -0.2]]", "[0.8, -0.7, -0.2], [1, 1, 1]]"), 11, "3 corners"),
        (("    shape: triangle\n", "    shape: triangle\n    object: nothing\n"), 9, "exactly one of"),
    ],
)
def test_errors_name_file_line_and_expectation(tmp_path, edit, line, fragment):
    old, new = edit
    assert old in GRID_SCENE
    message = error_of(tmp_path, GRID_SCENE.replace(old, new, 1))
    assert fragment in message
    assert f"scene.yaml:{line}:" in message or (fragment == "not found" and "missing.obj" in message)


def test_zone_selecting_nothing_is_an_error(tmp_path):
    text = GRID_SCENE.replace("[[-0.5, 0.2, -0.2], [0.5, 0.2, -0.2], [0.5, 0.8, 0.6], [-0.5, 0.8, 0.6]]",
                              "[[5, 5, -0.2], [6, 5, -0.2], [6, 6, 0.6], [5, 6, 0.6]]")
    assert "selects no vertex" in error_of(tmp_path, text)


def test_depth_test_drops_the_back_sheet(tmp_path):
    # The corners span depth -0.2..0.6: the back sheet at z = -1 projects into the zone but is not selected.
    scene = load_scene(grid_scene(tmp_path))
    back = scene.mesh.part_positions["back"]
    assert not set(scene.bases[0].index) & set(back)


def test_yaml_syntax_error_has_line(tmp_path):
    message = error_of(tmp_path, GRID_SCENE.replace("    shape: triangle", "    shape: [triangle"))
    assert "YAML syntax error" in message and "scene.yaml:" in message


def test_yaml_tags_cannot_construct_objects(tmp_path):
    text = "mesh: !!python/object/apply:os.system ['echo pwned']\n"
    path = write(tmp_path / "evil.yaml", text)
    with pytest.raises(SceneError) as info:
        load_scene_spec(path)
    assert "evil.yaml:1:" in str(info.value) and "not allowed" in str(info.value)


def test_empty_and_wrong_top_level(tmp_path):
    with pytest.raises(SceneError, match="empty"):
        load_scene_spec(write(tmp_path / "empty.yaml", ""))
    with pytest.raises(SceneError, match="must be a mapping"):
        load_scene_spec(write(tmp_path / "list.yaml", "- 1\n- 2\n"))
    with pytest.raises(SceneError, match="missing the required key 'mesh'"):
        load_scene_spec(write(tmp_path / "nomesh.yaml", "zones: []\n"))


def test_landmark_points_resolve_and_unknown_landmark_fails(tmp_path):
    write(tmp_path / "marks.yaml", "top_left: [-0.5, 0.8, 0.6]\nscale: 2\n")
    text = GRID_SCENE.replace("mesh:\n", "landmarks: marks.yaml\nmesh:\n").replace(
        "[-0.5, 0.8, 0.6]]", "{at: top_left, offset: [0, 0, 0]}]", 1)
    scene = load_scene(grid_scene(tmp_path, text))
    assert scene.bases[0].count > 0
    bad = text.replace("at: top_left", "at: top_lft")
    message = error_of(tmp_path, bad)
    assert "unknown landmark 'top_lft'" in message and "did you mean 'top_left'" in message


def test_every_error_of_a_file_is_reported_at_once_in_file_order(tmp_path):
    """A copied scene: the OBJ (line 2), a zone's keys and range (lines 6-9), a missing landmarks file (line 16)
    and a FACS file (line 17) — one run names them all, in the order they appear, each as file:line."""
    text = (GRID_SCENE.replace("  obj: grid.obj", "  obj: models/grid.obj")
            .replace("  - name: rect\n", "  - name: rect\n    colour: red\n    range: [1, -1]\n")
            .replace("decrease: F}", "decrease: QQ}")
            + "landmarks: marks.yaml\naction_units: library/facs.yaml\n")
    path = grid_scene(tmp_path, text)
    with pytest.raises(SceneError) as info:
        load_scene_spec(path)
    lines = str(info.value).splitlines()
    assert [line.split(": ", 1)[0].rsplit(":", 1)[-1] for line in lines] == ["2", "6", "7", "14", "18", "19"]
    assert "models/grid.obj" in lines[0] and "not found" in lines[0]
    assert "unknown key 'colour'" in lines[1] and "reversed" in lines[2] and "'QQ' is not a key name" in lines[3]
    assert "marks.yaml" in lines[4] and "library/facs.yaml" in lines[5]
    assert all(line.startswith(f"{path}:") for line in lines)


def test_deformers_that_select_nothing_are_all_reported(tmp_path):
    far = "[[5, 5, -0.2], [6, 5, -0.2], [6, 6, 0.6], [5, 6, 0.6]]"
    text = (GRID_SCENE.replace("[[-0.5, 0.2, -0.2], [0.5, 0.2, -0.2], [0.5, 0.8, 0.6], [-0.5, 0.8, 0.6]]", far)
            .replace("[[0.0, -0.6, -0.2], [0.7, -0.6, -0.2], [0.7, 0.5, 0.6], [0.0, 0.5, 0.6]]", far))
    message = error_of(tmp_path, text)
    assert [line.split(":")[-2] for line in message.splitlines()] == ["5", "13"]


def test_a_long_list_of_errors_is_cut_at_the_limit(tmp_path):
    from engine.core.errors import SceneErrors

    bad = "".join(f"  - name: z{i}\n    shape: rectangle\n    rate: fast\n"
                  f"    corners: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n" for i in range(30))
    path = grid_scene(tmp_path, GRID_SCENE.replace("zones:\n", "zones:\n" + bad))
    with pytest.raises(SceneErrors) as info:
        load_scene_spec(path)
    lines = str(info.value).splitlines()
    assert len(info.value.errors) == 30 and len(lines) == SceneErrors.LIMIT + 1
    assert lines[-1] == "... and 10 more errors (fix these first)"
    assert lines[0].endswith(":7: 'rate' must be a number, got 'fast'")


def test_paths_resolve_against_the_scene_folder_not_the_working_directory(tmp_path, monkeypatch):
    (tmp_path / "scenes").mkdir()
    path = grid_scene(tmp_path / "scenes")
    write(tmp_path / "scenes" / "marks.yaml", "top_left: [-0.5, 0.8, 0.6]\n")
    path.write_text("landmarks: marks.yaml\n" + GRID_SCENE)
    monkeypatch.chdir(tmp_path)
    spec = load_scene_spec(Path("scenes") / "scene.yaml")
    assert spec.obj_path == (tmp_path / "scenes" / "grid.obj").resolve() and spec.landmarks["top_left"]


def test_check_prints_each_error_on_its_own_line_and_exits_2(tmp_path, capsys):
    from game.cli import main

    text = GRID_SCENE.replace("  obj: grid.obj", "  obj: missing.obj").replace("    keys: {increase: Q",
                                                                                "    keyz: {increase: Q")
    code = main(["check", str(grid_scene(tmp_path, text))])
    err = capsys.readouterr().err.splitlines()
    assert code == 2 and len(err) == 2 and all(line.startswith("mimika: ") for line in err)
    assert "missing.obj" in err[0] and "did you mean 'keys'" in err[1] and "Traceback" not in "".join(err)


def test_the_default_camera_target_is_on_the_face_not_inside_the_head(tmp_path):
    import numpy as np

    from engine.ecs.runtime import make_app
    from engine.ecs.world import camera
    from engine.geometry.camera import front_target
    from tests.conftest import ROOT

    ball = np.random.default_rng(3).normal(size=(4000, 3))
    ball /= np.linalg.norm(ball, axis=1, keepdims=True)
    target = front_target(ball * [1.0, 1.3, 1.1], np.eye(3), 3.0)
    assert np.allclose(target, [0.0, 0.0, 1.1], atol=0.02)  # the front pole, not the centre
    path = write(tmp_path / "head.yaml", f"mesh:\n  obj: {ROOT}/data/head/head.obj\n  draw: [skin]\n")
    app = make_app(load_scene(path))
    try:
        cam = camera()
        front = cam.target @ cam.frame[2]
        assert front > 9.0, f"the target lies on the face's front (depth {front:.1f} cm; the box centre is ~1 cm)"
    finally:
        app.stop()
