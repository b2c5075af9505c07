"""Registering the template's front view onto a new head's: scale from the sagittal profile, then a smooth 2D
displacement field (Thirion's demons, coarse to fine) that lines up nose, eye sockets, lips and brows.

Both heads are compared as *relief*: the height map minus a blurred copy of itself. That keeps what makes a
face (the nose, the orbits, the mouth slit, the brow ridge) and drops what differs between meshes anyway (how
round the skull is, how far the neck goes, the units).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

Array = np.ndarray


def filled(image: Array) -> Array:
    """NaN pixels take the value of the nearest covered pixel (so filters do not bleed NaN)."""
    missing = np.isnan(image)
    if not missing.any():
        return image
    if missing.all():
        return np.zeros_like(image)
    _, (iy, ix) = ndimage.distance_transform_edt(missing, return_indices=True)
    return image[iy, ix]


def relief(depth: Array, sigma_px: float) -> Array:
    """Height minus its Gaussian blur, scaled to unit spread; 0 where nothing was drawn."""
    base = filled(depth)
    out = base - ndimage.gaussian_filter(base, sigma_px)
    out[np.isnan(depth)] = 0.0
    spread = np.std(out[~np.isnan(depth)]) if (~np.isnan(depth)).any() else 1.0
    return out / max(spread, 1e-12)


def profile_scale(target_y: Array, target_z: Array, template_y: Array, template_z: Array,
                  scales: Array) -> tuple[float, float]:
    """The scale s (target units per template unit) that best overlays the target's sagittal profile z(y) on
    the template's, both relative to their nose tips; returns (s, mean squared misfit in template units²)."""
    best = (float("nan"), float("inf"))
    keep = np.isfinite(template_z)
    ty, tz = template_y[keep], template_z[keep]
    for s in scales:
        z = np.interp(s * ty, target_y, target_z, left=np.nan, right=np.nan) / s
        ok = np.isfinite(z)
        if ok.mean() < 0.8:
            continue
        cost = float(np.mean((z[ok] - tz[ok]) ** 2)) + 4.0 * (1.0 - ok.mean())
        if cost < best[1]:
            best = (float(s), cost)
    return best


def demons(fixed: Array, moving: Array, weight: Array, sigmas: tuple[float, ...] = (12.0, 8.0, 5.0, 3.0),
           iterations: int = 60) -> Array:
    """Displacement u (2, H, W) in pixels with moving(p + u(p)) ≈ fixed(p), smoothed by a Gaussian of each
    ``sigma`` in turn (large first: the whole face moves before the features do); ``weight`` (H, W) in [0, 1]
    says where the comparison counts."""
    rows, cols = np.mgrid[0:fixed.shape[0], 0:fixed.shape[1]].astype(np.float64)
    u = np.zeros((2,) + fixed.shape)
    gy, gx = np.gradient(moving)
    for sigma in sigmas:
        for _ in range(iterations):
            at = [rows + u[0], cols + u[1]]
            warped = ndimage.map_coordinates(moving, at, order=1, mode="nearest")
            wgx = ndimage.map_coordinates(gx, at, order=1, mode="nearest")
            wgy = ndimage.map_coordinates(gy, at, order=1, mode="nearest")
            diff = (fixed - warped) * weight
            denom = wgx * wgx + wgy * wgy + diff * diff + 1e-9
            u[0] += diff * wgy / denom
            u[1] += diff * wgx / denom
            u[0] = ndimage.gaussian_filter(u[0], sigma)
            u[1] = ndimage.gaussian_filter(u[1], sigma)
    return u
