"""The mouth's shape in the smile and the open jaw on the hand-tuned ICT rig, at ICT-FaceKit's own landmark vertices,
against the kit's artist shapes (docs/fidelity.md, "AU12" and "AU26"): the smile lifts the whole mouth, not only
the corners, and the open jaw holds the corners between the lips (an oval, not a wide drop)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from benchmarks import ict_fidelity
from engine.scene.build import load_scene
from game.rig import standard
from tests.conftest import SHARED, needs_shared

LANDMARKS = SHARED / "ict_facekit" / "vertex_indices.json"
CORNER_R, CORNER_L, UPPER, LOWER = 48, 54, 51, 57  # of ICT's 68 landmarks


@pytest.fixture(scope="module")
def mouth():
    needs_shared(LANDMARKS)
    fields = ict_fidelity.Fields(load_scene(ict_fidelity.SCENE))
    lm = np.array(json.loads(LANDMARKS.read_text())["idx_to_landmark_verts"])
    rows = {i: int(np.searchsorted(fields.drawn, lm[i])) for i in (CORNER_R, CORNER_L, UPPER, LOWER)}
    assert all(fields.drawn[r] == lm[i] for i, r in rows.items())
    deltas = np.load(ict_fidelity.DELTAS)

    def artist(shapes: list[str]) -> np.ndarray:
        return sum(deltas[s].astype(np.float64)[fields.drawn] for s in shapes)

    return fields, rows, artist


def test_the_smile_lifts_both_lip_centres_with_the_corners(mouth):
    fields, rows, artist = mouth
    ours, art = fields({"AU12": 1.0}), artist(["mouthSmile_R", "mouthSmile_L"])
    for i in (UPPER, LOWER):  # ARKit: upper 0.35 cm, lower 0.40 cm up; without lip_lift 0.20 and 0.00
        assert ours[rows[i], 1] >= 0.7 * art[rows[i], 1], (i, ours[rows[i]], art[rows[i]])
    for i in (CORNER_R, CORNER_L):  # the corner still moves about as far as the artist's
        assert 0.85 <= np.linalg.norm(ours[rows[i]]) / np.linalg.norm(art[rows[i]]) <= 1.15


def test_the_open_jaw_holds_the_lip_corners(mouth):
    fields, rows, artist = mouth
    for au, lower_drop in (("AU26", 3.0), ("AU27", 4.5)):
        ours = fields({au: 1.0})
        lower = -ours[rows[LOWER], 1]
        assert lower >= lower_drop, (au, lower)  # the lips still part as far
        for i in (CORNER_R, CORNER_L):  # ARKit's jawOpen: 0.37x; lips_part soft 0.2 gave 0.63x
            assert 0.35 <= -ours[rows[i], 1] / lower <= 0.55, (au, i, ours[rows[i]], lower)
    art = artist(["jawOpen"])
    assert 0.3 <= art[rows[CORNER_R], 1] / art[rows[LOWER], 1] <= 0.45  # what the limits above stand for


def test_lip_lift_left_is_the_mirror_of_the_right():
    specs = {s["name"]: s for s in standard.rig(1.0, {}, False)}
    right, left = specs["lip_lift_R"]["pads"], specs["lip_lift_L"]["pads"]
    assert len(right) == len(left) <= 3
    for r, m in zip(right, left, strict=True):
        assert m["center"]["offset"] == [-r["center"]["offset"][0], *r["center"]["offset"][1:]]
        assert m["move"] == [-r["move"][0], *r["move"][1:]] and m["radius"] == r["radius"]
    half = {s["name"]: s for s in standard.rig(0.5, {}, False)}["lip_lift_R"]["pads"]
    assert half[1]["radius"] == pytest.approx(0.5 * right[1]["radius"])  # moves and radii scale with the head
    assert half[1]["move"] == pytest.approx([0.5 * v for v in right[1]["move"]])
