"""The lip_part kind (engine/face/kinds/lip_part.py): touching lips told apart along the surface, so they part."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from engine.core.errors import SceneError
from engine.deform.basis import ROTATE, rotation_matrix
from engine.deform.evaluate import evaluate
from engine.deform.influence import pack
from engine.face.kinds.lip_part import lower_lip_side, surface_distances
from engine.geometry.mesh import face_normal_sums
from engine.scene.build import load_scene
from tests.conftest import DEFAULT_SCENE


def test_surface_distances_walk_the_edges():
    # a square split into two triangles: the diagonal 0-2 is an edge, 1-3 is not
    points = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [5, 5, 5]])
    tris = np.array([[0, 1, 2], [0, 2, 3]])
    d = surface_distances(points, tris, [1, 0], limit=10.0)
    np.testing.assert_allclose(d[0, :4], [1.0, 0.0, 1.0, 2.0])  # 1 → 3 goes round (two edges), not across
    np.testing.assert_allclose(d[1, :4], [0.0, 1.0, math.sqrt(2.0), 1.0])
    assert np.isinf(d[:, 4]).all()  # not on any triangle: never reached
    assert np.isinf(surface_distances(points, tris, [1], limit=1.5)[0, 3])  # beyond the limit


def test_lower_lip_side():
    inf = np.inf
    du = np.array([3.0, 1.0, 2.0, inf, 1.0, inf])
    dl = np.array([1.0, 3.0, 2.0, 1.0, inf, inf])
    # nearer the lower seed: 1; nearer the upper: 0; equal (a lip corner): ½; only one reached: that side
    np.testing.assert_allclose(lower_lip_side(du, dl, 0.5), [1.0, 0.0, 0.5, 1.0, 0.0, 0.0])


SLIT = 2  # the lips touch for |x| < SLIT (grid steps of 0.5 from -4 to 4, at z = 10)


def write_mouth(folder: Path) -> tuple[Path, dict[str, int]]:
    """A flat face at z = 10 whose row y = 0 is split for |x| < 2: the lower lip's copies of those vertices lie
    on the upper lip's (the lips touch) but share no triangle with it."""
    n = 17
    xs = -4.0 + 0.5 * np.arange(n)
    index: dict[tuple[int, int], int] = {}
    verts: list[tuple[float, float, float]] = []
    for j in range(n):
        for i in range(n):
            index[i, j] = len(verts)
            verts.append((xs[i], xs[j], 10.0))
    lower: dict[int, int] = {}
    for i in range(n):
        if abs(xs[i]) < SLIT:
            lower[i] = len(verts)
            verts.append((xs[i], 0.0, 10.0))
    mid = 8  # y = 0

    def at(i: int, j: int, below: bool) -> int:
        return lower[i] if below and j == mid and i in lower else index[i, j]

    faces = []
    for j in range(n - 1):
        below = j == mid - 1  # the row of quads under the lip line uses the lower copies
        for i in range(n - 1):
            a, b, c, d = at(i, j, below), at(i + 1, j, below), at(i + 1, j + 1, below), at(i, j + 1, below)
            faces += [(a, b, c), (a, c, d)]
    lines = ["o skin"] + [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in verts]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    path = folder / "mouth.obj"
    path.write_text("\n".join(lines) + "\n")
    return path, {"upper": index[mid, mid], "lower": lower[mid], "corner": index[12, mid],
                  "chin": index[mid, 0], "nose": index[mid, 16]}


SCENE = """\
mesh: {obj: mouth.obj}
muscles:
  - {name: jaw, type: jaw, pivot: [0, 0, 0], mouth: [0, 0, 10], angle: 20}
  - {name: part, type: lip_part, pivot: [0, 0, 0], mouth: [0, 0, 10], angle: 20, upper: [0, 0.5, 10],
     lower: [0, -0.5, 10], corner: [2, 0, 10]}
"""


@pytest.fixture(scope="module")
def mouth_scene(tmp_path_factory) -> tuple[Path, dict[str, int]]:
    folder = tmp_path_factory.mktemp("mouth")
    _, marks = write_mouth(folder)
    path = folder / "scene.yaml"
    path.write_text(SCENE)
    return path, marks


def _weights(basis, size: int) -> np.ndarray:
    w = np.zeros(size)
    w[basis.index] = basis.weight
    return w


