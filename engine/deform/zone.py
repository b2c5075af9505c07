"""What the thesis' flat zone shapes share (1.4.1, 3.2.2): corners, selection in the front plane, depth, feather.

A zone kind (``engine.deform.kinds.rectangle``, ``triangle``, or a plugin's shape) gives its 2D ``inside`` test
and its displacement; the corners, the broad phase, the depth test and the errors are here. Coordinates are in
the scene frame: column 0 right, 1 up, 2 front (depth).

``feather`` extends the thesis: the thesis moves every selected vertex and stops dead at the zone's edge, which
tears the skin there. A feather of f fades the displacement to zero over the outer fraction f of the zone
(smoothstep) on every edge that would otherwise tear. ``feather: 0`` is the thesis exactly. The default,
``auto``, makes each fade just wide enough that at the zone's full range no edge of the skin is squeezed to
nothing or stretched more than ``MAX_STRAIN`` by the fade (a fixed fraction creased the brows at ±0.5 on every
head: benchmarks/zone_quality.py).

``slide`` keeps the motion in the plane of the skin the zone covers (its mean normal): one plane for the whole
zone, so neighbouring vertices keep neighbouring motions even where the per-vertex normals jump (the lip seam,
where per-vertex sliding tore the mouth corners).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.numeric import slide, smoothstep
from engine.core.schema import Field
from engine.deform.basis import BLEND, Basis
from engine.deform.registry import BuildContext, Inside
from engine.geometry.raster import covered_pixels

ZONE_FIELDS = {
    "corners": Field("points", "corners of the flat zone (4 for a rectangle, 3 for a triangle)",
                     extra={"counts": (3, 4)}),
    "object": Field("str", "name of a flat object in the OBJ whose vertices are the corners"),
    "depth_pad": Field("float", "widen the depth test by this much on both sides (mesh units)", default=0.0,
                       extra={"min": 0.0}),
    "depth_test": Field("str", "which depths the zone takes: 'front' the front-most surface inside the outline, "
                        "'range' the corners' depth range (± depth_pad, the thesis' test); 'auto' is 'range' for "
                        "a tilted zone or one with a depth_pad, else 'front'", default="auto",
                        extra={"choices": ("auto", "front", "range")}),
    "objects": Field("str_list", "objects whose vertices the zone may select (default: mesh.select)"),
    "feather": Field("feather", "fraction of the zone over which motion fades to zero at edges that would "
                     "tear (0: the thesis' hard edge; auto: as narrow as the zone's range allows without creasing)",
                     default="auto", extra={"min": 0.0, "max": 1.0}),
}

MAX_STRAIN = 1.5  # the steepest slope 'auto' lets a fade reach at full range: measured (benchmarks/zone_quality.py)
# on the four heads, 1.5 leaves no triangle flipped at any zone's full range (stretch <= 2.05) and 2.0 flips
# hundreds at the brows; the slope is of the fade alone, the rest of the zone's motion adds to it
MIN_FEATHER = 0.2  # 'auto' never fades over less than this fraction: a narrower fade looks like a seam


def feather_of(params: dict[str, Any], amplitude: float, width: float, cap: float = 1.0) -> float:
    """The feather to use: the scene's number, or for 'auto' the fraction of ``width`` over which a fade of a
    displacement ``amplitude`` (at contraction 1) has a slope of at most MAX_STRAIN at the zone's full range —
    smoothstep's steepest slope over a fade of fraction f of ``width`` is 1.5 / (f · width)."""
    feather = params["feather"]
    if feather != "auto":
        return float(feather)
    low, high = params.get("range", (-1.0, 1.0))
    reach = max(abs(low), abs(high))
    return float(np.clip(1.5 * reach * amplitude / (MAX_STRAIN * max(width, 1e-12)), MIN_FEATHER, cap))


