"""The thesis' triangle zone (eq. 1.12): vertices move away from the root corner A, fully on the line from A to
the midpoint of the opposite side, fading to nothing at that side's ends."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field
from engine.deform.basis import BLEND, Basis
from engine.deform.registry import ZONES, BuildContext, DeformerType, register
from engine.deform.zone import ZONE_FIELDS, fade, feather_of, select_inside, zone_corners, zone_slide


def in_triangle(coords: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """The thesis' sign test: a·x + b·y + c has one sign for all three edges (boundary counts as inside)."""
    xy = coords[:, :2]
    signs = []
    for k in range(3):
        a_pt, b_pt = corners[k, :2], corners[(k + 1) % 3, :2]
        p, q = b_pt - a_pt
        a, b = -q, p
        c = -a * a_pt[0] - b * a_pt[1]
        signs.append(a * xy[:, 0] + b * xy[:, 1] + c)
    s = np.stack(signs, axis=1)
    return np.all(s >= 0.0, axis=1) | np.all(s <= 0.0, axis=1)


def triangle_delta(coords: np.ndarray, corners: np.ndarray, root: int, feather: float = 0.0,
                   side_feather: float | None = None) -> np.ndarray:
    """V' = V + c · w · (V − A) with w = (|CS| − d) / |CS| (eq. 1.12): full pull on the line from the root A
    to S, the midpoint of the opposite side, fading to nothing at that side's ends. ``feather`` fades toward
    the far side, ``side_feather`` (default the same) toward the sides AB and AC."""
    a = corners[root]
    b, c = corners[(root + 1) % 3], corners[(root + 2) % 3]
    s = 0.5 * (b + c)
    half = np.linalg.norm((c - s)[:2])
    axis = (s - a)[:2]
    length = np.linalg.norm(axis)
    axis = axis / length
    rel = coords[:, :2] - a[:2]
    d = np.abs(rel[:, 0] * axis[1] - rel[:, 1] * axis[0])
    w = np.clip((half - d) / half, 0.0, 1.0)
    along = rel @ axis / length  # 0 at the root, 1 on the far side
    # the side fades are bands of one width along AB and AC (a fraction of the far side's half-width), not a
    # fraction of the local width: that narrowed to nothing at the root and folded the skin there
    inside_side = (along * half - d) / half  # 0 on the sides AB and AC, growing inward
    edge = fade(1.0 - along, feather)
    # V − A in the front plane (the thesis' formula is 2D): the same motion for every depth at one place, so a
    # fold of the skin seen end-on (the lip seam at the mouth corner) moves as one piece instead of folding over;
    # in 3D (the root floats centimetres in front of the skin) the depth part folded the mouth corners
    pull = coords - a
    pull[:, 2] = 0.0
    w = w * edge * fade(inside_side, feather if side_feather is None else side_feather)
    return w[:, None] * pull


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    corners = zone_corners(params, ctx, 3, "triangle")
    index = select_inside(params, ctx, corners, in_triangle)
    root = params["root"]
    b, c = corners[(root + 1) % 3], corners[(root + 2) % 3]
    length = float(np.linalg.norm((0.5 * (b + c) - corners[root])[:2]))  # how far the far side moves at c = 1
    half = 0.5 * float(np.linalg.norm((b - c)[:2]))
    delta = ctx.from_frame(triangle_delta(ctx.to_frame(ctx.mesh.rest[index]), corners, root,
                                          feather_of(params, length, length),
                                          # the sides move at most a quarter of |AS| (w·|V − A| peaks mid-way)
                                          feather_of(params, 0.25 * length, half)))
    if params["slide"]:
        # The root of a tilted zone usually floats in front of or behind the skin; moving straight away from
        # it would push the skin into the head or lift it off.
        delta = zone_slide(delta, ctx.mesh.normals[index])
    return Basis.linear(index, delta, BLEND)


def _outline(params: dict[str, Any], ctx: BuildContext) -> np.ndarray:
    return ctx.from_frame(zone_corners(params, ctx, 3, "triangle"))


TRIANGLE = register(DeformerType(
    "triangle", ZONES,
    {**ZONE_FIELDS,
     "root": Field("int", "index (0-2) of the root corner A; vertices move away from it", default=0,
                   extra={"min": 0, "max": 2}),
     "slide": Field("bool", "keep the motion tangent to the skin (false: the thesis' V − A in 3D)",
                    default=True)},
    _build,
    "Thesis triangle: vertices move along (V − A), fully on the line from A to the opposite side's midpoint.",
    inside=in_triangle,
    outline=_outline,
))
