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
    inside = np.minimum(r - 0.01, r_out)  # inside (or on the surface)
    return refine(field, origin, dirs, inside, r_out, 14)


def refine(field: Field, origin: Array, dirs: Array, inside: Array, outside: Array, steps: int) -> Array:
    """Bisection along each ray between a distance known to be inside the field and one outside it."""
    for _ in range(steps):
        mid = 0.5 * (inside + outside)
        neg = field(origin + mid[:, None] * dirs) < 0.0
        inside = np.where(neg, mid, inside)
        outside = np.where(neg, outside, mid)
    return 0.5 * (inside + outside)


def first_inside(field: Field, origins: Array, direction: Array, length: float, samples: int = 141) -> Array:
    """Distance from each origin (outside the field) along one direction to the first point inside it.

    Sampled at fixed steps rather than sphere-traced: the approximate distances of thin ridges (the ear's
    helix and antihelix, a few millimetres) can overestimate and be stepped over; then bisected."""
    steps = np.linspace(0.0, length, samples)
    pts = origins[:, None, :] + steps[None, :, None] * direction
    neg = field(pts.reshape(-1, 3)).reshape(len(origins), samples) < 0.0
    first = np.where(neg.any(axis=1), neg.argmax(axis=1), samples - 1)
    dirs = np.broadcast_to(direction, origins.shape)
    return refine(field, origins, dirs, steps[first], steps[np.maximum(first - 1, 0)], 16)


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
    return refine(field, starts, dirs, lo, hi, 16)