def zone_slide(delta: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Drop the part of each displacement along the zone's mean skin normal (one plane for the whole zone)."""
    mean = normals.sum(axis=0)
    length = float(np.linalg.norm(mean))
    if length < 1e-12:
        return delta
    return slide(delta, np.broadcast_to(mean / length, delta.shape))


def fade(distance_fraction: np.ndarray, feather: float) -> np.ndarray:
    """1 inside, falling to 0 at the edge over the outer ``feather`` fraction."""
    if feather <= 0.0:
        return np.ones_like(distance_fraction)
    return smoothstep(distance_fraction / feather)


def depth_mask(coords: np.ndarray, corners: np.ndarray, pad: float) -> np.ndarray:
    """Keep vertices whose depth lies within the corners' depth range (drops the back of the head)."""
    lo, hi = corners[:, 2].min() - pad, corners[:, 2].max() + pad
    return (coords[:, 2] >= lo) & (coords[:, 2] <= hi)


FRONT_RESOLUTION = 200  # depth-buffer cells across the zone's larger extent
FRONT_TOLERANCE = 0.01  # of the head's size: how far behind the front-most surface a vertex still counts on it


def front_mask(coords: np.ndarray, index: np.ndarray, ctx: BuildContext, lo: np.ndarray,
               hi: np.ndarray) -> np.ndarray:
    """Keep the vertices (``index``, frame ``coords``) that lie on the front-most surface seen straight from
    the front: the selectable triangles over the box [lo, hi] are rasterised into a depth buffer (highest depth
    wins) and a vertex is kept unless the buffer at its place lies clearly in front of it."""
    extent = float(max(hi[0] - lo[0], hi[1] - lo[1]))
    cell = extent / FRONT_RESOLUTION
    tol = 3.0 * cell + FRONT_TOLERANCE * ctx.mesh.size
    width, height = (int(np.ceil((hi - lo)[k] / cell)) + 1 for k in range(2))
    tris = ctx.mesh.triangles
    selectable = np.zeros(len(ctx.mesh.rest), dtype=bool)
    selectable[index] = True
    tris = tris[selectable[tris].all(axis=1)]
    corner = ctx.to_frame(ctx.mesh.rest[tris.reshape(-1)]).reshape(-1, 3, 3)
    px, py = (corner[:, :, 0] - lo[0]) / cell, (corner[:, :, 1] - lo[1]) / cell
    near = ((px.max(axis=1) >= 0) & (px.min(axis=1) <= width - 1) & (py.max(axis=1) >= 0)
            & (py.min(axis=1) <= height - 1))
    tri, col, row, l1, l2 = covered_pixels(px[near], py[near], width, height)
    z = corner[near][:, :, 2]
    depth = (1.0 - l1 - l2) * z[tri, 0] + l1 * z[tri, 1] + l2 * z[tri, 2]
    front = np.full((height, width), -np.inf)
    np.maximum.at(front, (row, col), depth)
    c = np.clip(np.rint((coords[:, 0] - lo[0]) / cell).astype(np.int64), 0, width - 1)
    r = np.clip(np.rint((coords[:, 1] - lo[1]) / cell).astype(np.int64), 0, height - 1)
    return coords[:, 2] >= front[r, c] - tol


def zone_corners(params: dict[str, Any], ctx: BuildContext, count: int | None, shape: str) -> np.ndarray:
    """The zone's ``count`` corners (None: 3 or more) in the scene frame, from ``corners`` or a flat OBJ
    ``object``."""
    line = params["__line__"]
    if (params["corners"] is None) == (params["object"] is None):
        raise ctx.fail("a zone needs exactly one of 'corners' or 'object'", line)
    if params["corners"] is not None:
        pts = np.stack([ctx.point(p) for p in params["corners"]])
        where = params["__lines__"].get("corners", line)
    else:
        name = params["object"]
        where = params["__lines__"].get("object", line)
        if name not in ctx.zone_objects:
            raise ctx.fail(f"the OBJ has no object '{name}' to use as zone corners", where)
        pts = ctx.zone_objects[name]
    if (len(pts) != count) if count is not None else len(pts) < 3:
        raise ctx.fail(f"a {shape} zone needs {count or '3 or more'} corners, got {len(pts)}", where)
    frame_pts = ctx.to_frame(pts)
    flat = triangle_area(frame_pts) if count == 3 else box_area(frame_pts)
    if flat <= (1e-6 * ctx.mesh.size) ** 2:
        raise ctx.fail("the zone's corners are collinear or coincide in the front plane (zero area)", where)
    return frame_pts


def triangle_area(corners: np.ndarray) -> float:
    (ax, ay), (bx, by), (cx, cy) = corners[:3, :2]
    return 0.5 * abs((bx - ax) * (cy - ay) - (cx - ax) * (by - ay))


def box_area(corners: np.ndarray) -> float:
    extent = np.ptp(corners[:, :2], axis=0)
    return float(extent[0] * extent[1])


def select_inside(params: dict[str, Any], ctx: BuildContext, corners: np.ndarray, inside: Inside) -> np.ndarray:
    """Position indices of the candidates ``inside`` the zone and within its depth range."""
    index, coords = ctx.candidate_coords(params["objects"])
    # Broad phase: only candidates inside the corners' box in the front plane can pass the zone test.
    lo, hi = corners[:, :2].min(axis=0), corners[:, :2].max(axis=0)
    near = np.nonzero((coords[:, 0] >= lo[0]) & (coords[:, 0] <= hi[0]) & (coords[:, 1] >= lo[1])
                      & (coords[:, 1] <= hi[1]))[0]
    mask = inside(coords[near], corners)
    if depth_test(params, corners, ctx) == "front":
        mask &= front_mask(coords[near], index, ctx, lo, hi)
    else:
        mask &= depth_mask(coords[near], corners, params["depth_pad"])
    if not mask.any():
        raise ctx.fail("the zone selects no vertex of the mesh (check its corners, depth and 'objects')",
                       params["__line__"])
    return index[near[mask]]


def depth_test(params: dict[str, Any], corners: np.ndarray, ctx: BuildContext) -> str:
    """'front' or 'range': 'auto' takes the corners' depth range only when the zone asks for one — tilted
    (its corners at different depths) or given a ``depth_pad``; a flat outline takes the skin in front."""
    mode = params.get("depth_test", "auto")
    if mode != "auto":
        return mode
    tilted = float(np.ptp(corners[:, 2])) > 1e-3 * ctx.mesh.size
    return "range" if tilted or params["depth_pad"] > 0.0 else "front"


def box_outline(corners: np.ndarray) -> np.ndarray:
    """The corners' extent in the front plane at their mean depth (frame coordinates), counter-clockwise."""
    (x0, y0), (x1, y1) = corners[:, :2].min(axis=0), corners[:, :2].max(axis=0)
    z = corners[:, 2].mean()
    return np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]])


