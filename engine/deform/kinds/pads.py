"""Soft pads of tissue: a few balls of skin, each carried along its own vector, fading smoothly to their rims.

A muscle pulls skin toward a bone; the tissue it pushes aside (a fat pad bulging as the muscle over it shortens,
skin bunched ahead of a squeeze) moves in broad fields no cone or ring describes. A ``pads`` deformer is the sum
of such fields: vertex v moves by Σₖ wₖ(v) · moveₖ, with wₖ = (1 − (|v − centreₖ| / radiusₖ)²)² inside the ball
and 0 outside — 1 at the centre, meeting 0 with zero slope at the rim, so no pad leaves a crease. It is linear in
the moves, so the GPU, the numpy twin and glTF carry it as a plain ADD basis, and a field fitted to a target shape
by least squares is written as pads directly (game/rig/standard.py: AU6). ``spread`` blurs it along the skin as
for every deformer.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field, check_mapping
from engine.core.yamlio import LineList
from engine.deform.basis import Basis
from engine.deform.muscle import HALF_SPACE, OBJECTS, muscle_basis
from engine.deform.registry import MUSCLES, BuildContext, DeformerType, register

MAX_PADS = 64  # a limit on work per vertex, far above what a hand or a fit writes

PAD_FIELDS = {
    "center": Field("point", "centre of the ball of tissue", required=True),
    "radius": Field("float", "the ball's radius: the weight falls from 1 at the centre to 0 here, mesh units",
                    required=True, extra={"positive": True}),
    "move": Field("vec3", "where the tissue at the centre moves at contraction 1, mesh units, in the scene frame "
                  "(x right, y up, z front)", required=True),
}


def pad_weight(points: np.ndarray, centre: np.ndarray, radius: float) -> np.ndarray:
    """(1 − s²)², s = |p − centre| / radius, inside the ball; 0 outside. Its slope is 0 at s = 1 (no crease at
    the rim) and at the centre, and it needs no square root."""
    s2 = np.sum((points - centre) ** 2, axis=1) / max(radius * radius, 1e-300)  # a radius² that underflows: none
    return np.where(s2 < 1.0, (1.0 - np.minimum(s2, 1.0)) ** 2, 0.0)


def pads_delta(points: np.ndarray, centres: np.ndarray, radii: np.ndarray, moves: np.ndarray) -> np.ndarray:
    """Σₖ wₖ(p) · moveₖ for every point (all in one frame)."""
    delta = np.zeros_like(points, dtype=np.float64)
    for centre, radius, move in zip(centres, radii, moves, strict=True):
        delta += pad_weight(points, centre, float(radius))[:, None] * move[None, :]
    return delta


def read_pads(params: dict[str, Any], ctx: BuildContext) -> list[dict[str, Any]]:
    """Each entry of ``pads`` checked against PAD_FIELDS (unknown keys and bad values say the entry's line)."""
    items = params["pads"]
    line = params["__lines__"].get("pads", params["__line__"])
    if not isinstance(items, LineList) or not items:
        raise ctx.fail("'pads' must be a non-empty list of {center, radius, move} mappings", line)
    if len(items) > MAX_PADS:
        raise ctx.fail(f"'pads' has {len(items)} entries; at most {MAX_PADS} are allowed", line)
    return [check_mapping(ctx, item, PAD_FIELDS, f"pad {i + 1}") for i, item in enumerate(items)]


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    pads = read_pads(params, ctx)
    centres = np.array([ctx.point(p["center"]) for p in pads], dtype=np.float64)
    radii = np.array([p["radius"] for p in pads], dtype=np.float64)
    # moves are written in the scene frame (as a zone's direction), so a scene reads the same whatever the OBJ's
    # axes; the weights only need distances, which the frame does not change
    moves = ctx.from_frame(np.array([p["move"] for p in pads], dtype=np.float64))
    index = ctx.candidates(params["objects"])
    points = ctx.mesh.rest[index]
    near = np.zeros(len(index), dtype=bool)
    for centre, radius in zip(centres, radii, strict=True):
        near |= np.sum((points - centre) ** 2, axis=1) < radius * radius
    if not near.any():
        raise ctx.fail("no pad reaches a vertex of the mesh (check the centres, radii and 'objects')",
                       params["__lines__"].get("pads", params["__line__"]))
    index, points = index[near], points[near]
    return muscle_basis(params, ctx, index, pads_delta(points, centres, radii, moves))


PADS = register(DeformerType(
    "pads", MUSCLES,
    {"pads": Field("list", "the balls of tissue: a list of {center: point, radius: length, move: [x, y, z]}",
                   required=True),
     "objects": OBJECTS,
     "half_space": HALF_SPACE},
    _build,
    "Pads: soft balls of tissue, each moved along its own vector, fading smoothly to 0 at its rim.",
))
