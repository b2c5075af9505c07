"""The numpy twin of shaders/deform.glsl: the same formula, for headless export, tests and benchmarks."""

from __future__ import annotations

import numpy as np

from engine.basis import ADD, BLEND, ROTATE, rotation_matrix
from engine.influence import Influence
from engine.mesh import normalize


def rotation_uniforms(influence: Influence, contractions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per rotation slot: the 3x3 matrix for the current contraction, and the pivot (what the GPU receives)."""
    mats = np.zeros((len(influence.rotations), 3, 3))
    pivots = np.zeros((len(influence.rotations), 3))
    for slot, rot in enumerate(influence.rotations):
        mats[slot] = rotation_matrix(rot.axis, float(contractions[rot.deformer]) * rot.angle)
        pivots[slot] = rot.pivot
    return mats, pivots


def _scatter(index: np.ndarray, values: np.ndarray, size: int) -> np.ndarray:
    out = np.zeros((size, values.shape[1]))
    for axis in range(values.shape[1]):
        out[:, axis] = np.bincount(index, weights=values[:, axis], minlength=size)
    return out


def evaluate(
    rest: np.ndarray, normals: np.ndarray, influence: Influence, contractions: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Deformed positions and normals for all positions, from rest, for the given contraction per deformer."""
    c = np.asarray(contractions, dtype=np.float64)
    size = len(rest)
    pos = influence.position.astype(np.int64)
    cm = c[influence.deformer]
    kind = influence.kind
    add = np.zeros((size, 3))
    addn = np.zeros((size, 3))

    lin = kind == ADD
    if lin.any():
        add += _scatter(pos[lin], cm[lin, None] * influence.delta[lin], size)
        addn += _scatter(pos[lin], cm[lin, None] * influence.dnormal[lin], size)

    bl = kind == BLEND
    if bl.any():
        weight = np.abs(cm[bl]) * cm[bl]
        den = np.bincount(pos[bl], weights=np.abs(cm[bl]), minlength=size)
        num = _scatter(pos[bl], weight[:, None] * influence.delta[bl], size)
        numn = _scatter(pos[bl], weight[:, None] * influence.dnormal[bl], size)
        safe = np.where(den > 0.0, den, 1.0)[:, None]
        add += np.where(den[:, None] > 0.0, num / safe, 0.0)
        addn += np.where(den[:, None] > 0.0, numn / safe, 0.0)

    rt = kind == ROTATE
    if rt.any():
        mats, pivots = rotation_uniforms(influence, c)
        slot = influence.slot[rt]
        p = pos[rt]
        w = influence.weight[rt].astype(np.float64)[:, None]
        rel = rest[p] - pivots[slot]
        rotated = np.einsum("kij,kj->ki", mats[slot], rel) + pivots[slot]
        add += _scatter(p, w * (rotated - rest[p]), size)
        n0 = normals[p]
        addn += _scatter(p, w * (np.einsum("kij,kj->ki", mats[slot], n0) - n0), size)

    return rest + add, normalize(normals + addn)
