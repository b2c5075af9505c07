"""A polygon zone: any outline of three or more corners in the front plane (the thesis' triangle and rectangle
tests, generalised); the skin inside moves along one direction, fading to nothing at the edges."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.registry import ZONES, BuildContext, DeformerType, register
from engine.deform.zone import (
    MOTION_FIELDS,
    ZONE_FIELDS,
    fade,
    feather_of,
    motion_amount,
    motion_basis,
    select_inside,
    zone_corners,
)


def in_polygon(coords: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """Even-odd rule in the front plane (a ray to +x crosses the outline an odd number of times)."""
    x, y = coords[:, 0], coords[:, 1]
    inside = np.zeros(len(coords), dtype=bool)
    for a, b in zip(corners, np.roll(corners, -1, axis=0), strict=True):
        straddles = (a[1] > y) != (b[1] > y)
        cross = a[0] + (y - a[1]) * (b[0] - a[0]) / np.where(b[1] != a[1], b[1] - a[1], 1.0)
        inside ^= straddles & (x < cross)
    return inside


def edge_distance(coords: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """Distance in the front plane from each point to the nearest edge of the outline."""
    best = np.full(len(coords), np.inf)
    p = coords[:, :2]
    for a, b in zip(corners[:, :2], np.roll(corners[:, :2], -1, axis=0), strict=True):
        ab = b - a
        t = np.clip(((p - a) @ ab) / max(float(ab @ ab), 1e-300), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(p - (a + t[:, None] * ab), axis=1))
    return best


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    corners = zone_corners(params, ctx, None, "polygon")
    index = select_inside(params, ctx, corners, in_polygon)
    coords = ctx.to_frame(ctx.mesh.rest[index])
    extent = np.ptp(corners[:, :2], axis=0)
    # the fade is measured against half the smaller extent: the distance from the edge to the middle
    half = 0.5 * float(extent.min())
    feather = feather_of(params, motion_amount(params, float(extent[1])), half)
    weight = fade(edge_distance(coords, corners) / half, feather)
    return motion_basis(params, ctx, index, weight, float(extent[1]))


def _outline(params: dict[str, Any], ctx: BuildContext) -> np.ndarray:
    return ctx.from_frame(zone_corners(params, ctx, None, "polygon"))


POLYGON = register(DeformerType(
    "polygon", ZONES,
    {**ZONE_FIELDS,
     "corners": Field("points", "the outline's corners in order (3 or more), seen from the front"),
     **MOTION_FIELDS},
    _build,
    "Polygon: the skin inside any outline moves along 'direction', fading to 0 at the edges.",
    inside=in_polygon,
    outline=_outline,
))
