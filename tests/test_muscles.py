"""Muscle kernels against hand-computed values, scene wiring, and the GPU twin (capture == evaluate)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from engine.gl.context import use_headless

use_headless(True)

from engine.core.errors import SceneError  # noqa: E402
from engine.deform.basis import ADD, ROTATE  # noqa: E402
from engine.deform.evaluate import evaluate  # noqa: E402
from engine.deform.influence import pack  # noqa: E402
from engine.deform.kinds.sphincter import sector_weight, sphincter_delta  # noqa: E402
from engine.deform.waters import bulge_delta, linear_delta, sheet_delta, waters_weights  # noqa: E402
from engine.face.rotation import angles_about, jaw_weights, lid_weights  # noqa: E402
from engine.geometry.mesh import face_normal_sums  # noqa: E402
from engine.scene.build import load_scene  # noqa: E402

R2 = math.sqrt(0.5)


# --- Waters linear muscle (eq. 1.8–1.10) --------------------------------------------------------------------

def test_waters_weights_hand_computed():
    a, i = np.zeros(3), np.array([1.0, 0.0, 0.0])
    c30 = math.cos(math.radians(30))
    pts = np.array([
        [1.0, 0.0, 0.0],  # on the axis at Rs: δA = 1, δR = cos 0 = 1
        [0.5, 0.0, 0.0],  # inside Rs: δR = cos((1 - 0.5)·π/2) = cos(π/4)
        [1.5, 0.0, 0.0],  # between Rs and Rf: δR = cos((1.5 - 1)/(2 - 1)·π/2) = cos(π/4)
        [c30, 0.5, 0.0],  # 30° off the axis at |AV| = 1: δA = (cos30 - cos45)/(1 - cos45)
        [R2, R2, 0.0],  # exactly at β = 45°: δA = 0
        [2.5, 0.0, 0.0],  # beyond Rf
        [-1.0, 0.0, 0.0],  # behind the attachment
    ])
    k = waters_weights(pts, a, i, 45.0, 1.0, 2.0)
    expect = [1.0, R2, R2, (c30 - R2) / (1 - R2), 0.0, 0.0, 0.0]
    np.testing.assert_allclose(k, expect, atol=1e-12)


def test_waters_weights_smooth_edge_hand_computed():
    a, i = np.zeros(3), np.array([1.0, 0.0, 0.0])
    c30 = math.cos(math.radians(30))
    da = (c30 - R2) / (1 - R2)
    pts = np.array([
        [1.0, 0.0, 0.0],  # on the axis at Rs: smoothstep(1) = 1, δR = 1
        [0.5, 0.0, 0.0],  # inside Rs: unchanged, cos(π/4)
        [1.5, 0.0, 0.0],  # halfway from Rs to Rf: (1 + cos(π/2))/2 = 0.5
        [1.75, 0.0, 0.0],  # three quarters: (1 + cos(3π/4))/2
        [c30, 0.5, 0.0],  # 30° off the axis at |AV| = 1: smoothstep(δA) = 3δA² − 2δA³
        [R2, R2, 0.0],  # exactly at β = 45°: 0
        [2.5, 0.0, 0.0],  # beyond Rf
    ])
    k = waters_weights(pts, a, i, 45.0, 1.0, 2.0, smooth=True)
    expect = [1.0, R2, 0.5, (1 - R2) / 2, 3 * da**2 - 2 * da**3, 0.0, 0.0]
    np.testing.assert_allclose(k, expect, atol=1e-12)
    # meets 0 flat: just inside the cone's edge the weight is second order in the angle (linear: first order)
    eps = 1e-4
    near = np.array([[math.cos(math.radians(45 - eps)), math.sin(math.radians(45 - eps)), 0.0]])
    linear = waters_weights(near, a, i, 45.0, 1.0, 2.0)[0]
    smooth = waters_weights(near, a, i, 45.0, 1.0, 2.0, smooth=True)[0]
    assert 0.0 < linear < 1e-3 and smooth == pytest.approx(3 * linear**2 - 2 * linear**3, rel=1e-9)
    # and the displacement is still a fixed vector per vertex (an ADD basis): linear in the strength
    d1 = linear_delta(pts, a, i, 45.0, 1.0, 2.0, 0.2, smooth=True)
    np.testing.assert_allclose(d1, -0.2 * np.asarray(expect)[:, None] * pts, atol=1e-12)


def test_linear_delta_moves_toward_attachment():
    a, i = np.array([0.0, 2.0, 0.0]), np.array([0.0, 0.0, 0.0])
    pts = np.array([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    d = linear_delta(pts, a, i, 40.0, 2.0, 3.0, strength=0.25)
    # V = I: δV = -0.25·1·1·(I - A) = (0, 0.5, 0); V halfway: δR = cos(π/4), δV = -0.25·cos(π/4)·(0, -1, 0)
    np.testing.assert_allclose(d, [[0.0, 0.5, 0.0], [0.0, 0.25 * R2, 0.0]], atol=1e-12)


def test_sheet_single_fibre_equals_linear_and_overlaps_average():
    pts = np.random.default_rng(1).uniform(-1, 3, (200, 3))
    a, i = np.array([[0.0, 3.0, 0.0]]), np.array([[0.0, 0.0, 0.0]])
    np.testing.assert_allclose(sheet_delta(pts, a, i, 30.0, (1.0, 1.5), 0.2),
                               linear_delta(pts, a[0], i[0], 30.0, 3.0, 4.5, 0.2), atol=1e-12)
    # two identical fibres: the influence-weighted mean is the single fibre, not twice it
    np.testing.assert_allclose(sheet_delta(pts, np.repeat(a, 2, 0), np.repeat(i, 2, 0), 30.0, (1.0, 1.5), 0.2),
                               linear_delta(pts, a[0], i[0], 30.0, 3.0, 4.5, 0.2), atol=1e-12)


# --- sphincter ----------------------------------------------------------------------------------------------

def test_sphincter_hand_computed():
    pts = np.array([[1.0, 0.0, 0.0], [0.0, 0.5, 0.0], [3.0, 0.0, 0.0], [0.5, 0.0, 0.0]])
    d = sphincter_delta(pts, np.zeros(3), (2.0, 1.0), 0.0, 0.5, 0.1)
    w = math.cos(math.pi / 4)  # elliptical radius 0.5 for the first two
    np.testing.assert_allclose(d[0], [-0.5 * w * 1.0, 0.0, 0.1 * w], atol=1e-12)
    np.testing.assert_allclose(d[1], [0.0, -0.5 * w * 0.5, 0.1 * w], atol=1e-12)
    np.testing.assert_allclose(d[2], 0.0)
    # inside 'inner' the weight is 1: a uniform squeeze (0.25 → 0.5 of the ring radius)
    d = sphincter_delta(pts, np.zeros(3), (2.0, 1.0), 0.5, 0.5, 0.0)
    np.testing.assert_allclose(d[3], [-0.25, 0.0, 0.0], atol=1e-12)


def test_sphincter_sideways_and_smooth_profile():
    pts = np.array([[1.0, 0.5, 0.0]])
    e = math.sqrt(0.5)  # elliptical radius √((1/2)² + (0.5/1)²)
    d = sphincter_delta(pts[:1], np.zeros(3), (2.0, 1.0), 0.0, 0.5, 0.0, squeeze=(0.2, 1.0))
    w = math.cos(e * math.pi / 2)
    np.testing.assert_allclose(d[0], [-0.5 * w * 0.2, -0.5 * w * 0.5, 0.0], atol=1e-12)
    # 'smooth': (1 + cos(e·π))/2, and it meets 0 at the rim with zero slope (no crease there)
    d = sphincter_delta(pts[:1], np.zeros(3), (2.0, 1.0), 0.0, 0.5, 0.1, smooth=True)
    ws = 0.5 * (1.0 + math.cos(e * math.pi))
    np.testing.assert_allclose(d[0], [-0.5 * ws, -0.25 * ws, 0.1 * ws], atol=1e-12)
    near_rim = np.array([[1.98, 0.0, 0.0], [1.99, 0.0, 0.0]])
    z = sphincter_delta(near_rim, np.zeros(3), (2.0, 1.0), 0.0, 0.5, 1.0, smooth=True)[:, 2]
    zc = sphincter_delta(near_rim, np.zeros(3), (2.0, 1.0), 0.0, 0.5, 1.0)[:, 2]
    assert z[1] < 1e-3 and (z[0] - z[1]) / 0.01 < 0.05 < (zc[0] - zc[1]) / 0.01  # flat vs sloped at the rim


def test_bulge_along_normal_with_the_waters_weight():
    pts = np.array([[2.0, 0.0, 0.0], [2.0, 2.0, 0.0], [0.0, 3.0, 0.0]])
    normals = np.array([[0.0, 0.0, 1.0]] * 3)
    a, i = np.zeros(3), np.array([2.0, 0.0, 0.0])
    k = waters_weights(pts, a, i, 50.0, 2.0, 3.0)
    d = bulge_delta(pts, normals, a, i, 50.0, 2.0, 3.0, 0.4)
    np.testing.assert_allclose(d, 0.4 * k[:, None] * normals, atol=1e-12)
    assert d[0, 2] == pytest.approx(0.4) and d[2, 2] == 0.0  # full at Rs on the axis, none outside the cone


def test_sector_weight():
    pts = np.array([[0.0, -1.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
    w = sector_weight(pts, np.zeros(3), (180.0, 360.0), feather=20.0)
    np.testing.assert_allclose(w, [1.0, 0.0, 0.5], atol=1e-12)  # below in, above out, the edge half


# --- rotations ----------------------------------------------------------------------------------------------

def test_angles_about():
    pts = np.array([[0.0, -1.0, 1.0], [0.0, 1.0, 1.0], [5.0, 0.0, 2.0]])
    # axis +x turns +z toward -y (right-hand rule), so points below the front direction have positive angles
    np.testing.assert_allclose(angles_about(pts, np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 0, 1.0])),
                               [45.0, -45.0, 0.0], atol=1e-12)


def test_jaw_weights_split_at_the_mouth_plane():
    pts = np.array([[0.0, -1.0, 1.0], [0.0, 1.0, 1.0], [0.0, -0.02, 1.0], [0.0, -5.0, -1.0]])
    w = jaw_weights(pts, np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 0, 1.0]), (-1.0, 6.0), (60.0, 90.0))
    # 45° below: full; 45° above: none; ~1.1° below: smoothstep((1.15 + 1)/7); 101° below: faded out
    t = (math.degrees(math.atan2(0.02, 1.0)) + 1.0) / 7.0
    np.testing.assert_allclose(w, [1.0, 0.0, t * t * (3 - 2 * t), 0.0], atol=1e-12)


def test_lid_weights_and_closing_keeps_radius():
    axis = np.array([1.0, 0.0, 0.0])
    lid = np.array([0.0, math.sin(math.radians(30)), math.cos(math.radians(30))])
    above = np.array([0.0, math.sin(math.radians(40)), math.cos(math.radians(40))])  # 10° beyond the margin
    below = np.array([0.0, 0.0, 1.0])  # inside the eye opening
    far = np.array([0.0, math.sin(math.radians(80)), math.cos(math.radians(80))])  # 50° beyond: past reach
    w = lid_weights(np.stack([above, below, far]), np.zeros(3), axis, lid, np.array([1.0, 0, 0]),
                    4.0, 12.0, 45.0, 1.3, 2.0)
    np.testing.assert_allclose(w, [1.0, 0.0, 0.0], atol=1e-12)


# --- scenes on a synthetic head -----------------------------------------------------------------------------

def _sphere(center, radius, subdivisions):
    import trimesh

    m = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)
    return np.asarray(m.vertices) + center, np.asarray(m.faces)


def write_head(folder: Path) -> Path:
    """A ball head (radius 10, +Y up, +Z front) with a small ball eye object, as an OBJ."""
    parts = {"skin": _sphere(np.zeros(3), 10.0, 4), "eye_R": _sphere(np.array([-3.0, 3.0, 8.5]), 1.5, 2),
             "teeth": _sphere(np.array([0.0, -4.0, 7.0]), 1.0, 1)}
    lines, offset = [], 0
    for name, (v, f) in parts.items():
        lines.append(f"o {name}")
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in v]
        lines += [f"f {a + 1 + offset} {b + 1 + offset} {c + 1 + offset}" for a, b, c in f]
        offset += len(v)
    path = folder / "ball.obj"
    path.write_text("\n".join(lines) + "\n")
    return path


MUSCLES = """
muscles:
  - {name: zyg, type: linear, attachment: [-6, 2, 6], insertion: [-2.5, -3.5, 9.0], angle: 35, strength: 0.3}
  - {name: slid, type: linear, attachment: [-6, 2, 6], insertion: [-2.5, -3.5, 9.0], slide: true,
     falloff_start: 4, falloff_end: 7, strength: 0.3}
  - name: front
    type: sheet
    attachments: [[-3, 9, 3], [3, 9, 3]]
    insertions: [{at: brow, offset: [-3, 0, 0]}, {at: brow, offset: [3, 0, 0]}]
    fibres: 3
    strength: 0.2
    half_space: {point: {at: brow, offset: [1, 0, 0]}, keep: -x, blend: 2}  # so the GPU test covers it
  - {name: oris, type: sphincter, center: mouth, width: 6, height: 3, depth: 3, strength: 0.4, protrude: 0.5}
  - {name: oculi, type: sphincter, center: mouth, width: 6, height: 3, depth: 3, sector: [180, 360]}
  - {name: cheek, type: sphincter, center: mouth, width: 8, height: 6, depth: 3, sector: [180, 360], sideways: 0.1,
     profile: smooth, protrude: 0.3}
  - {name: bulgy, type: linear, attachment: [0, -4, 6], insertion: [0, -7, 8.5], angle: 50, strength: 0.3,
     bulge: 0.4, slide: true, edge: smooth}
  - {name: jaw, type: jaw, pivot: [0, 0, 0], mouth: mouth, angle: 20, rigid: [teeth], objects: [skin]}
  - {name: lid, type: eyelid, center: [-3, 3, 8.5], lid: [-3, 4.2, 9.4], closed_at: [-3, 2.0, 9.7],
     radius: eye_radius, objects: [skin]}
  - {name: gaze, type: gaze, objects: [eye_R], angle: 25, range: [-1, 1]}
