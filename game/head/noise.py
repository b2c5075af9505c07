"""Deterministic smooth noise for the textures (seeded numpy RNG, no time dependence)."""

from __future__ import annotations

import numpy as np
from scipy import ndimage

Array = np.ndarray


def value_noise(shape: tuple[int, int], cells: int, rng: np.random.Generator) -> Array:
    """Smooth noise in [-1, 1]-ish: a random lattice of `cells` per side, cubic-upsampled and wrapped in u."""
    lattice = rng.standard_normal((cells, cells))
    zoom = (shape[0] / cells, shape[1] / cells)
    out = ndimage.zoom(np.pad(lattice, 2, mode="wrap"), zoom, order=3, mode="grid-wrap", grid_mode=True)
    off0, off1 = int(round(2 * zoom[0])), int(round(2 * zoom[1]))
    out = out[off0 : off0 + shape[0], off1 : off1 + shape[1]]
    return out / (np.std(out) + 1e-9)


def fractal(shape: tuple[int, int], base_cells: int, octaves: int, seed: int, gain: float = 0.5) -> Array:
    rng = np.random.default_rng(seed)
    total = np.zeros(shape)
    amp = 1.0
    norm = 0.0
    cells = base_cells
    for _ in range(octaves):
        total += amp * value_noise(shape, min(cells, min(shape)), rng)
        norm += amp
        amp *= gain
        cells *= 2
    return total / norm