def test_weights_complete_the_jaw_on_the_lower_lip_only(mouth_scene):
    path, v = mouth_scene
    scene = load_scene(path)
    jaw, part = scene.bases
    assert part.kind == ROTATE and part.angle == pytest.approx(math.radians(20.0))
    size = len(scene.mesh.rest)
    wj, wp = _weights(jaw, size), _weights(part, size)
    # where the lips touch the jaw's plane weight is the same for both lips; lip_part adds the rest below
    assert wj[v["upper"]] == pytest.approx(wj[v["lower"]])
    assert wj[v["upper"]] + wp[v["upper"]] == pytest.approx(wj[v["upper"]])
    assert wj[v["lower"]] + wp[v["lower"]] == pytest.approx(1.0)
    # nothing above the mouth, nothing far below it (the jaw carries the chin), never more than the whole turn
    assert wp[v["nose"]] == 0.0 and wp[v["chin"]] == pytest.approx(0.0, abs=1e-12)
    assert np.all(wj + wp <= 1.0 + 1e-12)
    # at the lip corner, where the two walks are about as long, part of the way
    assert wp[v["corner"]] > 0.0 and wj[v["corner"]] + wp[v["corner"]] < 1.0


def test_jaw_with_lip_part_opens_the_mouth(mouth_scene):
    path, v = mouth_scene
    scene = load_scene(path)
    mesh = scene.mesh
    inf = pack(scene.bases, mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))

    def gap(c) -> float:
        pos = evaluate(mesh.rest, mesh.normals, inf, np.asarray(c, float))[0]
        return float(np.linalg.norm(pos[v["upper"]] - pos[v["lower"]]))

    turned = rotation_matrix(np.array([1.0, 0, 0]), math.radians(20.0)) @ mesh.rest[v["lower"]]
    full = float(np.linalg.norm(turned - mesh.rest[v["lower"]]))
    assert gap([1.0, 0.0]) < 1e-9  # the jaw alone drags both lips along: the mouth stays sealed
    assert gap([1.0, 1.0]) == pytest.approx(full * (1.0 - _weights(scene.bases[0], len(mesh.rest))[v["upper"]]),
                                            rel=1e-6)
    assert 0.0 < gap([0.0, 0.3]) < gap([0.0, 1.0])  # lip_part alone parts the lips (AU25)


def test_corner_on_the_mouth_is_an_error(mouth_scene, tmp_path):
    path, _ = mouth_scene
    bad = path.parent / "bad.yaml"
    bad.write_text(SCENE.replace("corner: [2, 0, 10]", "corner: [0, 0, 10]"))
    with pytest.raises(SceneError, match="'corner' must not be the 'mouth' point") as err:
        load_scene(bad)
    assert str(err.value).startswith(f"{bad}:5:")


def test_the_generated_heads_mouth_sack_opens_with_the_jaw_and_keeps_its_roof():
    """The bundled head's mouth object is a sack hung from the lips with teeth and a tongue inside. The sack used
    to turn whole with the jaw (its mean angle is below the mouth plane), which opened a see-through gap between
    its roof and the upper teeth; now it is split along itself: roof still, floor with the jaw."""
    scene = load_scene(DEFAULT_SCENE)
    mesh = scene.mesh
    lips = next(b for b, d in zip(scene.bases, scene.spec.deformers, strict=True) if d.kind.name == "lip_part")
    weight = _weights(lips, len(mesh.rest))
    sack = mesh.positions_of(["mouth"])
    up = mesh.frame[1]
    height = mesh.rest[sack] @ up
    landmarks = scene.spec.landmarks
    roof = sack[height > np.asarray(landmarks["upper_lip_center"]) @ up]
    floor = sack[height < np.asarray(landmarks["lower_lip_center"]) @ up]
    assert len(roof) > 20 and len(floor) > 20
    assert weight[roof].mean() < 0.25, "the roof stays with the skull (its sides blend into the floor)"
    top = roof[mesh.rest[roof] @ up > np.percentile(mesh.rest[roof] @ up, 75)]
    assert weight[top].max() < 0.05
    assert weight[floor].mean() > 0.6, "the floor turns with the jaw (its far end, the throat, by half)"
    right, front = mesh.frame[0], mesh.frame[2]
    mouth = np.asarray(landmarks["mouth_center"])
    rel = mesh.rest[floor] - mouth
    midline = floor[(np.abs(rel @ right) < 0.5) & (rel @ front > -5.0)]  # cm: the floor under the tongue
    assert len(midline) > 5 and weight[midline].min() > 0.85, "behind the lower lip it goes (nearly) all the way"
