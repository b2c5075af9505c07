"""Vectorised signed-distance primitives and smooth blends (numpy, points as (N, 3) arrays).

The head surface is the zero set of a field built from these. Only the sign and a rough distance matter:
the mesher finds the surface by sphere tracing and bisection along rays, so the approximate ellipsoid
distance is good enough and much cheaper than an exact one.
"""

from __future__ import annotations

import numpy as np

Array = np.ndarray


def ellipsoid(p: Array, centre: tuple[float, float, float], radii: tuple[float, float, float]) -> Array:
    """Approximate (bound-like) distance to an axis-aligned ellipsoid (Inigo Quilez's k0*(k0-1)/k1)."""
    q = (p - np.asarray(centre)) / np.asarray(radii)
    k0 = np.sqrt(np.einsum("ij,ij->i", q, q))
    q2 = q / np.asarray(radii)
    k1 = np.sqrt(np.einsum("ij,ij->i", q2, q2)) + 1e-12
    return k0 * (k0 - 1.0) / k1


def slot(p: Array, centre: tuple[float, float, float], half_x: float, half_z: float, half_y: float) -> Array:
    """Distance to a thin elliptic disc lying in the x-z plane, rounded to half thickness half_y.

    For grooves: a very flat `ellipsoid` underestimates the distance off its mid-plane so badly that a
    subtracted one cuts far past its ends (the lip line ran ~1 cm onto the cheeks); here the in-plane
    ellipse (moderately eccentric, where the estimate holds) and the thickness are measured separately.
    """
    q = (p - np.asarray(centre))[:, [0, 2]] / np.array([half_x, half_z])
    k0 = np.sqrt(np.einsum("ij,ij->i", q, q))
    q2 = q / np.array([half_x, half_z])
    k1 = np.sqrt(np.einsum("ij,ij->i", q2, q2)) + 1e-12
    rim = np.maximum(k0 * (k0 - 1.0) / k1, 0.0)
    return np.hypot(rim, p[:, 1] - centre[1]) - half_y


def sphere(p: Array, centre: Array | tuple[float, float, float], radius: float) -> Array:
    return np.linalg.norm(p - np.asarray(centre), axis=1) - radius


def round_cone(
    p: Array, a: tuple[float, float, float], b: tuple[float, float, float], ra: float, rb: float
) -> Array:
    """Capsule from a to b whose radius goes linearly from ra to rb (good enough for ra ~ rb)."""
    a_ = np.asarray(a, dtype=float)
    ab = np.asarray(b, dtype=float) - a_
    t = np.clip(((p - a_) @ ab) / float(ab @ ab), 0.0, 1.0)
    closest = a_ + t[:, None] * ab
    return np.linalg.norm(p - closest, axis=1) - (ra + (rb - ra) * t)


def smin(a: Array, b: Array, k: float) -> Array:
    """Polynomial smooth union: blends the two surfaces over a band about k wide."""
    h = np.maximum(k - np.abs(a - b), 0.0) / k
    return np.minimum(a, b) - h * h * k * 0.25


def ssub(a: Array, b: Array, k: float) -> Array:
    """Smooth subtraction of b from a."""
    return -smin(-a, b, k)


def squircle_ellipsoid(
    p: Array, centre: tuple[float, float, float], radii: tuple[float, float, float], power: float
) -> Array:
    """Approximate distance to an ellipsoid whose x-y cross-section is a superellipse |x|^n + |y|^n = 1.

    power > 2 squares off the outline seen from the front (a skull is fuller at the parietals and flatter
    on top than an ellipsoid) while the profile keeps its elliptic curve. The distance is k-1 over the
    gradient of k, a first-order estimate that is good near the surface (where the mesher needs it).
    """
    q = (p - np.asarray(centre)) / np.asarray(radii)
    ax, ay = np.abs(q[:, 0]) + 1e-9, np.abs(q[:, 1]) + 1e-9
    s = ax**power + ay**power
    a2 = s ** (2.0 / power)
    k = np.sqrt(a2 + q[:, 2] ** 2) + 1e-12
    common = s ** (2.0 / power - 1.0) / k
    gx = common * ax ** (power - 1.0) / radii[0]
    gy = common * ay ** (power - 1.0) / radii[1]
    gz = q[:, 2] / (k * radii[2])
    return (k - 1.0) / (np.sqrt(gx * gx + gy * gy + gz * gz) + 1e-12)
