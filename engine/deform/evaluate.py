"""The numpy twin of shaders/deform.glsl: the same formula, for headless export, tests and benchmarks.

The linear part (ADD entries, and BLEND's numerator and weight sum) is a sparse matrix times the contraction
vector; the matrices are built once per Influence and cached, so a frame costs one sparse product over the
entries instead of masking, gathering and scattering them again (benchmarks/: 30-60x faster at 100k-1M
positions).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import scipy.sparse as sp

from engine.deform.basis import ADD, BLEND, ROTATE, rotation_matrix
from engine.deform.influence import Influence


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


@dataclass
class _Operators:
    """Sparse (3P × M) matrices: row 3p + axis, column deformer. ``None`` where the influence has no such kind."""

    key: tuple
    add: sp.csr_matrix | None  # ADD displacement
    add_n: sp.csr_matrix | None  # ADD normal change
    blend: sp.csr_matrix | None  # BLEND displacement (multiplied by |c|c, divided by blend_w)
    blend_n: sp.csr_matrix | None
    blend_w: sp.csr_matrix | None  # (P × M) ones: Σ|c| per position
    rotate: np.ndarray  # mask of ROTATE entries


_CACHE: dict[int, _Operators] = {}


def _key(influence: Influence) -> tuple:
    # Array identities: an Influence whose arrays were replaced must not reuse stale matrices.
    arrays = (influence.position, influence.deformer, influence.kind, influence.delta, influence.dnormal)
    return (*(id(a) for a in arrays), len(influence.span), influence.deformers)


def _matrix(pos: np.ndarray, deformer: np.ndarray, values: np.ndarray, size: int, cols: int) -> sp.csr_matrix:
    import scipy.sparse as sp  # here: the render path imports this module but evaluates nothing (issue 16, ~0.09 s)

    rows = (3 * pos[:, None] + np.arange(3)).ravel()
    data = values.astype(np.float64).ravel()
    return sp.csr_matrix((data, (rows, np.repeat(deformer, 3))), shape=(3 * size, cols))


def _build(key: tuple, influence: Influence, entries: np.ndarray | None, pos: np.ndarray, size: int) -> _Operators:
    """The operators of the influence's ``entries`` (all when None), whose positions ``pos`` index ``size``
    rows."""
    import scipy.sparse as sp
    cols = max(influence.deformers, 1)
    pick = slice(None) if entries is None else entries
    m = influence.deformer[pick].astype(np.int64)
    kind = influence.kind[pick]
    ops = _Operators(key, None, None, None, None, None, kind == ROTATE)
    lin, bl = kind == ADD, kind == BLEND
    if lin.any():
        ops.add = _matrix(pos[lin], m[lin], influence.delta[pick][lin], size, cols)
        ops.add_n = _matrix(pos[lin], m[lin], influence.dnormal[pick][lin], size, cols)
    if bl.any():
        ops.blend = _matrix(pos[bl], m[bl], influence.delta[pick][bl], size, cols)
        ops.blend_n = _matrix(pos[bl], m[bl], influence.dnormal[pick][bl], size, cols)
        ops.blend_w = sp.csr_matrix((np.ones(int(bl.sum())), (pos[bl], m[bl])), shape=(size, cols))
    return ops


def _operators(influence: Influence) -> _Operators:
    key = _key(influence)
    cached = _CACHE.get(id(influence))
    if cached is not None and cached.key == key:
        return cached
    ops = _build(key, influence, None, influence.position.astype(np.int64), len(influence.span))
    if id(influence) not in _CACHE:
        weakref.finalize(influence, _CACHE.pop, id(influence), None)
    _CACHE[id(influence)] = ops
    return ops


def _contractions(influence: Influence, contractions: np.ndarray) -> np.ndarray:
    c = np.asarray(contractions, dtype=np.float64)
    cols = max(influence.deformers, 1)
    if len(c) == cols:
        return c
    out = np.zeros(cols)
    out[: min(cols, len(c))] = c[:cols]
    return out


@cache
def _csr_matvec():  # noqa: ANN202 - scipy's private C routine, or None
    # y += A @ x in place: saves a full-size temporary and an add per product (private but long-stable)
    try:
        from scipy.sparse._sparsetools import csr_matvec
    except ImportError:  # pragma: no cover - other scipy layouts
        return None
    return csr_matvec


def _accumulate(matrix: sp.csr_matrix, x: np.ndarray, out: np.ndarray) -> None:
    """out += matrix @ x."""
    matvec = _csr_matvec()
    if matvec is None or matrix.dtype != np.float64:
        out += matrix @ x
        return
    rows, cols = matrix.shape
    matvec(rows, cols, matrix.indptr, matrix.indices, matrix.data, x, out)


def _unit(vectors: np.ndarray) -> np.ndarray:
    """engine.core.numeric.normalize (zero where the length is ≤ 1e-30), with one pass fewer over the array."""
    length = np.sqrt(np.einsum("ij,ij->i", vectors, vectors))
    inv = np.zeros_like(length)
    np.divide(1.0, length, out=inv, where=length > 1e-30)
    return vectors * inv[:, None]


def _linear(ops: _Operators, c: np.ndarray, start: np.ndarray,
            start_n: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]:
    """``start`` (rest) + Σ c D over ADD entries + the BLEND average, flattened (3P,); the same from
    ``start_n`` for dN when given. The starts are copied, never modified."""
    add = start.ravel().copy()
    add_n = start_n.ravel().copy() if start_n is not None else None
    if ops.add is not None:
        _accumulate(ops.add, c, add)
        if add_n is not None:
            _accumulate(ops.add_n, c, add_n)
    if ops.blend is not None:
        weight = np.abs(c) * c
        den = np.repeat(ops.blend_w @ np.abs(c), 3)
        safe = np.where(den > 0.0, den, 1.0)
        add += np.where(den > 0.0, (ops.blend @ weight) / safe, 0.0)
        if add_n is not None:
            add_n += np.where(den > 0.0, (ops.blend_n @ weight) / safe, 0.0)
    return add, add_n


def _rotations(rest: np.ndarray, normals: np.ndarray | None, influence: Influence, ops: _Operators,
               c: np.ndarray, add: np.ndarray, add_n: np.ndarray | None) -> None:
    """Adds each ROTATE entry's w · (R(p0 − pivot) + pivot − p0) (plus vers φ · D, the arc push of
    engine.deform.basis.arc_push; and its normal change) in place."""
    rt = np.flatnonzero(ops.rotate)
    if not len(rt):
        return
    size = len(rest)
    p = influence.position[rt].astype(np.int64)
    move, w, turn = _rotation_moves(influence, c, rt, rest[p])
    add += _scatter(p, move, size).ravel()
    if add_n is not None and normals is not None:
        add_n += _scatter(p, w * np.einsum("kij,kj->ki", turn, normals[p]), size).ravel()


def _rotation_moves(influence: Influence, c: np.ndarray, entries: np.ndarray,
                    points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The ROTATE ``entries``' displacements of their rest ``points``, w · (R − I)(p0 − pivot) + vers φ · D (the
    arc push of engine.deform.basis.arc_push), with each entry's weight and R − I for the normals."""
    mats, pivots = rotation_uniforms(influence, c)
    slot = influence.slot[entries]
    w = influence.weight[entries].astype(np.float64)[:, None]
    # (R − I)(p0 − pivot), not R(p0 − pivot) + pivot − p0: the same number, but exactly 0 when R = I, so a zero
    # contraction is the rest pose to the last bit (the other form leaves rounding noise of ~1e-17)
    turn = (mats - np.eye(3))[slot]
    move = w * np.einsum("kij,kj->ki", turn, points - pivots[slot])
    push = influence.delta[entries]
    if push.any():  # arc rotations: the radial push times vers φ = (3 − trace R) / 2
        vers = 0.5 * (3.0 - np.trace(mats, axis1=1, axis2=2))
        move += vers[slot][:, None] * push
    return move, w, turn


