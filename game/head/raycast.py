"""Finding the skin surface of a signed field along rays (vectorised sphere tracing + bisection)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

Array = np.ndarray
Field = Callable[[Array], Array]


def trace_inward(
    field: Field,
    origin: Array,
    dirs: Array,
    r_far: float = 22.0,
    max_step: float = 0.45,
    iterations: int = 90,
    box: tuple[Array, Array] | None = None,
) -> Array:
    """Distance along each unit direction from `origin` to the outermost surface crossing.

    Marches from far outside toward the origin, so the first crossing found is the outer skin. Steps are
    capped so thin parts (lid margins, ears) cannot be jumped over when the field overestimates distance.
    `box` (lo, hi corners) bounds the surface: marching starts where the ray leaves it, which saves most of
    the capped steps; a ray whose start is already inside the field is marched again from r_far.
    """
    n = len(dirs)
    r = np.full(n, r_far)
    if box is not None:
        r = np.minimum(r, _box_exit(origin, dirs, box))
        start_inside = field(origin + r[:, None] * dirs) <= 2e-4
        r[start_inside] = r_far
    r_out = r.copy()
    active = np.arange(n)
    for _ in range(iterations):
        if active.size == 0:
            break
        pts = origin + r[active, None] * dirs[active]
        d = field(pts)
        outside = d > 2e-4
        r_out[active[outside]] = r[active[outside]]
        # capped so thin parts cannot be jumped; the bisection below refines the last step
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


def _box_exit(origin: Array, dirs: Array, box: tuple[Array, Array]) -> Array:
    """Distance from `origin` (inside the box) along each direction to where the ray leaves the box."""
    lo, hi = np.asarray(box[0], float), np.asarray(box[1], float)
    with np.errstate(divide="ignore"):
        t_hi = np.where(dirs > 0, (hi - origin) / dirs, np.inf)
        t_lo = np.where(dirs < 0, (lo - origin) / dirs, np.inf)
    return np.minimum(t_hi, t_lo).min(axis=1)


def bisect_outward(field: Field, starts: Array, dirs: Array, r_max: float = 12.0, steps: int = 25) -> Array:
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
