"""The ``pads`` muscle kind (engine/deform/kinds/pads.py): soft balls of tissue, each moved along its own vector."""

from __future__ import annotations

import re

import numpy as np
import pytest

from engine.core.errors import SceneError
from engine.deform.basis import ADD
from engine.deform.kinds.pads import pad_weight, pads_delta
from engine.scene.build import load_scene
from game.rig import standard
from tests.conftest import ROOT
from tests.helpers import grid_obj, write

PADS = """\
muscles:
  - name: pads
    type: pads
    pads:
      - {center: [-0.3, 0.2, 0.3], radius: 0.6, move: [0.0, 0.1, 0.05]}
      - {center: [0.4, -0.3, 0.25], radius: 0.5, move: [-0.08, 0.0, 0.0]}
"""


def scene_of(folder, text: str, mesh: str = "mesh: {obj: grid.obj, select: [front]}\n"):
    grid_obj(folder / "grid.obj")
    return write(folder / "scene.yaml", mesh + text)


def test_pad_weight_is_one_at_the_centre_and_meets_zero_flat_at_the_rim():
    points = np.array([[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.5]])
    np.testing.assert_allclose(pad_weight(points, np.zeros(3), 1.0), [1.0, 0.5625, 0.0, 0.0])
    s = np.array([[0.999, 0.0, 0.0], [0.998, 0.0, 0.0]])
    slope = np.diff(pad_weight(s, np.zeros(3), 1.0))[0] / 0.001
    assert abs(slope) < 0.02  # the slope at the rim is 0 (it is 8 (1 − s²) s: ≈ 0.016 here)


def test_pads_add_up_and_are_linear_in_their_moves():
    rng = np.random.default_rng(3)
    points = rng.uniform(-1.0, 1.0, (200, 3))
    centres, radii = np.array([[0.0, 0.0, 0.0], [0.5, 0.2, 0.0]]), np.array([0.8, 0.6])
    moves = np.array([[0.0, 1.0, 0.0], [0.3, 0.0, 0.2]])
    both = pads_delta(points, centres, radii, moves)
    one = pads_delta(points, centres[:1], radii[:1], moves[:1])
    two = pads_delta(points, centres[1:], radii[1:], moves[1:])
    np.testing.assert_allclose(both, one + two, atol=1e-15)
    np.testing.assert_allclose(pads_delta(points, centres, radii, 2.5 * moves), 2.5 * both, atol=1e-15)


def test_a_pads_muscle_builds_the_field_of_its_pads(tmp_path):
    scene = load_scene(scene_of(tmp_path, PADS))
    basis = scene.bases[0]
    assert basis.kind == ADD
    front = scene.mesh.part_positions["front"]
    assert set(basis.index) <= set(front)  # mesh.select only: the back sheet never moves
    rest = scene.mesh.rest
    expect = pads_delta(rest[front], np.array([[-0.3, 0.2, 0.3], [0.4, -0.3, 0.25]]), np.array([0.6, 0.5]),
                        np.array([[0.0, 0.1, 0.05], [-0.08, 0.0, 0.0]]))
    moved = np.zeros_like(rest)
    moved[basis.index] = basis.delta
    np.testing.assert_allclose(moved[front], expect, atol=1e-12)
    far = np.linalg.norm(rest[front] - [-0.3, 0.2, 0.3], axis=1) > 0.6
    far &= np.linalg.norm(rest[front] - [0.4, -0.3, 0.25], axis=1) > 0.5
    assert far.any() and not np.isin(front[far], basis.index).any()


def test_moves_are_in_the_scene_frame(tmp_path):
    """An OBJ whose up is +z: 'move: [0, 1, 0]' (scene up) moves the skin along the mesh's +z."""
    text = "muscles:\n  - {name: p, type: pads, pads: [{center: [0, -0.3, 0], radius: 5, move: [0, 0.1, 0]}]}\n"
    scene = load_scene(scene_of(tmp_path, text, "mesh: {obj: grid.obj, up: +z, front: -y, select: [front]}\n"))
    delta = scene.bases[0].delta
    assert np.abs(delta[:, :2]).max() < 1e-12 and delta[:, 2].max() > 0.05


def test_spread_blurs_the_pads_along_the_skin(tmp_path):
    plain = load_scene(scene_of(tmp_path, PADS)).bases[0]
    spread = load_scene(scene_of(tmp_path, PADS.replace("type: pads", "type: pads\n    spread: 0.3"))).bases[0]
    assert spread.count > plain.count  # the fade reaches past the balls' rims
    assert np.abs(spread.delta).max() < np.abs(plain.delta).max()


@pytest.mark.parametrize("pads, message", [
    ("[{center: [0, 0, 0], radius: 1, move: [0, 1, 0], raduis: 2}]", "unknown key 'raduis' in pad 1"),
    ("[{center: [0, 0, 0], move: [0, 1, 0]}]", "pad 1 is missing the required key 'radius'"),
    ("[{center: [0, 0, 0], radius: 1, move: [0, 1, 0]}, {center: [0, 0, 0], radius: -1, move: [0, 1, 0]}]",
     "'radius' must be greater than 0"),
    ("[{center: [0, 0, 0], radius: 1, move: [0, 1]}]", "'move' must be a list of 3 numbers"),
    ("[{center: nose, radius: 1, move: [0, 1, 0]}]", "unknown landmark 'nose'"),
    ("[]", "'pads' must be a non-empty list"),
    ("{center: [0, 0, 0]}", "'pads' must be a list"),
    ("[[0, 0, 0]]", "pad 1 must be a mapping"),
    ("[{center: [9, 9, 9], radius: 1, move: [0, 1, 0]}]", "no pad reaches a vertex"),
])
def test_bad_pads_say_file_line_and_what_was_expected(tmp_path, pads, message):
    path = scene_of(tmp_path, f"muscles:\n  - name: p\n    type: pads\n    pads: {pads}\n")
    with pytest.raises(SceneError) as err:
        load_scene(path)
    assert message in str(err.value)
    assert str(err.value).startswith(f"{path}:"), str(err.value)
    assert ":5:" in str(err.value), str(err.value)  # the 'pads' line (flow lists: one line)


