"""Selection and the thesis zone deformers against hand-computed values, and eq. 3.1 blending."""

from __future__ import annotations

import numpy as np
import pytest

from engine.deform.basis import ADD, BLEND, Basis
from engine.deform.evaluate import evaluate
from engine.deform.influence import pack
from engine.deform.kinds.rectangle import in_rectangle, rectangle_delta
from engine.deform.kinds.triangle import in_triangle, triangle_delta
from engine.deform.zone import depth_mask
from engine.geometry.mesh import face_normal_sums
from engine.scene.build import load_scene
from tests.helpers import grid_scene

TRI = np.array([[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [0.0, 4.0, 0.0]])


def test_triangle_sign_test_by_hand():
    # Edge AB: u=(4,0), n=(0,4), c=0 → 4y; BC: u=(-4,4), n=(-4,-4), c=16 → 16-4x-4y; CA: n=(4,0) → 4x... signs
    pts = np.array([[1, 1, 0], [3.9, 0.05, 0], [2, 2, 0], [2.1, 2.1, 0], [-0.1, 1, 0], [1, -0.1, 0]], float)
    assert in_triangle(pts, TRI).tolist() == [True, True, True, False, False, False]
    # Winding must not matter: the test accepts all-positive or all-negative.
    assert in_triangle(pts, TRI[::-1]).tolist() == [True, True, True, False, False, False]


def test_rectangle_uses_corner_extremes_in_the_front_plane():
    corners = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 1], [0, 1, 1]], float)
    pts = np.array([[1, 0.5, 9], [2.01, 0.5, 0], [0, 0, 0], [1, 1.2, 0]], float)
    assert in_rectangle(pts, corners).tolist() == [True, False, True, False]


def test_depth_filter_keeps_only_the_corner_depth_range():
    corners = np.array([[0, 0, -0.2], [1, 0, 0.6], [0, 1, 0.6]], float)
    pts = np.array([[0.1, 0.1, 0.0], [0.1, 0.1, -1.0], [0.1, 0.1, 0.7]], float)
    assert depth_mask(pts, corners, 0.0).tolist() == [True, False, False]
    assert depth_mask(pts, corners, 0.15).tolist() == [True, False, True]
    assert (in_triangle(pts, corners) & depth_mask(pts, corners, 0.0)).tolist() == [True, False, False]


def test_rectangle_deformer_thesis_values():
    corners = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], float)
    v = np.array([[1.0, 0.25, 0.0], [1.0, 1.0, 0.0]])
    d = rectangle_delta(v, corners, ratio=-0.1, anchor="top", feather=0.0)
    # height moves by (z_root − z) = 0.75 at contraction 1, depth by −0.1 × that; the top edge stays.
    np.testing.assert_allclose(d, [[0, 0.75, -0.075], [0, 0, 0]])
    d = rectangle_delta(v, corners, ratio=-0.1, anchor="bottom", feather=0.0)
    np.testing.assert_allclose(d, [[0, 0.25, -0.025], [0, 1.0, -0.1]])


def test_triangle_deformer_eq_1_12():
    # Root A at the origin, B=(4,2), C=(4,-2): S=(4,0), |CS|=2. V=(2,0.5): d=0.5 → w=(2-0.5)/2=0.75.
    corners = np.array([[0, 0, 0], [4, 2, 0], [4, -2, 0]], float)
    v = np.array([[2.0, 0.5, 0.0], [3.0, 0.0, 0.0]])
    d = triangle_delta(v, corners, root=0, feather=0.0)
    np.testing.assert_allclose(d, [[1.5, 0.375, 0.0], [3.0, 0.0, 0.0]])


def test_feather_removes_the_tear_at_the_free_edges():
    corners = np.array([[0, 0, 0], [4, 2, 0], [4, -2, 0]], float)
    edge = np.array([[4.0, 0.0, 0.0], [2.0, 1.0, 0.0]])  # on BC, and on AB
    assert np.abs(triangle_delta(edge, corners, 0, feather=0.3)).max() < 1e-12
    assert np.abs(triangle_delta(edge, corners, 0, feather=0.0)).max() > 0.5


def _two_zone_influence(rest: np.ndarray):
    tris = np.array([[0, 1, 2]])
    d1 = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    d2 = np.array([[0.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]])
    bases = [Basis.linear(np.arange(3), d1, BLEND), Basis.linear(np.arange(3), d2, BLEND)]
    return pack(bases, rest, tris, face_normal_sums(rest, tris))


def test_overlap_blend_is_thesis_eq_3_1():
    rest = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    infl = _two_zone_influence(rest)
    c = np.array([0.5, 0.25])
    pos, _ = evaluate(rest, np.tile([0, 0, 1.0], (3, 1)), infl, c)
    # V = Σ V_i·Cf_i / Σ Cf_i with V_i = V0 + Cf_i·D_i
    v1 = rest[0] + 0.5 * np.array([1.0, 0, 0])
    v2 = rest[0] + 0.25 * np.array([0, 2.0, 0])
    np.testing.assert_allclose(pos[0], (v1 * 0.5 + v2 * 0.25) / 0.75)
    np.testing.assert_allclose(pos[1], rest[1] + 0.25 * np.array([0, 1.0, 0]))  # only zone 2 moves it
    np.testing.assert_allclose(pos[2], rest[2])


def test_additive_kind_sums():
    rest = np.zeros((3, 3))
    rest[1, 0] = rest[2, 1] = 1
    tris = np.array([[0, 1, 2]])
    d = np.ones((3, 3))
    infl = pack([Basis.linear(np.arange(3), d, ADD), Basis.linear(np.arange(3), 2 * d, ADD)], rest, tris,
                face_normal_sums(rest, tris))
    pos, _ = evaluate(rest, np.tile([0, 0, 1.0], (3, 1)), infl, np.array([0.5, 0.25]))
    np.testing.assert_allclose(pos, rest + 1.0)


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    return load_scene(grid_scene(tmp_path_factory.mktemp("grid")))


def _influence(scene):
    return pack(scene.bases, scene.mesh.rest, scene.mesh.triangles,
                face_normal_sums(scene.mesh.rest, scene.mesh.triangles))


def test_zero_contraction_is_rest_and_reset_is_exact(grid):
    infl = _influence(grid)
    rng = np.random.default_rng(1)
    for _ in range(5):
        evaluate(grid.mesh.rest, grid.mesh.normals, infl, rng.uniform(-1, 1, 3))
    pos, nrm = evaluate(grid.mesh.rest, grid.mesh.normals, infl, np.zeros(3))
    assert np.array_equal(pos, grid.mesh.rest)
    np.testing.assert_allclose(nrm, grid.mesh.normals, atol=1e-12)


def test_result_does_not_depend_on_deformer_order(grid):
    infl = _influence(grid)
    c = np.array([0.7, -0.4, 0.3])
    pos, _ = evaluate(grid.mesh.rest, grid.mesh.normals, infl, c)
    order = [2, 0, 1]
    swapped = pack([grid.bases[i] for i in order], grid.mesh.rest, grid.mesh.triangles,
                   face_normal_sums(grid.mesh.rest, grid.mesh.triangles))
    pos2, _ = evaluate(grid.mesh.rest, grid.mesh.normals, swapped, c[order])
    np.testing.assert_allclose(pos, pos2, atol=1e-12)
