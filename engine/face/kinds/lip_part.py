"""Lips part (AU25): the lower lip turns about the jaw hinge by itself, so lips that touch come apart.

A jaw's weight comes from a plane through the hinge and the mouth, and where the lips touch both lips are at the
same angle, so the jaw alone drags them down together and the mouth stays sealed. This kind tells the lips apart
by distance along the surface instead: a vertex is on the lower lip when it is nearer (walking over the mesh) to
a point on the lower lip than to one on the upper lip; touching lips are far apart that way, since the path goes
round a lip corner. Its weight is what the accompanying jaw's plane weight leaves out on the lower lip, so jaw
and lip_part at the same contraction move the whole lower lip with the jaw (AU26 with the lips parted), and
lip_part alone parts the lips with the jaw still (AU25).

``rigid`` objects (teeth, gums, tongue, a mouth sack) are split the same way and turn rigidly with the lower jaw:
a connected piece that reaches above the upper lip and below the lower one (gums joined to the tongue, a sack)
vertex by vertex, any other piece (a tooth) whole, when its mean angle below the mouth plane passes ``split``.
Give the jaw no ``rigid`` objects then: a plane cannot split teeth whose upper incisors reach below the lower
ones' tips.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.numeric import ramp
from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.registry import MUSCLES, BuildContext, DeformerType, register
from engine.face.rotation import AXIS, angles_about, jaw_weights, rigid_positions, rotation_axis, rotation_basis


def surface_distances(points: np.ndarray, triangles: np.ndarray, sources: list[int], limit: float) -> np.ndarray:
    """(len(sources), len(points)) shortest distances along the triangles' edges (inf beyond ``limit``)."""
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges = np.sort(edges, axis=1)
    n = len(points)
    edges = np.unique(edges[:, 0] * n + edges[:, 1])  # each edge once: a sparse matrix sums duplicates
    a, b = edges // n, edges % n
    length = np.linalg.norm(points[a] - points[b], axis=1)
    # imported here: scipy.sparse.csgraph costs ~0.09 s of every process that loads the kinds (issue 16)
    import scipy.sparse as sp
    from scipy.sparse.csgraph import dijkstra

    graph = sp.csr_matrix((length, (a, b)), shape=(n, n))
    return dijkstra(graph, directed=False, indices=sources, limit=limit)


def lower_lip_side(du: np.ndarray, dl: np.ndarray, soft: float) -> np.ndarray:
    """1 on the lower lip's side (nearer the lower seed), 0 on the upper's, smooth over ±``soft`` where the two
    distances are equal (the lip corners); 0 where neither seed is reached."""
    with np.errstate(invalid="ignore"):
        diff = np.where(np.isfinite(dl), np.where(np.isfinite(du), du - dl, np.inf), -np.inf)
    return ramp(diff, -soft, soft)


def lip_weights(points: np.ndarray, triangles: np.ndarray, upper: int, lower: int, mouth: np.ndarray,
                half_width: float, soft: float, reach: float, jaw: np.ndarray) -> np.ndarray:
    """The lower-lip side minus the jaw's own weight, within ``reach`` mouth half-widths of the mouth."""
    radius = reach * half_width
    du, dl = surface_distances(points, triangles, [upper, lower], 2.0 * radius)
    side = lower_lip_side(du, dl, soft * half_width)
    near = 1.0 - ramp(np.linalg.norm(points - mouth, axis=1), 0.6 * radius, radius)
    return near * np.clip(side - jaw, 0.0, 1.0)


def _local_triangles(triangles: np.ndarray, index: np.ndarray, size: int) -> np.ndarray:
    """The ``triangles`` (over ``size`` points) whose corners are all in ``index``, renumbered to positions in
    it."""
    local = np.full(size, -1, dtype=np.int64)
    local[index] = np.arange(len(index))
    tris = local[triangles]
    return tris[np.all(tris >= 0, axis=1)]


def _nearest(points: np.ndarray, point: np.ndarray) -> int:
    return int(np.argmin(np.linalg.norm(points - point, axis=1)))


def _nearest_on(points: np.ndarray, point: np.ndarray, allowed: np.ndarray) -> int:
    """The nearest of the ``allowed`` points (of all of them where none is)."""
    if not allowed.any():
        return _nearest(points, point)
    at = np.flatnonzero(allowed)
    return int(at[_nearest(points[at], point)])


