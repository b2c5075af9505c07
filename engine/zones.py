"""The thesis' simplified zone deformers (1.4.2, 3.2.2) as displacement bases, in scene-frame coordinates.

``feather`` extends the thesis: the thesis moves every selected vertex and stops dead at the zone's edge,
which tears the skin there. A feather of f fades the displacement to zero over the outer fraction f of the
zone (smoothstep) on every edge that would otherwise tear. ``feather: 0`` is the thesis exactly.
"""

from __future__ import annotations

import numpy as np


def smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def _fade(distance_fraction: np.ndarray, feather: float) -> np.ndarray:
    """1 inside, falling to 0 at the edge over the outer ``feather`` fraction."""
    if feather <= 0.0:
        return np.ones_like(distance_fraction)
    return smoothstep(distance_fraction / feather)


def rectangle_delta(coords: np.ndarray, corners: np.ndarray, ratio: float, anchor: str,
                    feather: float = 0.0) -> np.ndarray:
    """Full contraction for every selected vertex: height moves by (h_anchor − h)·c, depth by ratio × that.

    ``anchor`` 'top' is the thesis' root A (the highest corner): the zone's top edge stays, the rest follows
    toward it as c grows — a brow raise pushes the skin up against the forehead. 'bottom' anchors the lowest
    corner instead (chapter 1's variant).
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
    weight = _fade(u, feather) * _fade(1.0 - u, feather) * _fade(free_edge, feather)
    delta = np.zeros_like(coords)
    delta[:, 1] = weight * rise
    delta[:, 2] = ratio * weight * rise
    return delta


def triangle_delta(coords: np.ndarray, corners: np.ndarray, root: int, feather: float = 0.0) -> np.ndarray:
    """V' = V + c · w · (V − A) with w = (|CS| − d) / |CS| (eq. 1.12): full pull on the line from the root A
    to S, the midpoint of the opposite side, fading to nothing at that side's ends."""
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
    lateral = d / np.maximum(along * half, 1e-12)  # 0 on the axis, 1 on the sides AB and AC
    w = w * _fade(1.0 - along, feather) * _fade(1.0 - lateral, feather)
    return w[:, None] * (coords - a)


def slide_on_surface(delta: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Drop the part of each displacement along the skin normal, so the skin slides instead of sinking.

    The root of a tilted zone usually floats in front of or behind the skin; moving straight away from it
    would push the skin into the head or lift it off.
    """
    return delta - np.sum(delta * normals, axis=1, keepdims=True) * normals
