"""Which pixels a set of 2D triangles covers, with barycentric weights: the numpy core of software rasterising
(texture baking, height maps). Vectorised over (triangle, pixel) pairs of each triangle's bounding box."""

from __future__ import annotations

import numpy as np


def covered_pixels(px: np.ndarray, py: np.ndarray, width: int, height: int,
                   eps: float = -1e-6) -> tuple[np.ndarray, ...]:
    """(triangle, col, row, l1, l2) for every pixel centre inside a triangle (boundary included to ``eps``).

    ``px``, ``py``: (F, 3) corner coordinates in pixels, centres at integer positions; l1, l2 are the weights of
    corners 1 and 2 (corner 0 has 1 − l1 − l2). Pairs come triangle by triangle, row-major within each.
    """
    x0 = np.clip(np.ceil(px.min(axis=1)), 0, width - 1).astype(int)
    x1 = np.clip(np.floor(px.max(axis=1)), 0, width - 1).astype(int)
    y0 = np.clip(np.ceil(py.min(axis=1)), 0, height - 1).astype(int)
    y1 = np.clip(np.floor(py.max(axis=1)), 0, height - 1).astype(int)
    w = np.maximum(x1 - x0 + 1, 0)
    h = np.maximum(y1 - y0 + 1, 0)
    counts = w * h
    tri = np.repeat(np.arange(len(px)), counts)
    local = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    col = x0[tri] + local % np.maximum(w[tri], 1)
    row = y0[tri] + local // np.maximum(w[tri], 1)
    ax, ay = px[tri, 0], py[tri, 0]
    bx, by = px[tri, 1] - ax, py[tri, 1] - ay
    cx, cy = px[tri, 2] - ax, py[tri, 2] - ay
    det = bx * cy - by * cx
    ok = np.abs(det) > 1e-12
    det = np.where(ok, det, 1.0)
    qx, qy = col - ax, row - ay
    l1 = (qx * cy - qy * cx) / det
    l2 = (bx * qy - by * qx) / det
    l0 = 1.0 - l1 - l2
    inside = ok & (l0 >= eps) & (l1 >= eps) & (l2 >= eps)
    return tri[inside], col[inside], row[inside], l1[inside], l2[inside]
