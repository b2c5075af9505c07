"""`spread:` diffuses a deformer's basis along the surface: wider, smooth, density-independent, never across a gap."""

from __future__ import annotations

import numpy as np
import pytest

from engine.core.errors import MimikaError
from engine.deform.basis import ADD, ROTATE, Basis
from engine.deform.spread import spread_basis, surface_graph
from engine.scene.build import load_scene
from tests.helpers import grid_obj, write


def plane(n: int, size: float = 2.0, gap_at: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """An n×n flat grid in z = 0; with ``gap_at`` the triangles crossing x = gap_at are left out (a slit)."""
    xs = np.linspace(-size / 2, size / 2, n)
    gx, gy = np.meshgrid(xs, xs)
    pos = np.c_[gx.ravel(), gy.ravel(), np.zeros(n * n)]
    tris = []
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            if gap_at is not None and xs[i] < gap_at < xs[i + 1]:
                continue
            tris += [(a, a + 1, a + n + 1), (a, a + n + 1, a + n)]
    return pos, np.array(tris, dtype=np.int64)


def pull_at_centre(pos: np.ndarray, radius: float) -> Basis:
    index = np.nonzero(np.linalg.norm(pos[:, :2], axis=1) < radius)[0]
    delta = np.zeros((len(index), 3))
    delta[:, 2] = 1.0
    return Basis.linear(index, delta, ADD)


def profile(pos: np.ndarray, basis: Basis, radii: np.ndarray) -> np.ndarray:
    """The displacement along +x at these distances from the centre (nearest vertex)."""
    field = np.zeros(len(pos))
    field[basis.index] = basis.delta[:, 2]
    return np.array([field[np.argmin(np.linalg.norm(pos - [r, 0.0, 0.0], axis=1))] for r in radii])


def test_spread_widens_and_smooths_a_pull_keeping_its_total():
    pos, tris = plane(41)
    graph = surface_graph(pos, tris, np.arange(len(pos)))
    sharp = pull_at_centre(pos, 0.3)
    soft = spread_basis(sharp, graph, 0.2)
    assert soft.count > 2 * sharp.count
    assert np.isclose(soft.delta[:, 2].sum(), sharp.delta[:, 2].sum(), rtol=0.05)
    p = profile(pos, soft, np.array([0.0, 0.3, 0.45, 0.6]))
    assert p[0] < 1.0 and np.all(np.diff(p) < 0) and p[2] > 0.05  # a smooth fall, reaching past the edge


def test_spread_means_the_same_distance_at_any_mesh_density():
    radii = np.array([0.0, 0.3, 0.4, 0.5])
    profiles = []
    for n in (31, 61):
        pos, tris = plane(n)
        graph = surface_graph(pos, tris, np.arange(len(pos)))
        profiles.append(profile(pos, spread_basis(pull_at_centre(pos, 0.3), graph, 0.2), radii))
    assert np.allclose(profiles[0], profiles[1], atol=0.06), profiles


def test_spread_never_crosses_a_slit_the_surface_does_not_join():
    pos, tris = plane(41, gap_at=0.41)
    graph = surface_graph(pos, tris, np.arange(len(pos)))
    soft = spread_basis(pull_at_centre(pos, 0.3), graph, 0.3)
    field = np.zeros(len(pos))
    field[soft.index] = soft.delta[:, 2]
    near, far = field[(pos[:, 0] > 0.3) & (pos[:, 0] < 0.41)], field[pos[:, 0] > 0.41]
    assert near.max() > 0.1 and far.max() == 0.0


def test_spread_keeps_a_rotation_weight_in_unit_range_and_other_objects_untouched():
    pos, tris = plane(31)
    graph = surface_graph(pos, tris, np.arange(len(pos) - 10))  # the last ten are another object
    index = np.r_[np.nonzero(pos[:, 0] > 0.2)[0]]
    basis = Basis.rotation(index, np.ones(len(index)), [0, 0, 0], [1, 0, 0], 0.3)
    soft = spread_basis(basis, graph, 0.2)
    assert soft.kind == ROTATE and soft.weight.min() > 0 and soft.weight.max() <= 1.0
    tail = np.isin(soft.index, np.arange(len(pos) - 10, len(pos)))
    assert np.all(soft.weight[tail] == 1.0)


SCENE = """\
mesh:
  obj: grid.obj
  select: [front]
muscles:
  - name: lift
    type: linear
    attachment: [0.0, 0.9, 0.3]
    insertion: [0.0, 0.1, 0.3]
    angle: 30
    strength: 0.3
    spread: {spread}
"""


def test_spread_in_a_scene_widens_the_muscle_and_bad_values_name_the_line(tmp_path):
    grid_obj(tmp_path / "grid.obj")
    plain = load_scene(write(tmp_path / "plain.yaml", SCENE.format(spread=0)))
    soft = load_scene(write(tmp_path / "soft.yaml", SCENE.format(spread=0.15)))
    assert soft.bases[0].count > plain.bases[0].count
    assert np.all(np.isin(soft.bases[0].index, soft.mesh.positions_of(["front"])))  # not onto the back sheet
    with pytest.raises(MimikaError, match=r"bad\.yaml:11: .spread. must be at least 0, got -1"):
        load_scene(write(tmp_path / "bad.yaml", SCENE.format(spread=-1)))
