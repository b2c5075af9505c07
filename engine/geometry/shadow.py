"""The key light's shadow map, in numpy: the light's projection, the depth of the nearest surface per texel, and
which points it lights. The renderer draws the map with shaders/shadow.* and face.frag looks it up
(engine/gl/shadow.py); this module is their twin and makes the matrix both use."""

from __future__ import annotations

import numpy as np

from engine.geometry.raster import covered_pixels


def light_matrix(direction: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(4, 4) from mesh coordinates to the map's window coordinates in [0, 1]³ (x, y the texel, z the depth, 0
    nearest the light): an orthographic view along -``direction`` (toward the scene from the light) that holds
    the sphere around the box ``lo``-``hi``."""
    d = np.asarray(direction, dtype=np.float64)
    d = d / np.linalg.norm(d)
    helper = np.array([0.0, 1.0, 0.0]) if abs(d[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(helper, d)
    x /= np.linalg.norm(x)
    y = np.cross(d, x)
    centre = 0.5 * (np.asarray(lo, dtype=np.float64) + np.asarray(hi, dtype=np.float64))
    radius = max(0.5 * float(np.linalg.norm(np.asarray(hi, dtype=np.float64) - lo)), 1e-9)
    rows = np.stack([x, y, -d]) * (0.5 / radius)  # -d: depth grows away from the light
    m = np.eye(4)
    m[:3, :3] = rows
    m[:3, 3] = 0.5 - rows @ centre
    return m


def to_map(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """(N, 3) window coordinates of mesh-space points."""
    return np.asarray(points, dtype=np.float64) @ matrix[:3, :3].T + matrix[:3, 3]


# the slope-scaled depth offset the map is drawn with (glPolygonOffset(FACTOR, UNITS)): a surface at a slope to
# the light lies a little deeper in its own map, so it does not shadow itself in stripes
FACTOR, UNITS = 1.5, 2.0


# the casters' grid cell as a fraction of the mesh's size (its drawn bounding box's diagonal): 2.7 mm on a 40 cm
# head, 0.39 of the default head's 68k triangles, shadows as drawn with all of them to a few pixels; the ambient
# occlusion's occluders are clustered alike (engine/geometry/occlusion.py)
CASTER_CELL = 1.0 / 150.0


def casters(rest: np.ndarray, indices: np.ndarray, cell: float) -> np.ndarray:
    """(T, 3) triangles (render vertices) that cast the shadows: the mesh's own ``indices`` (flat) clustered in a
    grid of ``cell`` at rest, each cluster drawn through one of its vertices (so the simplified surface deforms
    with the face), triangles that collapse dropped, each left once. A shadow map's texels are coarser than a
    face's triangles and the cost of drawing it is per triangle: a cell of a few texels keeps the shadows' shape
    at a third of the triangles. Chords of the surface lie under it where it is convex and a little over it
    where it is hollow: the lookup's normal offset (two texels) covers that."""
    tris = np.asarray(indices, dtype=np.int64).reshape(-1, 3)
    if len(tris) == 0:
        return tris
    cells = np.floor(np.asarray(rest, dtype=np.float64) / cell).astype(np.int64)
    cells -= cells.min(axis=0)
    span = cells.max(axis=0) + 1
    rep = _first_of(cells[:, 0] + span[0] * (cells[:, 1] + span[1] * cells[:, 2]))[tris]  # each corner's cluster
    rep = rep[(rep[:, 0] != rep[:, 1]) & (rep[:, 1] != rep[:, 2]) & (rep[:, 0] != rep[:, 2])]
    # one of each triangle, whatever corner it starts from (the winding is kept)
    start = np.argmin(rep, axis=1)
    rolled = np.stack([rep[np.arange(len(rep)), (start + k) % 3] for k in range(3)], axis=1)
    n = int(rep.max(initial=0)) + 1
    key = (rolled[:, 0] * n + rolled[:, 1]) * n + rolled[:, 2]
    once = _first_of(key)
    return rep[np.unique(once)]


def _first_of(keys: np.ndarray) -> np.ndarray:
    """For each entry, the index of the first entry with its key (a stable sort: np.unique(axis=0) and numpy 2's
    hashed unique are several times slower)."""
    order = np.argsort(keys, kind="stable")
    ordered = keys[order]
    fresh = np.concatenate(([True], ordered[1:] != ordered[:-1])) if len(keys) else np.zeros(0, bool)
    group = np.cumsum(fresh) - 1
    first = order[fresh]
    out = np.empty(len(keys), np.int64)
    out[order] = first[group]
    return out


def depth_map(positions: np.ndarray, triangles: np.ndarray, matrix: np.ndarray, size: int,
              cull: bool = True) -> np.ndarray:
    """(size, size) depth of the nearest triangle per texel centre (row 0 at y = 0), 1 where none covers it;
    each triangle pushed back by the polygon offset as GL applies it to a 32-bit float depth buffer. ``cull``:
    triangles wound clockwise as the light sees them (turned away from it) are left out, as GL culls them."""
    w = to_map(positions, matrix)[triangles]  # (F, 3 corners, 3)
    if cull:
        area = ((w[:, 1, 0] - w[:, 0, 0]) * (w[:, 2, 1] - w[:, 0, 1])
                - (w[:, 2, 0] - w[:, 0, 0]) * (w[:, 1, 1] - w[:, 0, 1]))
        w = w[area > 0.0]
    px, py = w[..., 0] * size - 0.5, w[..., 1] * size - 0.5  # texel centres at whole numbers
    z = w[..., 2]
    # the depth's slope per texel, from the triangle's plane: dz/dx, dz/dy
    ex, ey, ez = px[:, 1:] - px[:, :1], py[:, 1:] - py[:, :1], z[:, 1:] - z[:, :1]
    det = ex[:, 0] * ey[:, 1] - ex[:, 1] * ey[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        dzdx = (ez[:, 0] * ey[:, 1] - ez[:, 1] * ey[:, 0]) / det
        dzdy = (ex[:, 0] * ez[:, 1] - ex[:, 1] * ez[:, 0]) / det
    slope = np.nan_to_num(np.maximum(np.abs(dzdx), np.abs(dzdy)), nan=0.0, posinf=0.0)
    top = np.maximum(z.max(axis=1), 1e-30)
    offset = FACTOR * slope + UNITS * np.exp2(np.floor(np.log2(top)) - 23.0)
    tri, col, row, l1, l2 = covered_pixels(px, py, size, size)
    depth_at = z[tri, 0] * (1.0 - l1 - l2) + z[tri, 1] * l1 + z[tri, 2] * l2 + offset[tri]
    depth = np.ones(size * size)
    np.minimum.at(depth, row * size + col, depth_at)
    return np.minimum(depth, 1.0).reshape(size, size)


def lit(points: np.ndarray, depth: np.ndarray, matrix: np.ndarray, bias: float) -> np.ndarray:
    """Whether the light reaches each point: nothing in the map nearer the light than its depth less ``bias``
    (at its nearest texel; outside the map is lit)."""
    size = depth.shape[0]
    w = to_map(points, matrix)
    col = np.clip(np.floor(w[:, 0] * size).astype(np.int64), 0, size - 1)
    row = np.clip(np.floor(w[:, 1] * size).astype(np.int64), 0, size - 1)
    inside = (w[:, 0] >= 0) & (w[:, 0] < 1) & (w[:, 1] >= 0) & (w[:, 1] < 1)
    return ~inside | (w[:, 2] - bias <= depth[row, col])


__all__ = ["CASTER_CELL", "FACTOR", "UNITS", "casters", "light_matrix", "to_map", "depth_map", "lit"]
