"""Falloff radii that follow the head: a linear muscle's falloff written in centimetres, scaled by the muscle's
length on this head over its length on ICT-FaceKit, where the standard rig was tuned (``fit_falloffs``; called by
``game.rig.write`` before the reach calibration of ``game.rig.calibrate``)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from game.rig import standard

GAIN_LIMITS = (1 / 3, 3.0)  # outside this the landmarks, not the strengths, are wrong: leave them as written
# (Lee Perry-Smith's tall forehead needs 0.53 for the inner frontalis: a Waters pull grows with the distance from
# its attachment)


# ICT-FaceKit's landmarks as `mimika rig` finds them (template cm, scene frame; its OBJ divided by the rig's scale
# 1.009, frame identity), where the standard rig's falloffs were tuned: the points that anchor a linear muscle with
# an explicit falloff. Printed by ``python -m game.rig.reference`` on the kit's OBJ.
REFERENCE_CM = {
    "eye_R_center": [-3.067, 3.582, 7.924],
    "upper_lip_center": [0.000, -2.610, 11.753],
    "zygomatic_origin_R": [-5.380, 0.338, 8.591],
    "lip_corner_R": [-2.400, -3.510, 10.225],
    "chin": [-0.033, -7.543, 10.268],
    "lower_lip_center": [0.000, -4.010, 11.528],
}


def _length(spec: dict[str, Any], point: Callable[[str], np.ndarray]) -> float:
    """|AI| of a linear muscle whose offsets are in the same axes and units as ``point``'s landmarks."""
    ends = [point(spec[k]["at"]) + np.asarray(spec[k]["offset"], dtype=np.float64) for k in ("attachment", "insertion")]
    return float(np.linalg.norm(ends[1] - ends[0]))


def fit_falloffs(muscles: list[dict[str, Any]], landmarks: dict[str, Any], scale: float) -> dict[str, float]:
    """Scale each written linear muscle's explicit falloff radii (in place) by its length |AI| on this head over
    its length on ICT-FaceKit; returns the factors. ``muscles`` as ``standard.rig`` writes them (offsets in the
    OBJ's axes and units), ``landmarks`` in OBJ coordinates, ``scale`` OBJ units per template cm.

    A falloff left out defaults to the muscle's own length, so it follows the head; one written in centimetres
    does not. On Lee Perry-Smith the zygomatic's full-effect radius ended 0.92 eye distances from its
    attachment and the lip corner lay at 1.04 (ICT-FaceKit: 1.005 and 1.03), so the corner got 0.58 of the
    muscle's pull (ICT 0.97), which the reach calibration, matching the peak, cannot see: AU12R moved the corner
    0.59 of the artist's. As fractions of |AI| the corner lies where it does on ICT (1.03 of the radius) and gets
    0.98 of the pull. Factors outside ``GAIN_LIMITS`` are left alone (a landmark is wrong there)."""
    table = {s["name"]: s for s in standard.SIDED + standard.MIDLINE
             if s["type"] == "linear" and s.get("falloff_start") is not None
             and {s["attachment"]["at"], s["insertion"]["at"]} <= set(REFERENCE_CM)}
    out = {}
    for spec in muscles:
        ref = table.get(standard.right_name(spec["name"]))
        if ref is None or spec.get("falloff_start") is None:
            continue
        at_ref = _length(ref, lambda n: np.asarray(REFERENCE_CM[n], dtype=np.float64))
        here = _length(spec, lambda n: np.asarray(landmarks[n], dtype=np.float64))
        factor = here / (at_ref * scale)
        if not GAIN_LIMITS[0] <= factor <= GAIN_LIMITS[1]:
            continue
        band = _lip_band(spec, ref, landmarks, scale) if ref["insertion"]["at"] == "lip_corner_R" else None
        for key in ("falloff_start", "falloff_end"):
            if spec.get(key) is not None:
                spec[key] = spec[key] * factor if band is None else band[0] + band[1] * ref[key] * scale
        out[spec["name"]] = factor
    return out


def _lip_band(spec: dict[str, Any], ref: dict[str, Any], landmarks: dict[str, Any],
              scale: float) -> tuple[float, float] | None:
    """For a muscle inserting at a lip corner: the map r -> a + b·r of distances from its attachment (reference
    head, OBJ units, to this head) that sends the corner and the lips' midpoint (between the lip centres) where
    they lie on ICT-FaceKit; None where it would not keep the band's order.

    The zygomatic's falloff band runs from the corner (full effect) to about the midline, and |AI| alone does not
    place it: on Lee Perry-Smith, whose mouth is narrower for the muscle's length than ICT's (0.45 of the eye
    distance, ICT 0.57), the mouth's centre lay 0.60 of the way through the band (ICT 0.79) and the zygomatic
    dragged the upper lip's centre about 6x as far up, sideways and back (per eye distance) as on ICT, lifting
    the whole mouth where the smile curves it; with this map 2.4x (its lip_lift holds the rest: AU12R moves that
    centre 1.3x the artist's, was 2.2x)."""
    def dists(point: Callable[[str], np.ndarray], origin: np.ndarray, side: str) -> tuple[float, float]:
        mid = (point("upper_lip_center") + point("lower_lip_center")) / 2.0
        return (float(np.linalg.norm(point(f"lip_corner_{side}") - origin)), float(np.linalg.norm(mid - origin)))

    names = ("upper_lip_center", "lower_lip_center", spec["insertion"]["at"])
    if not all(n in landmarks for n in names):
        return None
    def ref_point(name: str) -> np.ndarray:
        return np.asarray(REFERENCE_CM[name], dtype=np.float64) * scale

    def here_point(name: str) -> np.ndarray:
        return np.asarray(landmarks[name], dtype=np.float64)

    corner_ref, mid_ref = dists(ref_point, ref_point(ref["attachment"]["at"])
                                + np.asarray(ref["attachment"]["offset"]) * scale, "R")
    side = spec["insertion"]["at"][-1]
    corner, mid = dists(here_point, here_point(spec["attachment"]["at"])
                        + np.asarray(spec["attachment"]["offset"], dtype=np.float64), side)
    if mid - corner <= 0.0 or mid_ref - corner_ref <= 0.0:
        return None
    b = (mid - corner) / (mid_ref - corner_ref)
    return corner - b * corner_ref, b
