"""Picking on the face with numpy: the window pixel → a ray from the camera → the front-most triangle it hits on
the deformed mesh (what the user sees), and the vertices inside an outline that are the front-most surface."""

from __future__ import annotations

import numpy as np

RAY_CHUNK = 256  # rays tested against all triangles at once (memory: chunk × triangles × a few floats)


def pixel_ray(x: float, y: float, width: int, height: int, view: np.ndarray,
              projection: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Origin and unit direction, in mesh space, of the ray through window pixel (x, y) (origin bottom left)."""
    ndc = np.array([2.0 * x / width - 1.0, 2.0 * y / height - 1.0])
    inverse = np.linalg.inv(projection @ view)
    near, far = (inverse @ np.array([ndc[0], ndc[1], z, 1.0]) for z in (-1.0, 1.0))
    near, far = near[:3] / near[3], far[:3] / far[3]
    direction = far - near
    return near, direction / np.linalg.norm(direction)


def ray_hits(origins: np.ndarray, directions: np.ndarray, a: np.ndarray, b: np.ndarray,
             c: np.ndarray) -> np.ndarray:
    """Möller–Trumbore: for each ray the nearest positive distance to any triangle (a, b, c), inf if none.
    Both faces count: the face is what the ray meets first, whichever way the triangle winds."""
    out = np.full(len(origins), np.inf)
    e1, e2 = b - a, c - a
    for start in range(0, len(origins), RAY_CHUNK):
        o, d = origins[start:start + RAY_CHUNK, None, :], directions[start:start + RAY_CHUNK, None, :]
        p = np.cross(d, e2[None])
        det = np.einsum("rtk,tk->rt", p, e1)
        ok = np.abs(det) > 1e-18
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        s = o - a[None]
        u = np.einsum("rtk,rtk->rt", s, p) * inv
        q = np.cross(s, e1[None])
        v = np.einsum("rk,rtk->rt", d[:, 0], q) * inv
        t = np.einsum("rtk,tk->rt", q, e2) * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        out[start:start + RAY_CHUNK] = np.where(hit, t, np.inf).min(axis=1, initial=np.inf)
    return out


def pick(positions: np.ndarray, triangles: np.ndarray, origin: np.ndarray, direction: np.ndarray) -> np.ndarray | None:
    """The front-most surface point the ray meets, or None when it misses the mesh."""
    tri = positions[triangles]
    t = ray_hits(origin[None], direction[None], tri[:, 0], tri[:, 1], tri[:, 2])[0]
    return origin + t * direction if np.isfinite(t) else None


def front_most(points: np.ndarray, frame: np.ndarray, positions: np.ndarray, triangles: np.ndarray,
               tolerance: float) -> np.ndarray:
    """Mask of the points nothing covers seen from the front (a ray toward the front, ``frame``'s third row,
    meets no triangle beyond ``tolerance``): the skin itself, not the teeth behind the lips."""
    if not len(points):
        return np.zeros(0, dtype=bool)
    front = frame[2]
    pts, tris = points @ frame.T, positions[triangles] @ frame.T
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    # only triangles overlapping the points' box seen from the front, and in front of the deepest, can cover
    near = ((tris[:, :, 0].max(axis=1) >= lo[0]) & (tris[:, :, 0].min(axis=1) <= hi[0])
            & (tris[:, :, 1].max(axis=1) >= lo[1]) & (tris[:, :, 1].min(axis=1) <= hi[1])
            & (tris[:, :, 2].max(axis=1) > lo[2]))
    tri = positions[triangles[near]]
    origins = points + tolerance * front
    t = ray_hits(origins, np.broadcast_to(front, points.shape), tri[:, 0], tri[:, 1], tri[:, 2])
    return ~np.isfinite(t)
