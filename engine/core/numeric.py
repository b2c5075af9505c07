"""Small vector helpers the deformer kernels share."""

from __future__ import annotations

import numpy as np


def smoothstep(t: np.ndarray) -> np.ndarray:
    """3t² − 2t³ on [0, 1] (clamped): 0 and 1 at the ends with zero slope there."""
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def ramp(x: np.ndarray, start: float, end: float) -> np.ndarray:
    """Smooth 0 → 1 as x goes from start to end (either order)."""
    return smoothstep((x - start) / (end - start))


def slide(delta: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Drop the part of each displacement along the skin normal: skin slides over the head instead of sinking
    into it or lifting off."""
    return delta - np.sum(delta * normals, axis=1, keepdims=True) * normals


def normalize(vectors: np.ndarray) -> np.ndarray:
    """Unit vectors; zero where the length is ≤ 1e-30."""
    length = np.linalg.norm(vectors, axis=-1, keepdims=True)
    return np.divide(vectors, length, out=np.zeros_like(vectors), where=length > 1e-30)