"""


@pytest.fixture(scope="module")
def ball_scene(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("ball")
    write_head(folder)
    (folder / "marks.yaml").write_text("brow: [0, 5.5, 8.4]\nmouth: [0, -3.5, 9.4]\neye_radius: 1.5\n")
    path = folder / "scene.yaml"
    path.write_text("mesh: {obj: ball.obj}\nlandmarks: marks.yaml\n" + MUSCLES)
    return path


def test_every_type_builds(ball_scene):
    scene = load_scene(ball_scene)
    kinds = {d.name: b.kind for d, b in zip(scene.spec.deformers, scene.bases, strict=True)}
    assert kinds == {"zyg": ADD, "slid": ADD, "front": ADD, "oris": ADD, "oculi": ADD, "cheek": ADD, "bulgy": ADD,
                     "jaw": ROTATE, "lid": ROTATE, "gaze": ROTATE}
    assert all(b.count > 0 for b in scene.bases)
    by = dict(zip((d.name for d in scene.spec.deformers), scene.bases, strict=True))
    # slide: displacement is tangent to the skin
    normals = scene.mesh.normals[by["slid"].index]
    assert np.abs(np.sum(by["slid"].delta * normals, axis=1)).max() < 1e-9
    # the lower sector moves skin below the centre, and within the 30° feather (±15°) of its edges
    rel = scene.mesh.rest[by["oculi"].index] - [0.0, -3.5, 9.4]
    assert np.all(rel[:, 1] <= math.tan(math.radians(15)) * np.abs(rel[:, 0]) + 1e-9)
    # teeth below the mouth plane follow fully, the gaze turns the whole eye
    teeth = scene.mesh.part_positions["teeth"]
    w = dict(zip(by["jaw"].index, by["jaw"].weight, strict=True))
    assert {w.get(t, 0.0) for t in teeth} <= {0.0, 1.0} and max(w.get(t, 0.0) for t in teeth) == 1.0
    assert by["gaze"].count == len(scene.mesh.part_positions["eye_R"])
    # sideways 0.1: the squeeze is mostly vertical; a bulge pushes along the normal even with slide
    d = by["cheek"].delta
    assert np.abs(d[:, 0]).max() < 0.3 * np.abs(d[:, 1]).max()
    normals = scene.mesh.normals[by["bulgy"].index]
    assert np.sum(by["bulgy"].delta * normals, axis=1).max() > 0.1


def _evaluate(scene, c):
    mesh = scene.mesh
    inf = pack(scene.bases, mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))
    return evaluate(mesh.rest, mesh.normals, inf, np.asarray(c, float))[0]


def test_eyelid_closes_onto_the_target_and_stays_on_the_eyeball(ball_scene):
    scene = load_scene(ball_scene)
    names = [d.name for d in scene.spec.deformers]
    slot = names.index("lid")
    basis = scene.bases[slot]
    c = np.zeros(len(names))
    c[slot] = 1.0
    pos = _evaluate(scene, c)
    center = np.array([-3.0, 3.0, 8.5])
    full = basis.index[basis.weight > 0.999]
    assert len(full) > 0
    r0 = np.linalg.norm(scene.mesh.rest[full] - center, axis=1)
    np.testing.assert_allclose(np.linalg.norm(pos[full] - center, axis=1), r0, atol=1e-9)
    # the angle is the one from the margin to closed_at
    lid, target = np.array([-3, 4.2, 9.4]), np.array([-3, 2.0, 9.7])
    expect = math.degrees(math.acos(np.dot(lid - center, target - center)
                                    / np.linalg.norm(lid - center) / np.linalg.norm(target - center)))
    assert math.degrees(basis.angle) == pytest.approx(expect, abs=1e-9)


def test_order_independent_and_linear(ball_scene):
    """Evaluated from rest: the same contractions give the same face whatever order muscles fired in."""
    scene = load_scene(ball_scene)
    c = np.array([0.7, 0.3, 0.5, 0.4, 0.6, 0.0, 0.0, 0.0])
    a = _evaluate(scene, c)
    b = _evaluate(scene, c[::-1][::-1].copy())
    np.testing.assert_array_equal(a, b)
    single = [_evaluate(scene, np.eye(8)[k] * c[k]) - scene.mesh.rest for k in range(5)]
    np.testing.assert_allclose(a - scene.mesh.rest, sum(single), atol=1e-12)  # ADD muscles superpose


@pytest.mark.parametrize("bad, message", [
    ("  - {name: m, type: linear, attachment: [0, 0, 0], insertion: [0, 0, 0]}", "coincide"),
    ("  - {name: m, type: linear, attachment: nose, insertion: [0, 0, 9]}", "unknown landmark 'nose'"),
    ("  - {name: m, type: sphincter, center: mouth, width: 6, height: 3}", "missing the required key 'depth'"),
    ("  - {name: m, type: eyelid, center: [0, 0, 0], lid: [0, 1, 9], radius: eye_radus}", "eye_radius"),
    ("  - {name: m, type: gaze, objects: [eye_X]}", "eye_X"),
    ("  - {name: m, type: sphincter, center: mouth, width: 6, height: 3, depth: 3, profile: smoth}", "did you mean"),
    ("  - {name: m, type: linar, attachment: [0, 0, 0], insertion: [0, 0, 9]}", "did you mean 'linear'"),
    ("  - {name: m, type: linear, attachment: [-6, 2, 6], insertion: [-2.5, -3.5, 9.0], half_space: "
     "{point: [0, 0, 0], keep: -y, blend: 1}}", "'keep' must be one of +x, -x"),
    ("  - {name: m, type: sheet, attachments: [[-3, 9, 3], [3, 9, 3]], insertions: [[-3, 5.5, 8.4], [3, 5.5, 8.4]],"
     " half_space: {point: brow, keep: -x}}", "missing the required key 'blend'"),
    ("  - {name: m, type: linear, attachment: [-6, 2, 6], insertion: [-2.5, -3.5, 9.0], half_space: "
     "{point: [0, 0, 0], keep: -x, blend: 0}}", "'blend' must be greater than 0"),
    ("  - {name: m, type: linear, attachment: [-6, 2, 6], insertion: [-2.5, -3.5, 9.0], half_space: "
     "{point: [0, 0, 0], keep: -x, blend: 1, side: 2}}", "unknown key 'side'"),
    ("  - {name: m, type: linear, attachment: [-6, 2, 6], insertion: [-2.5, -3.5, 9.0], half_space: "
     "{point: [20, 0, 0], keep: +x, blend: 1}}", "'half_space' leaves the deformer no vertex"),
])
def test_errors_have_file_and_line(ball_scene, tmp_path, bad, message):
    path = ball_scene.parent / "bad.yaml"
    path.write_text("mesh: {obj: ball.obj}\nlandmarks: marks.yaml\nmuscles:\n" + bad + "\n")
    with pytest.raises(SceneError) as err:
        load_scene(path)
    assert message in str(err.value)
    assert str(err.value).startswith(f"{path}:4:")


# --- half_space: a deformer kept on one side of a plane ------------------------------------------------------

CROSSING = """
muscles:
  - {name: sheet, type: sheet, attachments: [[-3, 9, 3], [1, 9, 3]], insertions: [[-3, 5.5, 8.4], [1, 5.5, 8.4]],
     fibres: 3, strength: 0.2, spread: SPREAD HALF}
  - {name: lin, type: linear, attachment: [-1, 2, 6], insertion: [0.5, -3.5, 9.0], angle: 35, strength: 0.3,
     spread: SPREAD HALF}
