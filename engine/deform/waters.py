"""Waters' linear muscle (thesis eq. 1.8–1.10) as numpy kernels: the cone-and-falloff weight, the pull toward
the attachment, the belly's bulge, and a sheet of parallel fibres."""

from __future__ import annotations

import numpy as np

from engine.core.numeric import smoothstep


def waters_weights(points: np.ndarray, attachment: np.ndarray, insertion: np.ndarray, angle_deg: float,
                   falloff_start: float, falloff_end: float, smooth: bool = False) -> np.ndarray:
    """δA·δR of eq. 1.9–1.10 per point: 0 outside the cone of half-angle β around A→I or beyond Rf.

    The thesis' δA meets 0 at the cone's edge at a slope and δR meets 0 at Rf at a slope, so the displacement
    has a kink there (a shading seam on the skin). ``smooth`` replaces δA by smoothstep(δA) and the outer
    falloff by (1 + cos(u·π))/2, u = (|AV| − Rs)/(Rf − Rs): both reach 0 flat, and still equal 1 on the axis
    at Rs.
    """
    av = points - attachment
    dist = np.linalg.norm(av, axis=1)
    ai = insertion - attachment
    cos_b = np.cos(np.radians(angle_deg))
    cos_a = (av @ ai) / np.maximum(dist * np.linalg.norm(ai), 1e-300)
    d_angle = np.where(cos_a > cos_b, (cos_a - cos_b) / (1.0 - cos_b), 0.0)
    rs, rf = falloff_start, falloff_end
    inner = np.cos((1.0 - dist / rs) * np.pi / 2.0)
    u = (dist - rs) / max(rf - rs, 1e-300)
    if smooth:
        d_angle = smoothstep(d_angle)
        outer = 0.5 * (1.0 + np.cos(np.clip(u, 0.0, 1.0) * np.pi))
    else:
        outer = np.cos(u * np.pi / 2.0)
    d_radial = np.where(dist <= rs, inner, np.where(dist <= rf, outer, 0.0))
    return d_angle * np.clip(d_radial, 0.0, 1.0)


def linear_delta(points: np.ndarray, attachment: np.ndarray, insertion: np.ndarray, angle_deg: float,
                 falloff_start: float, falloff_end: float, strength: float = 1.0,
                 smooth: bool = False) -> np.ndarray:
    """Eq. 1.8 at Cf = 1: δV = −strength · δA · δR · (V − A); the thesis has strength 1 (V reaches A)."""
    k = waters_weights(points, attachment, insertion, angle_deg, falloff_start, falloff_end, smooth)
    return -strength * k[:, None] * (points - attachment)


def bulge_delta(points: np.ndarray, normals: np.ndarray, attachment: np.ndarray, insertion: np.ndarray,
                angle_deg: float, falloff_start: float, falloff_end: float, bulge: float,
                smooth: bool = False) -> np.ndarray:
    """The belly thickening as it shortens: δV = bulge · δA · δR · N(V), along the vertex normal (mesh units)."""
    k = waters_weights(points, attachment, insertion, angle_deg, falloff_start, falloff_end, smooth)
    return bulge * k[:, None] * normals


def sheet_delta(points: np.ndarray, attachments: np.ndarray, insertions: np.ndarray, angle_deg: float,
                falloff: tuple[float, float], strength: float = 1.0) -> np.ndarray:
    """A sheet of parallel fibres, fibre i from attachments[i] to insertions[i], each a linear muscle.

    Where fibres overlap, their pulls are averaged weighted by each fibre's own influence k_i, so a vertex
    under two fibres moves no further than under one: D = Σ k_i D_i / Σ k_i. ``falloff`` is (Rs, Rf) as
    fractions of each fibre's length |A_i I_i|.
    """
    total = np.zeros_like(points)
    weight = np.zeros(len(points))
    for a, i in zip(attachments, insertions, strict=True):
        length = float(np.linalg.norm(i - a))
        k = waters_weights(points, a, i, angle_deg, falloff[0] * length, falloff[1] * length)
        total += k[:, None] * (-strength * k[:, None] * (points - a))
        weight += k
    return np.divide(total, weight[:, None], out=np.zeros_like(total), where=weight[:, None] > 0.0)


def fibre_ends(first: np.ndarray, last: np.ndarray, count: int) -> np.ndarray:
    """``count`` points evenly spaced from ``first`` to ``last`` (both included)."""
    t = np.linspace(0.0, 1.0, count)[:, None] if count > 1 else np.full((1, 1), 0.5)
    return first + t * (last - first)