def test_gpu_matches_numpy_for_pads(tmp_path, gl_window):
    from tests.test_gpu_cpu import gpu_and_cpu

    scene = load_scene(scene_of(tmp_path, PADS.replace("type: pads", "type: pads\n    spread: 0.2")))
    gpu, cpu, gpu_n, cpu_n, rest = gpu_and_cpu(scene, np.array([0.8]))
    assert np.linalg.norm(cpu - rest, axis=1).max() > 0.05
    assert np.abs(gpu - cpu).max() <= 1e-4 * scene.mesh.size
    assert np.abs(gpu_n - cpu_n).max() <= 1e-3


@pytest.mark.parametrize(("name", "most"), [("cheek_pads", 6), ("brow_pads", 16), ("smile_pads", 18),
                                            ("nose_pads", 16), ("lip_press", 16), ("frown_pads", 6)])
def test_the_rig_mirrors_scales_and_turns_its_pads(name, most):
    """AU6's, AU4's, AU12's, AU9's, AU23's and AU15's pads in game/rig/standard.py: the left side is the mirror of the
    right, lengths and moves scale with the head, centres' offsets turn into the OBJ's axes while moves stay in the
    scene frame."""
    frame = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])  # rows right, up, front: +z up
    muscles = {m["name"]: m for m in standard.rig(0.1, {}, False, frame)}
    right, left = muscles[f"{name}_R"], muscles[f"{name}_L"]
    table = next(s for s in standard.SIDED if s["name"] == f"{name}_R")
    assert len(right["pads"]) == len(left["pads"]) == len(table["pads"]) <= most
    for spec, r, lf in zip(table["pads"], right["pads"], left["pads"], strict=True):
        dx, dy, dz = spec["center"]["offset"]
        at = r["center"]["at"]
        sided = at.endswith("_R") or "_R_" in at
        assert sided or not (at.endswith("_L") or "_L_" in at)  # the person's right, or a midline landmark
        assert lf["center"]["at"] == (standard.mirror(at) if sided else at)
        np.testing.assert_allclose(r["center"]["offset"], [0.1 * dx, -0.1 * dz, 0.1 * dy], atol=1e-5)
        np.testing.assert_allclose(lf["center"]["offset"], [-0.1 * dx, -0.1 * dz, 0.1 * dy], atol=1e-5)
        assert r["radius"] == pytest.approx(0.1 * spec["radius"]) and lf["radius"] == r["radius"]
        np.testing.assert_allclose(r["move"], 0.1 * np.asarray(spec["move"]), atol=1e-6)
        np.testing.assert_allclose(lf["move"], [-r["move"][0], r["move"][1], r["move"][2]], atol=1e-12)


def test_the_scene_format_example_builds_on_the_bundled_head(tmp_path):
    text = (ROOT / "docs" / "scene-format.md").read_text(encoding="utf-8")
    block = next(b for b in re.findall(r"```yaml\n(.*?)```", text, flags=re.DOTALL) if "type: pads" in b)
    head = ROOT / "data" / "head"
    path = write(tmp_path / "scene.yaml", f"mesh: {{obj: {head / 'head.obj'}, select: [skin]}}\n"
                                          f"landmarks: {head / 'landmarks.yaml'}\nmuscles:\n{block}")
    basis = load_scene(path).bases[0]
    assert basis.count > 100 and np.abs(basis.delta).max() > 0.05


def test_the_auto_rig_carries_the_cheek_brow_and_smile_pads_to_ict(tmp_path):
    """`mimika rig` on ICT-FaceKit writes the pads from landmarks: AU6 keeps the goal with the rig's own landmarks
    (0.88 measured, docs/rigging.md), not only on the hand-placed ones (tests/test_fidelity.py), and AU4's brow
    pads still carry the artist's brow (0.953 measured; 0.898 without them), AU12's smile pads the smile (0.955;
    0.938 without them), AU9's nose pads the sneer (0.949; 0.904 without them)."""
    from benchmarks import ict_fidelity
    from tests.test_rig import HEADS, mimika

    scene = tmp_path / "ict.yaml"
    result = mimika("rig", str(HEADS["ict"][0]), "--out", str(scene), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "type: pads" in scene.read_text()
    fields = ict_fidelity.Fields(load_scene(scene))
    least = {"AU6R": 0.86, "AU6L": 0.86, "AU4R": 0.93, "AU4L": 0.93, "AU12R": 0.945, "AU12L": 0.945,
             "AU9R": 0.93, "AU9L": 0.93}
    pairs = [p for p in ict_fidelity.PAIRS if p[0] in least]
    for row in ict_fidelity.compare(fields, ict_fidelity.load_deltas(fields.drawn), pairs, with_fit=False):
        assert row["cosine"] >= least[row["au"]] and all(ict_fidelity.meets(row)), row
