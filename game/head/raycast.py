"""Finding the skin surface of a signed field along rays (vectorised sphere tracing + bisection)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

Array = np.ndarray
Field = Callable[[Array], Array]


def trace_inward(field: Field, origin: Array, dirs: Array, r_far: float = 22.0, max_step: float = 0.45,
                 iterations: int = 90) -> Array:
    """Distance along each unit direction from `origin` to the outermost surface crossing.

    Marches from far outside toward the origin, so the first crossing found is the outer skin. Steps are
    capped so thin parts (lid margins, ears) cannot be jumped over when the field overestimates distance.
    """
    n = len(dirs)
    r = np.full(n, r_far)
    r_out = r.copy()
    active = np.arange(n)
    for _ in range(iterations):
        if active.size == 0:
            break
        pts = origin + r[active, None] * dirs[active]
        d = field(pts)
        outside = d > 2e-4
        r_out[active[outside]] = r[active[outside]]
        step = np.clip(d * 0.7, 0.004, max_step)
        r[active[outside]] -= step[outside]
        active = active[outside]
    # bisection between the last outside radius and the first inside one, for a crisp surface
    lo = r - 0.01  # inside (or on the surface)
    hi = r_out
    lo = np.minimum(lo, hi)
    for _ in range(14):
        mid = 0.5 * (lo + hi)
        inside = field(origin + mid[:, None] * dirs) < 0.0
        lo = np.where(inside, mid, lo)
        hi = np.where(inside, hi, mid)
    return 0.5 * (lo + hi)


def bisect_outward(field: Field, starts: Array, dirs: Array, r_max: float = 12.0, steps: int = 48) -> Array:
    """Distance from inside points `starts` along `dirs` to the first exit from the field (neck rings)."""
    n = len(dirs)
    rs = np.linspace(0.0, r_max, steps)
    inside_prev = np.ones(n, bool)
    lo = np.zeros(n)
    hi = np.full(n, r_max)
    found = np.zeros(n, bool)
    for r in rs[1:]:
        inside = field(starts + r * dirs) < 0.0
        exit_now = inside_prev & ~inside & ~found
        hi[exit_now] = r
        lo[exit_now] = r - (rs[1] - rs[0])
        found |= exit_now
        inside_prev = inside
    for _ in range(16):
        mid = 0.5 * (lo + hi)
        inside = field(starts + mid[:, None] * dirs) < 0.0
        lo = np.where(inside, mid, lo)
        hi = np.where(inside, hi, mid)
    return 0.5 * (lo + hi)
