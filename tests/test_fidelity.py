"""The hand-tuned ICT-FaceKit rig against the kit's artist ARKit shapes at intensity 1.0, with no fitted scale:
the figures docs/fidelity.md reports, held as limits so a change to the rig tables or data/facs.yaml that weakens
an action unit or an expression fails here (benchmarks/ict_fidelity.py computes them)."""

from __future__ import annotations

import pytest

from benchmarks import ict_fidelity
from engine.scene.build import load_scene

# Floors above the goal, where an AU's margin is the point of a change: AU6 (cheekSquint) was 0.77 before the
# cheek pads (docs/fidelity.md) and meets the goal by 0.04, which an edit of the pads must not quietly give back;
# AU12 went from 0.92 to 0.93 with lip_lift and AU26 from 0.966 to 0.971 with the corners held (lips_part soft).
FLOORS = {"AU6R": 0.88, "AU6L": 0.88, "AU12R": 0.925, "AU12L": 0.922, "AU26": 0.968}


@pytest.fixture(scope="module")
def fields() -> ict_fidelity.Fields:
    return ict_fidelity.Fields(load_scene(ict_fidelity.SCENE))


def test_every_action_unit_at_intensity_one_matches_its_artist_shape(fields):
    rows = ict_fidelity.compare(fields, ict_fidelity.load_deltas(fields.drawn), with_fit=False)
    assert len(rows) == len(ict_fidelity.PAIRS)
    for row in rows:
        cos_ok, ratio_ok = ict_fidelity.meets(row)
        assert cos_ok and ratio_ok, row
        assert row["cosine"] >= FLOORS.get(row["au"], ict_fidelity.COSINE_GOAL), row


def test_the_seven_expressions_match_the_artist_shapes_driven_by_the_same_recipe(fields):
    rows = ict_fidelity.compare_expressions(fields)
    assert [r["expression"] for r in rows] == list(ict_fidelity.FACES)
    for row in rows:
        assert row["cosine"] >= 0.85 and 0.8 <= row["ratio"] <= 1.3, row
