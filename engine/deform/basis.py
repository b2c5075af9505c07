"""What every deformer reduces to: a per-vertex basis that is linear in its contraction, or a weighted rotation.

Deformation is always evaluated from the rest pose, so a deformer ``m`` with contraction ``c`` moves vertex ``v``
by ``c · D_m(v)`` (ADD: summed with the others; BLEND: averaged with other BLEND deformers touching the same
vertex, weighted by |c|, the thesis' eq. 3.1), or by ``w(v) · (R(c·θ)(v − p) + p − v)`` (ROTATE).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ADD, BLEND, ROTATE = 0, 1, 2
KIND_NAMES = {ADD: "add", BLEND: "blend", ROTATE: "rotate"}


@dataclass
class Basis:
    """One deformer's effect on the rest mesh at contraction 1, over welded position indices."""

    kind: int
    index: np.ndarray  # (k,) int64 position indices, unique
    delta: np.ndarray | None = None  # (k, 3) displacement at contraction 1 (ADD, BLEND)
    weight: np.ndarray | None = None  # (k,) rotation weight in [0, 1] (ROTATE)
    pivot: np.ndarray | None = None  # (3,) rotation centre (ROTATE)
    axis: np.ndarray | None = None  # (3,) unit rotation axis (ROTATE)
    angle: float = 0.0  # radians at contraction 1 (ROTATE)

    @staticmethod
    def linear(index: np.ndarray, delta: np.ndarray, kind: int = ADD) -> Basis:
        keep = np.any(np.abs(delta) > 0.0, axis=1)
        return Basis(kind, np.asarray(index, dtype=np.int64)[keep], np.asarray(delta, dtype=np.float64)[keep])

    @staticmethod
    def rotation(index: np.ndarray, weight: np.ndarray, pivot, axis, angle: float) -> Basis:
        keep = np.asarray(weight) > 0.0
        axis = np.asarray(axis, dtype=np.float64)
        return Basis(
            ROTATE,
            np.asarray(index, dtype=np.int64)[keep],
            weight=np.asarray(weight, dtype=np.float64)[keep],
            pivot=np.asarray(pivot, dtype=np.float64),
            axis=axis / np.linalg.norm(axis),
            angle=float(angle),
        )

    @property
    def count(self) -> int:
        return len(self.index)


def rotation_matrix(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' formula: rotation by ``angle`` radians about the unit ``axis``."""
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)
