"""Pack deformer bases into the per-vertex layout the vertex shader reads, once per selection.

Layout: entries sorted by position; each entry is three RGBA32F texels of a buffer texture
``(deformer, kind, rotation slot, weight) (D.xyz, 0) (dN.xyz, 0)`` (with skin wrinkles on, a linear entry's
weight and the two zeros carry its strain: ``texels``); each position has (offset, count) into
the entries. ``dN`` is the first-order change of the vertex normal for a linear deformer at contraction 1, the
same quantity glTF morph targets carry, so shading follows the skin at O(deformers) cost per frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from engine.core.numeric import normalize
from engine.deform.basis import ADD, BLEND, ROTATE, Basis, arc_push
from engine.geometry.mesh import face_normal_sums

MAX_DEFORMERS = 128
MAX_ROTATIONS = 16


@dataclass
class Rotation:
    deformer: int
    pivot: np.ndarray
    axis: np.ndarray
    angle: float


@dataclass
class Influence:
    position: np.ndarray  # (n,) int32 position index of each entry, sorted
    deformer: np.ndarray  # (n,) int32
    kind: np.ndarray  # (n,) int32
    slot: np.ndarray  # (n,) int32 rotation slot (ROTATE entries)
    weight: np.ndarray  # (n,) float32
    delta: np.ndarray  # (n, 3) float32
    dnormal: np.ndarray  # (n, 3) float32
    span: np.ndarray  # (P, 2) int32 (offset, count) per position
    rotations: list[Rotation]
    deformers: int

    def texels(self, strain: np.ndarray | None = None) -> np.ndarray:
        """The buffer texture's texels. ``strain`` (entries, 3; engine.deform.strain.entry_strains) fills the
        slots a linear entry leaves unused, (e_tt, e_bb, e_tb) in (D.w, dN.w, weight): the shader's WRINKLES
        build reads them with the texels it fetches anyway (a linear entry's weight is 1 and never read)."""
        n = len(self.position)
        out = np.zeros((n, 3, 4), dtype=np.float32)
        out[:, 0, 0] = self.deformer
        out[:, 0, 1] = self.kind
        out[:, 0, 2] = self.slot
        out[:, 0, 3] = self.weight
        out[:, 1, :3] = self.delta
        out[:, 2, :3] = self.dnormal
        if strain is not None:
            linear = self.kind != ROTATE
            out[linear, 1, 3] = strain[linear, 0]
            out[linear, 2, 3] = strain[linear, 1]
            out[linear, 0, 3] = strain[linear, 2]
        return out.reshape(-1, 4)


NORMAL_STEP = 0.01


def normal_delta(
    rest: np.ndarray, triangles: np.ndarray, base_sums: np.ndarray, index: np.ndarray, delta: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """d(normal)/d(contraction) at rest where ``delta`` moves ``index``; touches only the faces around them.

    A derivative (finite step NORMAL_STEP), not the difference at contraction 1: a zone at full contraction
    can fold triangles, and extrapolating that difference back to small contractions gives wrong shading.
    """
    moved = np.zeros(len(rest), dtype=bool)
    moved[index] = True
    # the three corner tests apart and a mask in place of np.unique(return_inverse=True): the same faces and
    # indices, at a fraction of the cost (paid per deformer on every scene load, issue 16)
    faces = triangles[moved[triangles[:, 0]] | moved[triangles[:, 1]] | moved[triangles[:, 2]]]
    if len(faces) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros((0, 3))
    used = np.zeros(len(rest), dtype=bool)
    used[faces] = True
    local = np.flatnonzero(used)  # sorted, as np.unique gives them
    remap = np.cumsum(used) - 1
    local_faces = remap[faces]
    before = rest[local]
    after = before.copy()
    where = np.searchsorted(local, index)
    after[where] += NORMAL_STEP * delta
    old = face_normal_sums(before, local_faces)
    new = face_normal_sums(after, local_faces)
    sums = base_sums[local]
    return local, (normalize(sums - old + new) - normalize(sums)) / NORMAL_STEP


def pack(
    bases: list[Basis | None], rest: np.ndarray, triangles: np.ndarray, base_sums: np.ndarray
) -> Influence:
    """One Influence for all deformers; ``bases[m]`` is deformer m's basis (None: selects nothing yet)."""
    if len(bases) > MAX_DEFORMERS:
        raise ValueError(f"at most {MAX_DEFORMERS} zones and muscles per scene, got {len(bases)}")
    cols: dict[str, list[np.ndarray]] = {k: [] for k in ("pos", "m", "kind", "slot", "w", "d", "dn")}
    rotations: list[Rotation] = []
    for m, basis in enumerate(bases):
        if basis is None or basis.count == 0:
            continue
        if basis.kind == ROTATE:
            if len(rotations) >= MAX_ROTATIONS:
                raise ValueError(f"at most {MAX_ROTATIONS} rotation deformers per scene")
            assert basis.weight is not None and basis.pivot is not None and basis.axis is not None
            slot = len(rotations)
            rotations.append(Rotation(m, basis.pivot, basis.axis, basis.angle))
            k = basis.count
            pos, w = basis.index, basis.weight
            # ROTATE entries have no displacement of their own; D holds the arc push (× vers φ), if any
            d = arc_push(rest[pos], w, basis.pivot, basis.axis, basis.angle) if basis.arc else np.zeros((k, 3))
            dn = np.zeros((k, 3))
        else:
            assert basis.delta is not None
            slot = 0
            ring, dn_ring = normal_delta(rest, triangles, base_sums, basis.index, basis.delta)
            pos = np.union1d(basis.index, ring)
            k = len(pos)
            d = np.zeros((k, 3))
            d[np.searchsorted(pos, basis.index)] = basis.delta
            dn = np.zeros((k, 3))
            dn[np.searchsorted(pos, ring)] = dn_ring
            w = np.ones(k)
        kinds = np.full(k, basis.kind)
        if basis.kind == BLEND:
            # Neighbours whose normal changes but which the zone does not move are not *in* the zone: eq. 3.1
            # must not average them with a zero displacement, so their normal change is simply added.
            kinds[~np.isin(pos, basis.index)] = ADD
        cols["pos"].append(pos)
        cols["m"].append(np.full(k, m))
        cols["kind"].append(kinds)
        cols["slot"].append(np.full(k, slot))
        cols["w"].append(w)
        cols["d"].append(d)
        cols["dn"].append(dn)
    if cols["pos"]:
        pos = np.concatenate(cols["pos"])
        order = np.argsort(pos, kind="stable")
        joined = {k: np.concatenate(v)[order] for k, v in cols.items()}
    else:
        joined = {k: np.zeros((0, 3) if k in ("d", "dn") else 0) for k in cols}
    counts = np.bincount(joined["pos"].astype(np.int64), minlength=len(rest))
    offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
    return Influence(
        position=joined["pos"].astype(np.int32),
        deformer=joined["m"].astype(np.int32),
        kind=joined["kind"].astype(np.int32),
        slot=joined["slot"].astype(np.int32),
        weight=joined["w"].astype(np.float32),
        delta=joined["d"].astype(np.float32),
        dnormal=joined["dn"].astype(np.float32),
        span=np.stack([offsets, counts], axis=1).astype(np.int32),
        rotations=rotations,
        deformers=len(bases),
    )


__all__ = ["ADD", "BLEND", "ROTATE", "Influence", "Rotation", "pack", "normal_delta", "MAX_DEFORMERS"]
