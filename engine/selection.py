"""Vectorised vertex selection by flat zone shapes (thesis 1.4.1): a 2D test in the front plane, then depth.

All functions take coordinates already expressed in the scene frame: column 0 right, 1 up, 2 front (depth).
"""

from __future__ import annotations

import numpy as np


def depth_mask(coords: np.ndarray, corners: np.ndarray, pad: float) -> np.ndarray:
    """Keep vertices whose depth lies within the corners' depth range (drops the back of the head)."""
    lo, hi = corners[:, 2].min() - pad, corners[:, 2].max() + pad
    return (coords[:, 2] >= lo) & (coords[:, 2] <= hi)


def in_rectangle(coords: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """Inside the extreme coordinates of the corners in the front plane (the thesis' rectangle test)."""
    lo, hi = corners[:, :2].min(axis=0), corners[:, :2].max(axis=0)
    xy = coords[:, :2]
    return np.all((xy >= lo) & (xy <= hi), axis=1)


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


def triangle_area(corners: np.ndarray) -> float:
    (ax, ay), (bx, by), (cx, cy) = corners[:, :2]
    return 0.5 * abs((bx - ax) * (cy - ay) - (cx - ax) * (by - ay))


def select(shape: str, coords: np.ndarray, corners: np.ndarray, depth_pad: float = 0.0) -> np.ndarray:
    """Boolean mask of the vertices inside a ``rectangle`` or ``triangle`` zone."""
    inside = in_rectangle(coords, corners) if shape == "rectangle" else in_triangle(coords, corners)
    return inside & depth_mask(coords, corners, depth_pad)