def evaluate_positions(rest: np.ndarray, influence: Influence, contractions: np.ndarray) -> np.ndarray:
    """Deformed positions only (what a shape-key evaluator returns), for the given contraction per deformer."""
    ops = _operators(influence)
    c = _contractions(influence, contractions)
    pos, _ = _linear(ops, c, np.asarray(rest, dtype=np.float64), None)
    _rotations(rest, None, influence, ops, c, pos, None)
    return pos.reshape(-1, 3)


def evaluate(
    rest: np.ndarray, normals: np.ndarray, influence: Influence, contractions: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Deformed positions and normals for all positions, from rest, for the given contraction per deformer."""
    ops = _operators(influence)
    c = _contractions(influence, contractions)
    pos, nrm = _linear(ops, c, np.asarray(rest, dtype=np.float64), np.asarray(normals, dtype=np.float64))
    assert nrm is not None
    _rotations(rest, normals, influence, ops, c, pos, nrm)
    return pos.reshape(-1, 3), _unit(nrm.reshape(-1, 3))


@dataclass
class _Subset:
    """The operators restricted to some positions: their rows of the sparse matrices, their ROTATE entries."""

    key: tuple
    at: np.ndarray  # the positions, sorted and unique
    ops: _Operators
    rotate: np.ndarray  # indices of the ROTATE entries on those positions
    local: np.ndarray  # each such entry's index into ``at``


_SUBSETS: dict[int, dict[bytes, _Subset]] = {}  # per Influence (as _CACHE), per set of positions


def _subset(influence: Influence, at: np.ndarray) -> _Subset:
    key = _key(influence)
    cached = _SUBSETS.get(id(influence), {}).get(at.tobytes())
    if cached is not None and cached.key == key:
        return cached
    # only the entries on these positions, never the whole mesh's operators: a dataset's head costs ~1 ms here
    # instead of the ~30 ms of building all of them (each row holds the same entries in the same order, so the
    # sums are the same to the bit)
    position = influence.position.astype(np.int64)
    entries = np.flatnonzero(np.isin(position, at))
    local = np.searchsorted(at, position[entries])
    ops = _build(key, influence, entries, local, len(at))
    rotate = entries[ops.rotate]
    found = _Subset(key, at, ops, rotate, local[ops.rotate])
    if id(influence) not in _SUBSETS:
        _SUBSETS[id(influence)] = {}
        weakref.finalize(influence, _SUBSETS.pop, id(influence), None)
    _SUBSETS[id(influence)][at.tobytes()] = found
    return found


def evaluate_positions_at(rest: np.ndarray, influence: Influence, contractions: np.ndarray,
                          at: np.ndarray) -> np.ndarray:
    """``evaluate_positions(rest, influence, contractions)[at]``, the same numbers, at a cost that grows with
    len(at) instead of the mesh: a dataset needs 68 deformed landmarks per image, not 30k positions. The rows
    of the operators for ``at`` are cut once and cached."""
    at = np.asarray(at, dtype=np.int64)
    unique, back = np.unique(at, return_inverse=True)
    sub = _subset(influence, unique)
    c = _contractions(influence, contractions)
    rest_at = np.asarray(rest, dtype=np.float64)[unique]
    pos, _ = _linear(sub.ops, c, rest_at, None)
    if len(sub.rotate):  # as _rotations, over the entries on these positions, in their order (same sums)
        move, _, _ = _rotation_moves(influence, c, sub.rotate, rest_at[sub.local])
        pos += _scatter(sub.local, move, len(unique)).ravel()
    return pos.reshape(-1, 3)[back]