def rigid_weights(points: np.ndarray, triangles: np.ndarray, upper: np.ndarray, lower: np.ndarray, soft: float,
                  below: np.ndarray, split: float, up: np.ndarray) -> np.ndarray:
    """Rigid objects, piece by connected piece. A lining that reaches above the upper lip and below the lower one
    (``up`` is the head's up axis: a mouth sack, gums joined to the tongue) gets the lower side vertex by vertex,
    told apart along itself from its own points nearest the lips on either side of the mouth plane; any other
    piece (a tooth, a row of teeth, a tongue) follows whole (1) when its mean angle ``below`` the mouth plane
    exceeds ``split`` degrees. A lining turned whole opened a gap between its roof and the upper teeth; judging
    pieces by the points nearest the lips of all objects missed a sack a tooth stood nearer to."""
    n = len(points)
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]]])
    import scipy.sparse as sp  # lazily, as in surface_distances
    from scipy.sparse.csgraph import connected_components

    graph = sp.csr_matrix((np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(n, n))
    count, piece = connected_components(graph, directed=False)
    mean = np.bincount(piece, weights=below, minlength=count) / np.maximum(np.bincount(piece, minlength=count), 1)
    out = (mean[piece] > split).astype(np.float64)
    height = points @ up
    for k in range(count):
        at = np.flatnonzero(piece == k)
        if height[at].max() < upper @ up or height[at].min() > lower @ up:
            continue
        tris = _local_triangles(triangles, at, n)
        # each seed on its side of the mouth plane: the lips' inner margins of a sack may touch at rest
        seeds = [_nearest_on(points[at], upper, below[at] <= 0.0), _nearest_on(points[at], lower, below[at] >= 0.0)]
        du, dl = surface_distances(points[at], tris, seeds, np.inf)
        out[at] = lower_lip_side(du, dl, soft)
    return out


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    pivot, mouth = ctx.point(params["pivot"]), ctx.point(params["mouth"])
    upper, lower, corner = (ctx.point(params[k]) for k in ("upper", "lower", "corner"))
    axis = rotation_axis(params, ctx, 0)
    index = ctx.candidates(params["objects"])
    half_width = float(np.linalg.norm(corner - mouth))
    if half_width <= 0.0:
        raise ctx.fail("'corner' must not be the 'mouth' point", params["__lines__"].get("corner", params["__line__"]))
    rest = ctx.mesh.rest[index]
    jaw = jaw_weights(rest, pivot, axis, mouth, params["blend"], params["fade"])
    mesh = ctx.mesh
    weight = lip_weights(rest, _local_triangles(mesh.triangles, index, len(mesh.rest)), _nearest(rest, upper),
                         _nearest(rest, lower), mouth, half_width, params["soft"], params["reach"], jaw)
    extra = rigid_positions(params, ctx, index)
    if len(extra):
        points = ctx.mesh.rest[extra]
        below = angles_about(points, pivot, axis, mouth)
        follow = rigid_weights(points, _local_triangles(mesh.triangles, extra, len(mesh.rest)), upper, lower,
                               params["soft"] * half_width, below, params["split"], mesh.frame[1])
        index = np.concatenate([index, extra])
        weight = np.concatenate([weight, follow])
    return rotation_basis(params, ctx, index, weight, pivot, axis, params["angle"])


LIP_PART = register(DeformerType(
    "lip_part", MUSCLES,
    {"pivot": Field("point", "the jaw hinge (as the jaw's)", required=True),
     "mouth": Field("point", "a point on the lip line (as the jaw's)", required=True),
     "upper": Field("point", "a point on the upper lip (its nearest vertex seeds the upper side)", required=True),
     "lower": Field("point", "a point on the lower lip (its nearest vertex seeds the lower side)", required=True),
     "corner": Field("point", "a lip corner: its distance from 'mouth' is the unit of 'soft' and 'reach'",
                     required=True),
     "axis": AXIS,
     "angle": Field("float", "turn at contraction 1, degrees (as the jaw's)", default=20.0),
     "blend": Field("range", "the jaw's blend, whose weight this one completes", default=(-1.0, 6.0)),
     "fade": Field("range", "the jaw's fade"),
     "soft": Field("float", "half-width of the side change at the lip corners, in mouth half-widths",
                   default=0.2, extra={"positive": True}),
     "reach": Field("float", "distance from 'mouth' where the weight reaches 0, in mouth half-widths",
                    default=1.6, extra={"positive": True}),
     "objects": Field("str_list", "skin objects (default: mesh.select)"),
     "rigid": Field("str_list", "objects (teeth, gums, tongue) whose lower-jaw pieces turn rigidly"),
     "split": Field("float", "degrees below the mouth plane a rigid piece's mean angle must pass", default=0.0)},
    _build,
    "Lips part (AU25): the lower lip (found along the surface) turns about the jaw hinge; with the jaw, AU26.",
))
