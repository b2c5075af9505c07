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
