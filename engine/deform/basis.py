"""What every deformer reduces to: a per-vertex basis that is linear in its contraction, or a weighted rotation.

Deformation is always evaluated from the rest pose, so a deformer ``m`` with contraction ``c`` moves vertex ``v``
by ``c · D_m(v)`` (ADD: summed with the others; BLEND: averaged with other BLEND deformers touching the same
vertex, weighted by |c|, the thesis' eq. 3.1), or by ``w(v) · (R(c·θ)(v − p) + p − v)`` (ROTATE).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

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
    arc: bool = False  # ROTATE: partly weighted points keep their distance from the axis (see arc_push)

    @staticmethod
    def linear(index: np.ndarray, delta: np.ndarray, kind: int = ADD) -> Basis:
        keep = np.any(np.abs(delta) > 0.0, axis=1)
        return Basis(kind, np.asarray(index, dtype=np.int64)[keep], np.asarray(delta, dtype=np.float64)[keep])

    @staticmethod
    def rotation(index: np.ndarray, weight: np.ndarray, pivot, axis, angle: float, arc: bool = False) -> Basis:
        keep = np.asarray(weight) > 0.0
        axis = np.asarray(axis, dtype=np.float64)
        return Basis(
            ROTATE,
            np.asarray(index, dtype=np.int64)[keep],
            weight=np.asarray(weight, dtype=np.float64)[keep],
            pivot=np.asarray(pivot, dtype=np.float64),
            axis=axis / np.linalg.norm(axis),
            angle=float(angle),
            arc=arc,
        )

    @property
    def count(self) -> int:
        return len(self.index)


def follow(basis: Basis, followers: np.ndarray, leaders: np.ndarray) -> Basis:
    """``basis`` with each follower position moved as its leader is (its own effect dropped): a part welded to
    the skin where it touches it, as a mouth sack to the lips' inner margin, follows whatever moves the skin."""
    if len(followers) == 0 or basis.count == 0:
        return basis
    keep = ~np.isin(basis.index, followers)
    order = np.argsort(basis.index)
    at = np.minimum(np.searchsorted(basis.index[order], leaders), basis.count - 1)
    found = basis.index[order][at] == leaders
    rows = np.concatenate([np.nonzero(keep)[0], order[at[found]]])
    index = np.concatenate([basis.index[keep], followers[found]])
    sort = np.argsort(index, kind="stable")

    def take(values: np.ndarray | None) -> np.ndarray | None:
        return None if values is None else values[rows][sort]

    return replace(basis, index=index[sort], delta=take(basis.delta), weight=take(basis.weight))


def arc_push(rest: np.ndarray, weight: np.ndarray, pivot: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """The radial push that keeps partly weighted points of a rotation on their circle, per unit versine.

    ``w·(R − I)v`` moves a point with weight 0 < w < 1 along the chord between where it is and where full
    rotation takes it, so it comes closer to the axis (a lid's inner surface would cut into the eyeball): at
    angle φ its distance from the axis is ``|v⊥| √(1 − 2w(1−w)·vers φ)``. The push ``vers φ · D`` with ``D``
    pointing where the chord point lies at the full angle θ restores that distance exactly at θ and within
    0.2 % of it at every smaller angle up to 60° (1 % at 90°; turning the other way, as a lid opening wider, within
    1 % up to 0.6 θ at 45°). It is linear in vers φ = 1 − cos φ, so the GPU, the twin and glTF's versine morph
    target carry it without a new uniform or target."""
    rel = np.asarray(rest, dtype=np.float64) - pivot
    perp = rel - np.outer(rel @ axis, axis)
    w = np.asarray(weight, dtype=np.float64)
    vers = 1.0 - np.cos(min(abs(angle), np.pi))
    if vers < 1e-9:
        return np.zeros_like(perp)
    turn = rotation_matrix(axis, angle) - np.eye(3)
    end = perp + w[:, None] * (perp @ turn.T)  # the chord point at the full angle
    length = np.linalg.norm(end, axis=1)
    radius = np.linalg.norm(perp, axis=1)
    scale = np.divide(radius - length, vers * length, out=np.zeros_like(length), where=length > 1e-12 * radius.max())
    return scale[:, None] * end


def rotation_matrix(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' formula: rotation by ``angle`` radians about the unit ``axis``."""
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)