# What the free-form zones (ellipse, polygon) share: a weight inside the shape, falling to 0 at its rim, moving
# the skin along one direction.
MOTION_FIELDS = {
    "direction": Field("vec3", "where the skin moves at contraction 1, in the scene frame (x right, y up, z front)",
                       default=(0.0, 1.0, 0.0)),
    "amount": Field("float", "how far it moves at weight 1 and contraction 1, mesh units (default: a quarter of "
                    "the zone's height)"),
    "slide": Field("bool", "keep the motion tangent to the skin", default=True),
}


def motion_amount(params: dict[str, Any], height: float) -> float:
    return float(params["amount"]) if params["amount"] is not None else 0.25 * height


def motion_basis(params: dict[str, Any], ctx: BuildContext, index: np.ndarray, weight: np.ndarray,
                 height: float) -> Basis:
    """A BLEND basis moving each selected position by weight × amount along ``direction``."""
    direction = np.asarray(params["direction"], dtype=np.float64)
    norm = float(np.linalg.norm(direction))
    if norm < 1e-12:
        raise ctx.fail("'direction' must not be zero", params["__lines__"].get("direction", params["__line__"]))
    amount = motion_amount(params, height)
    delta = ctx.from_frame(weight[:, None] * (amount / norm) * direction[None, :])
    if params["slide"]:
        delta = zone_slide(delta, ctx.mesh.normals[index])
    return Basis.linear(index, delta, BLEND)
