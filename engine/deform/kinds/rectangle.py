"""The thesis' rectangle zone (1.4.1, 3.2.2): every selected vertex gets the full contraction, moving up or down
toward the anchor edge, and in depth by ``ratio`` times that."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field
from engine.deform.basis import BLEND, Basis
from engine.deform.registry import ZONES, BuildContext, DeformerType, register
from engine.deform.zone import ZONE_FIELDS, box_outline, fade, feather_of, select_inside, zone_corners


def in_rectangle(coords: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """Inside the extreme coordinates of the corners in the front plane (the thesis' rectangle test)."""
    lo, hi = corners[:, :2].min(axis=0), corners[:, :2].max(axis=0)
    xy = coords[:, :2]
    return np.all((xy >= lo) & (xy <= hi), axis=1)


def rectangle_delta(coords: np.ndarray, corners: np.ndarray, ratio: float, anchor: str,
                    feather: float = 0.0, side_feather: float | None = None) -> np.ndarray:
    """Full contraction for every selected vertex: height moves by (h_anchor − h)·c, depth by ratio × that.

    ``anchor`` 'top' is the thesis' root A (the highest corner): the zone's top edge stays, the rest follows
    toward it as c grows — a brow raise pushes the skin up against the forehead. 'bottom' anchors the lowest
    corner instead (chapter 1's variant). ``feather`` fades the free edge, ``side_feather`` (default the same)
    the left and right ones.
    """
    lo, hi = corners[:, :2].min(axis=0), corners[:, :2].max(axis=0)
    u = (coords[:, 0] - lo[0]) / (hi[0] - lo[0])
    v = (coords[:, 1] - lo[1]) / (hi[1] - lo[1])
    if anchor == "top":
        rise = hi[1] - coords[:, 1]
        free_edge = v  # the bottom edge moves most, so that is where the fade goes
    else:
        rise = coords[:, 1] - lo[1]
        free_edge = 1.0 - v
    sides = feather if side_feather is None else side_feather
    weight = fade(u, sides) * fade(1.0 - u, sides) * fade(free_edge, feather)
    delta = np.zeros_like(coords)
    delta[:, 1] = weight * rise
    delta[:, 2] = ratio * weight * rise
    return delta


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    corners = zone_corners(params, ctx, 4, "rectangle")
    index = select_inside(params, ctx, corners, in_rectangle)
    width, height = np.ptp(corners[:, :2], axis=0)
    moved = height * float(np.hypot(1.0, params["ratio"]))  # how far the free edge moves at contraction 1
    # the free edge fades over a fraction of the height; the sides over one of the width (shear), at most half
    # of it from each side so the middle still moves fully
    delta = rectangle_delta(ctx.to_frame(ctx.mesh.rest[index]), corners, params["ratio"], params["anchor"],
                            feather_of(params, moved, height), feather_of(params, moved, width, cap=0.5))
    return Basis.linear(index, ctx.from_frame(delta), BLEND)


def _outline(params: dict[str, Any], ctx: BuildContext) -> np.ndarray:
    """The rectangle the test really uses: the corners' extent in the front plane, at their mean depth."""
    return ctx.from_frame(box_outline(zone_corners(params, ctx, 4, "rectangle")))


RECTANGLE = register(DeformerType(
    "rectangle", ZONES,
    {**ZONE_FIELDS,
     "ratio": Field("float", "depth moved per unit of height (thesis: -0.1, up pushes the skin in)", default=-0.1),
     "anchor": Field("str", "'top': the highest corner stays (thesis root A); 'bottom': the lowest",
                     default="top", extra={"choices": ("top", "bottom")})},
    _build,
    "Thesis rectangle: every selected vertex gets the full contraction, moving up/down toward the anchor edge.",
    inside=in_rectangle,
    outline=_outline,
))
