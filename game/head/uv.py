"""Skin texture coordinates: a warped spherical map of the ray direction about RAY_CENTRE.

u follows the angle around the vertical axis (seam at the back of the head), v the angle from straight up.
Both are warped to give the face about twice the texels of the back of the head and the crown.
"""

from __future__ import annotations

import numpy as np

Array = np.ndarray
U_GAIN = 1.2  # front-of-face magnification of u
V_GAIN = 0.6  # face-height magnification of v


def _warp_u(x: Array) -> Array:
    ax = np.abs(x)
    return np.sign(x) * (1.0 + U_GAIN) * ax / (1.0 + U_GAIN * ax)


def _unwarp_u(y: Array) -> Array:
    ay = np.abs(y)
    return np.sign(y) * ay / (1.0 + U_GAIN - U_GAIN * ay)


def _warp_v(t: Array) -> Array:
    return t - V_GAIN * np.sin(2.0 * np.pi * t) / (2.0 * np.pi)


def _unwarp_v(w: Array) -> Array:
    t = np.array(w, dtype=float)
    for _ in range(30):  # Newton on a monotone function
        t = t - (_warp_v(t) - w) / (1.0 - V_GAIN * np.cos(2.0 * np.pi * t))
        t = np.clip(t, 0.0, 1.0)
    return t


def dir_to_uv(d: Array) -> Array:
    theta = np.arctan2(d[:, 0], d[:, 2])
    phi = np.arccos(np.clip(d[:, 1], -1.0, 1.0))
    return np.column_stack([0.5 + 0.5 * _warp_u(theta / np.pi), 1.0 - _warp_v(phi / np.pi)])


def uv_to_dir(uv: Array) -> Array:
    theta = _unwarp_u(uv[:, 0] * 2.0 - 1.0) * np.pi
    phi = _unwarp_v(1.0 - uv[:, 1]) * np.pi
    return np.column_stack([np.sin(phi) * np.sin(theta), np.cos(phi), np.sin(phi) * np.cos(theta)])


def seam_corners(face_uv: Array) -> Array:
    """Per-face-corner u shifts (0 or 1) that keep a triangle across the back seam continuous."""
    u = face_uv[..., 0]
    wraps = (u.max(axis=1) - u.min(axis=1)) > 0.5
    return (wraps[:, None] & (u < 0.5)).astype(float)
