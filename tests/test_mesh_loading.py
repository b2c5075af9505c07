"""OBJ reading on the real heads and on edge cases: names, welded positions, zone objects, other axes."""

from __future__ import annotations

import numpy as np
import pytest

from engine.geometry.mesh import build_mesh
from engine.geometry.objfile import read_obj
from engine.scene.build import load_scene
from tests.conftest import SHARED, needs_shared
from tests.helpers import GRID_SCENE, grid_obj, write

HEADS = {
    "makehuman_head/makehuman_head.obj": (5482, {"skin", "eye_L", "eye_R", "cornea_L", "cornea_R"}),
    "lee_perry_smith/LeePerrySmith.obj": (8844, {"LeePerrySmith"}),
    "ict_facekit/generic_neutral_mesh.obj": (26719, {"M_Face", "M_BackHead", "M_Teeth", "M_ScleraLeft"}),
}


@pytest.mark.parametrize("name", HEADS)
def test_real_heads_keep_vertex_order_and_object_names(name):
    path = SHARED / name
    needs_shared(path)
    obj = read_obj(path)
    count, parts = HEADS[name]
    assert len(obj.positions) == count  # one position per 'v' line, in file order
    assert parts <= set(obj.parts)
    first_v = next(line for line in path.read_text().splitlines() if line.startswith("v "))
    assert np.allclose(obj.positions[0], [float(x) for x in first_v.split()[1:4]])


def test_seams_split_render_vertices_but_not_positions():
    path = SHARED / "lee_perry_smith/LeePerrySmith.obj"
    needs_shared(path)
    obj = read_obj(path)
    mesh = build_mesh(obj, list(obj.parts), "+y", "+z")
    assert len(mesh.vertex_pos) > len(np.unique(mesh.vertex_pos))  # the UV seams split vertices
    assert len(np.unique(mesh.vertex_pos)) == 8844


def _zone_object_obj(path):
    grid_obj(path)
    text = path.read_text()
    extra = ["v -0.5 0.2 -0.2", "v 0.5 0.2 -0.2", "v 0.5 0.8 0.6", "v -0.5 0.8 0.6"]
    n = sum(1 for line in text.splitlines() if line.startswith("v "))
    lines = text.splitlines()
    last_v = max(i for i, line in enumerate(lines) if line.startswith("v "))
    lines[last_v + 1:last_v + 1] = extra
    lines += ["o zone_brow", f"f {n + 1} {n + 2} {n + 3}", f"f {n + 1} {n + 3} {n + 4}"]
    path.write_text("\n".join(lines) + "\n")


def test_zone_from_a_flat_object_in_the_obj(tmp_path):
    _zone_object_obj(tmp_path / "grid.obj")
    inline = write(tmp_path / "inline.yaml", GRID_SCENE.replace("  select: [front]\n", "  draw: [front, back]\n"
                                                                "  select: [front]\n"))
    by_object = write(tmp_path / "object.yaml", GRID_SCENE.replace(
        "    corners: [[-0.5, 0.2, -0.2], [0.5, 0.2, -0.2], [0.5, 0.8, 0.6], [-0.5, 0.8, 0.6]]",
        "    object: zone_brow"))
    a, b = load_scene(inline), load_scene(by_object)
    assert np.array_equal(a.bases[0].index, b.bases[0].index)
    assert "zone_brow" not in {g.part for g in b.mesh.groups}  # zone objects are used, not drawn


def test_other_axes_select_the_same_vertices(tmp_path):
    """The thesis' Blender scenes are Z up: the same grid rotated to +Z up, -Y front selects the same."""
    y_up = tmp_path / "y"
    z_up = tmp_path / "z"
    for folder in (y_up, z_up):
        folder.mkdir()
    grid_obj(y_up / "grid.obj")
    lines = []
    for line in (y_up / "grid.obj").read_text().splitlines():
        if line.startswith("v "):
            x, y, z = (float(v) for v in line.split()[1:])
            line = f"v {x:.6f} {-z:.6f} {y:.6f}"  # (x, y, z) -> (x, -z, y): up +z, front -y
        lines.append(line)
    (z_up / "grid.obj").write_text("\n".join(lines) + "\n")

    def rotate_points(text: str) -> str:
        import re

        def swap(m):
            x, y, z = (float(v) for v in m.groups())
            return f"[{x}, {-z}, {y}]"
        return re.sub(r"\[(-?[\d.]+), (-?[\d.]+), (-?[\d.]+)\]", swap, text)

    write(y_up / "scene.yaml", GRID_SCENE)
    write(z_up / "scene.yaml", rotate_points(GRID_SCENE).replace("mesh:\n", "mesh:\n  up: +z\n  front: -y\n"))
    a, b = load_scene(y_up / "scene.yaml"), load_scene(z_up / "scene.yaml")
    for basis_a, basis_b in zip(a.bases, b.bases, strict=True):
        assert np.array_equal(basis_a.index, basis_b.index)
        moved_a = np.linalg.norm(basis_a.delta, axis=1)
        moved_b = np.linalg.norm(basis_b.delta, axis=1)
        assert np.allclose(moved_a, moved_b)


def test_extra_obj_files_join_the_mesh(tmp_path):
    """mesh.extra: another OBJ's objects are drawn and named as the first file's; its materials come along."""
    from engine.core.errors import SceneError
    from engine.scene.spec import load_scene_spec

    grid_obj(tmp_path / "grid.obj")
    write(tmp_path / "cap.mtl", "newmtl cap_red\nKd 0.8 0.1 0.1\n")
    write(tmp_path / "cap.obj", "mtllib cap.mtl\nv 0 0 1\nv 1 0 1\nv 0 1 1\no cap\nusemtl cap_red\nf 1 2 3\n")
    scene = load_scene(write(tmp_path / "scene.yaml", GRID_SCENE.replace(
        "  obj: grid.obj\n", "  obj: grid.obj\n  extra: [cap.obj]\n")))
    base = load_scene(write(tmp_path / "plain.yaml", GRID_SCENE))
    assert set(scene.mesh.part_positions) == {*base.mesh.part_positions, "cap"}
    cap = scene.mesh.part_positions["cap"]
    assert np.allclose(scene.mesh.rest[cap], [[0, 0, 1], [1, 0, 1], [0, 1, 1]])
    assert np.array_equal(scene.mesh.rest[: len(base.mesh.rest)], base.mesh.rest), "the first file's order is kept"
    assert scene.obj.materials["cap_red"].diffuse == (0.8, 0.1, 0.1)
    assert np.array_equal(scene.bases[0].index, base.bases[0].index), "zones select from mesh.select as before"
    # an object named in both files, and a missing file: errors that say where
    write(tmp_path / "twin.obj", "v 0 0 1\nv 1 0 1\nv 0 1 1\no front\nf 1 2 3\n")
    with pytest.raises(SceneError, match="object 'front' is in both grid.obj and twin.obj"):
        load_scene(write(tmp_path / "twin.yaml", GRID_SCENE.replace("  obj: grid.obj\n",
                                                                    "  obj: grid.obj\n  extra: [twin.obj]\n")))
    with pytest.raises(SceneError, match="'extra' OBJ file .*gone.obj' not found") as err:
        load_scene_spec(write(tmp_path / "gone.yaml", GRID_SCENE.replace("  obj: grid.obj\n",
                                                                         "  obj: grid.obj\n  extra: [gone.obj]\n")))
    assert err.value.line == 3
