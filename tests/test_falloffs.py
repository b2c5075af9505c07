"""game.rig.falloffs.fit_falloffs: a linear muscle's falloff written in centimetres follows the muscle's length (and
the zygomatic's, the mouth's width)."""

from __future__ import annotations

import numpy as np
import pytest

from game.rig import standard
from game.rig.falloffs import REFERENCE_CM, fit_falloffs


def reference_landmarks(scale: float) -> dict[str, np.ndarray]:
    """ICT-FaceKit's landmarks (both sides, mirrored) in a head of ``scale`` units per template cm."""
    marks = {n: np.asarray(v) * scale for n, v in REFERENCE_CM.items()}
    marks |= {standard.mirror(n): v * [-1.0, 1.0, 1.0] for n, v in marks.items() if "_R" in n}
    return marks


def fitted(marks: dict[str, np.ndarray], scale: float) -> tuple[list[dict], dict[str, float]]:
    muscles = standard.rig(scale, {}, False)
    return muscles, fit_falloffs(muscles, marks, scale)


@pytest.mark.parametrize("scale", [1.0, 0.1])
def test_on_the_reference_head_the_falloffs_stay_as_written(scale):
    muscles, factors = fitted(reference_landmarks(scale), scale)
    assert {"zygomatic_major_R", "zygomatic_major_L", "levator_labii_R", "depressor_labii_L"} <= set(factors)
    # (the kit's chin lies 0.03 cm off its midline, so the left depressor labii is 0.15 % shorter than the right)
    assert all(f == pytest.approx(1.0, abs=2e-3) for f in factors.values())
    zyg = next(m for m in muscles if m["name"] == "zygomatic_major_R")
    assert zyg["falloff_start"] == pytest.approx(8.84 * scale, rel=1e-3)


def test_a_longer_muscle_gets_longer_falloffs_and_one_without_falloff_none():
    marks = reference_landmarks(1.0)
    marks["lip_corner_R"] = marks["lip_corner_R"] + [0.0, -1.0, 0.0]  # the corner 1 cm lower: the zygomatic longer
    muscles, factors = fitted(marks, 1.0)
    zyg = next(m for m in muscles if m["name"] == "zygomatic_major_R")
    ref = next(s for s in standard.SIDED if s["name"] == "zygomatic_major_R")
    ends = [np.asarray(REFERENCE_CM[ref[k]["at"]]) + ref[k]["offset"] for k in ("attachment", "insertion")]
    length = float(np.linalg.norm(ends[1] - ends[0]))
    longer = float(np.linalg.norm(ends[1] + [0.0, -1.0, 0.0] - ends[0]))
    assert factors["zygomatic_major_R"] == pytest.approx(longer / length, rel=1e-3)
    # the zygomatic's band still starts at the corner and runs to the lips' midpoint as on the reference head
    assert band_fractions(zyg, marks) == pytest.approx(band_fractions(ref, reference_landmarks(1.0)), abs=1e-6)
    assert factors["zygomatic_major_L"] == pytest.approx(1.0, abs=1e-3)  # the other side is untouched
    assert "risorius_R" not in factors  # its falloff defaults to its own length already
    levator = next(m for m in muscles if m["name"] == "levator_labii_R")
    ref_levator = next(s for s in standard.SIDED if s["name"] == "levator_labii_R")
    assert levator["falloff_start"] == pytest.approx(ref_levator["falloff_start"], rel=1e-3)  # not at the corner


def band_fractions(spec: dict, marks: dict[str, np.ndarray]) -> list[float]:
    """Where the lip corner and the lips' midpoint lie in a muscle's falloff band (0 at its start, 1 at its end),
    by distance from its attachment."""
    origin = np.asarray(marks[spec["attachment"]["at"]]) + spec["attachment"]["offset"]
    mid = (np.asarray(marks["upper_lip_center"]) + marks["lower_lip_center"]) / 2.0
    start, end = spec["falloff_start"], spec["falloff_end"]
    return [(float(np.linalg.norm(p - origin)) - start) / (end - start) for p in (marks["lip_corner_R"], mid)]


def test_a_narrower_mouth_narrows_the_zygomatic_s_band_so_the_lips_midline_stays_out_of_it():
    """On a mouth narrower for the muscle's length (Lee Perry-Smith) the lips' midpoint would lie inside the band
    that |AI| alone scales, and the zygomatic would drag the lip centres up with the corner."""
    marks = reference_landmarks(1.0)
    for side, sign in (("R", 1.0), ("L", -1.0)):
        marks[f"lip_corner_{side}"] = marks[f"lip_corner_{side}"] + [sign * 0.5, 0.0, 0.0]  # 1 cm narrower
    muscles, _ = fitted(marks, 1.0)
    zyg = next(m for m in muscles if m["name"] == "zygomatic_major_R")
    ref = next(s for s in standard.SIDED if s["name"] == "zygomatic_major_R")
    assert band_fractions(zyg, marks) == pytest.approx(band_fractions(ref, reference_landmarks(1.0)), abs=1e-6)
    assert zyg["falloff_end"] - zyg["falloff_start"] < ref["falloff_end"] - ref["falloff_start"]