"""


@pytest.mark.parametrize("spread", [0.0, 1.0])
def test_half_space_moves_nothing_past_the_plane_and_its_blend(ball_scene, spread):
    """Sheet and linear muscles that reach across x = 0.5: with the option nothing moves past the plane plus half
    the blend (even with a spread, which would carry the motion back over), and far on their side nothing
    changes; in between the displacement is the unclipped one times a smoothstep."""
    plane, blend = 0.5, 2.0
    half = f", half_space: {{point: {{at: brow, offset: [{plane}, -5.5, -8.4]}}, keep: -x, blend: {blend}}}"
    text = "mesh: {obj: ball.obj}\nlandmarks: marks.yaml\n" + CROSSING.replace("SPREAD", str(spread))
    free, kept = ball_scene.parent / f"free{spread}.yaml", ball_scene.parent / f"kept{spread}.yaml"
    free.write_text(text.replace(" HALF", ""))
    kept.write_text(text.replace(" HALF", half))
    a, b = load_scene(free), load_scene(kept)
    rest = a.mesh.rest
    for before, after in zip(a.bases, b.bases, strict=True):
        x_before = rest[before.index, 0]
        assert (x_before > plane + 0.5 * blend + 0.5).any(), "the unclipped muscle must reach past the plane"
        assert rest[after.index, 0].max() < plane + 0.5 * blend  # nothing at or past the blend's far edge
        full = dict(zip(before.index, before.delta, strict=True))
        d = np.array([full[i] for i in after.index])
        x = rest[after.index, 0]
        t = np.clip((plane - x) / blend + 0.5, 0.0, 1.0)
        np.testing.assert_allclose(after.delta, d * (t * t * (3 - 2 * t))[:, None], atol=1e-12)
        far = before.index[x_before < plane - 0.5 * blend]  # far on its own side: exactly as without the option
        assert len(far) > 0 and set(far) <= set(after.index)
        by = dict(zip(after.index, after.delta, strict=True))
        np.testing.assert_array_equal(np.array([by[i] for i in far]), np.array([full[i] for i in far]))


def test_half_space_weights_of_a_mirrored_pair_sum_to_one():
    from engine.deform.muscle import half_space_weight

    x = np.linspace(-3.0, 3.0, 61)
    right, left = half_space_weight(x, 0.0, "-x", 2.0), half_space_weight(x, 0.0, "+x", 2.0)
    np.testing.assert_allclose(right + left, 1.0, atol=1e-12)
    assert right[x <= -1.0].min() == 1.0 and right[x >= 1.0].max() == 0.0 and right[30] == 0.5
    assert np.all(np.diff(right) <= 0.0)


def test_half_space_fades_a_rotation_s_weight(ball_scene):
    from engine.core.schema import PointRef
    from engine.deform.basis import Basis
    from engine.deform.muscle import keep_half_space

    scene = load_scene(ball_scene)
    index = np.arange(len(scene.mesh.rest))
    basis = Basis.rotation(index, np.ones(len(index)), np.zeros(3), [1.0, 0.0, 0.0], 0.3)
    out = keep_half_space(basis, scene.context, {"point": PointRef(xyz=(0.0, 0.0, 0.0)), "keep": "+x",
                                                 "blend": 1.0, "__line__": 1})
    x = scene.mesh.rest[out.index, 0]
    assert out.kind == ROTATE and x.min() > -0.5 and out.angle == basis.angle
    assert np.all(out.weight[x >= 0.5] == 1.0)


# --- GPU == CPU ---------------------------------------------------------------------------------------------

def test_gpu_matches_numpy_for_every_muscle_type(ball_scene, gl_window):
    from engine.deform.evaluate import rotation_uniforms
    from engine.ecs.components import DeformState
    from engine.ecs.runtime import make_app
    from engine.gl.capture import capture
    from engine.gl.offscreen import render_offscreen
    from engine.gl.systems import add_gl_systems

    scene = load_scene(ball_scene)
    app = make_app(scene)
    renderer = add_gl_systems(app)
    render_offscreen(app, 32, 32)  # one frame: selection packs the influence, deformation uploads it
    influence = app.get(DeformState).influence
    mesh = scene.mesh
    rng = np.random.default_rng(7)
    for _ in range(3):
        c = rng.uniform(-0.2, 1.0, len(scene.bases))
        mats, pivots = rotation_uniforms(influence, c)
        gpu_pos, gpu_nrm = capture(renderer, c, mats, pivots)
        cpu_pos, cpu_nrm = evaluate(mesh.rest, mesh.normals, influence, c)
        err = np.abs(gpu_pos - cpu_pos[mesh.vertex_pos]).max()
        assert err <= 1e-4 * mesh.size, err
        assert np.abs(gpu_nrm - cpu_nrm[mesh.vertex_pos]).max() < 1e-3
