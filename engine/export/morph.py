"""Every deformer as linear morph targets plus a weight rule: mimika's deformation, written as rest + Σ w·Δ.

glTF morph targets (and Blender shape keys) are linear: ``P = rest + Σ_t w_t Δ_t``. Most of mimika already is
(ADD bases), and the two non-linear parts are rewritten *exactly* as extra targets whose weights are non-linear
functions of the contractions (the weight sets and animation carry those weights, already evaluated):

- ROTATE ``w(v)·(R(cθ)(P0 − p) + p − P0)``: Rodrigues' ``R(φ) = I + sin φ K + (1 − cos φ) K²`` splits it into
  ``NAME`` = ``w·sinθ·K(P0 − p)`` with weight ``sin(cθ)/sin θ`` and ``NAME#versine`` = ``w·(1 − cos θ)·K²(P0 − p)``
  with weight ``(1 − cos cθ)/(1 − cos θ)``. Both weights are 1 at contraction 1 and ``NAME`` alone is the
  linearisation, so a shape-key slider still does the right thing for small angles. Normals: the same with n0.
- BLEND (thesis eq. 3.1, ``Σ|c_i| c_i D_i / Σ|c_i|`` over the zones touching a vertex): a vertex only one zone
  touches moves by ``c_i D_i``, so it stays in the zone's own target. For each set S of ≥ 2 zones that share
  vertices, zone i gets ``NAME#blend:A+B…`` holding D_i on exactly those vertices, weight ``|c_i| c_i / Σ_S |c_j|``.

So the targets evaluated with ``weights(c)`` reproduce engine.deform.evaluate.evaluate to float32 rounding. The one
approximation is between samples of an animation: glTF interpolates weights linearly, the rules are not linear.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from engine.deform.basis import ADD, BLEND, ROTATE
from engine.deform.influence import Influence, pack
from engine.geometry.mesh import face_normal_sums
from engine.scene.build import Scene

LINEAR, BLEND_SHARE, SINE, VERSINE = "linear", "blend", "sine", "versine"


@dataclass
class Target:
    """One morph target over welded position indices: what it moves and how its weight follows contractions."""

    name: str
    deformer: int  # index into the scene's deformers
    rule: str  # LINEAR, BLEND_SHARE, SINE or VERSINE
    position: np.ndarray  # (k,) int64 position indices, sorted, unique
    dpos: np.ndarray  # (k, 3) float64 position delta at weight 1
    dnrm: np.ndarray  # (k, 3) float64 normal delta at weight 1
    share: tuple[int, ...] = ()  # BLEND_SHARE: the deformers that share these vertices
    angle: float = 0.0  # SINE/VERSINE: radians at contraction 1


def skew(axis: np.ndarray) -> np.ndarray:
    x, y, z = axis
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _sin_scale(angle: float) -> float:
    return math.sin(angle) if abs(math.sin(angle)) > 1e-6 else 1.0


def _vers_scale(angle: float) -> float:
    return 1.0 - math.cos(angle) if abs(1.0 - math.cos(angle)) > 1e-9 else 1.0


def scene_influence(scene: Scene) -> Influence:
    """The same packed influence the selection system builds for the GPU."""
    mesh = scene.mesh
    return pack(list(scene.bases), mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))


def _merge(name: str, deformer: int, rule: str, pos: np.ndarray, dpos: np.ndarray, dnrm: np.ndarray,
           **extra) -> Target:
    order = np.argsort(pos, kind="stable")
    return Target(name, deformer, rule, pos[order].astype(np.int64), dpos[order].astype(np.float64),
                  dnrm[order].astype(np.float64), **extra)


def build_targets(influence: Influence, rest: np.ndarray, normals: np.ndarray, names: list[str]) -> list[Target]:
    """Targets in deformer order: NAME first, then its ``#versine`` or ``#blend:…`` companions."""
    pos = influence.position.astype(np.int64)
    kind = influence.kind
    blend = kind == BLEND
    # The set of BLEND deformers whose own vertices include each position: eq. 3.1 averages over exactly those.
    cover: dict[int, tuple[int, ...]] = {}
    for p, m in zip(pos[blend], influence.deformer[blend], strict=True):
        cover[int(p)] = (*cover.get(int(p), ()), int(m))
    targets: list[Target] = []
    for m, name in enumerate(names):
        mine = influence.deformer == m
        if not mine.any():
            continue
        rows = np.nonzero(mine)[0]
        k = kind[rows]
        if np.any(k == ROTATE):
            rot = next(r for r in influence.rotations if r.deformer == m)
            p = pos[rows]
            w = influence.weight[rows].astype(np.float64)[:, None]
            kk = skew(np.asarray(rot.axis, dtype=np.float64))
            rel = rest[p] - np.asarray(rot.pivot, dtype=np.float64)
            n0 = normals[p]
            s, v = _sin_scale(rot.angle), _vers_scale(rot.angle)
            targets.append(_merge(name, m, SINE, p, s * w * (rel @ kk.T), s * w * (n0 @ kk.T), angle=rot.angle))
            k2 = kk @ kk
            push = influence.delta[rows].astype(np.float64)  # the arc push, per unit versine (0 for most)
            targets.append(_merge(f"{name}#versine", m, VERSINE, p, v * (w * (rel @ k2.T) + push),
                                  v * w * (n0 @ k2.T), angle=rot.angle))
            continue
        delta = influence.delta[rows].astype(np.float64)
        dnormal = influence.dnormal[rows].astype(np.float64)
        shares = [cover.get(int(p), (m,)) if kk_ == BLEND else (m,) for p, kk_ in zip(pos[rows], k, strict=True)]
        own = np.array([len(s) == 1 for s in shares])
        targets.append(_merge(name, m, LINEAR, pos[rows][own], delta[own], dnormal[own]))
        for group in sorted({s for s in shares if len(s) > 1}):
            sel = np.array([s == group for s in shares])
            label = "+".join(names[j] for j in group)
            targets.append(_merge(f"{name}#blend:{label}", m, BLEND_SHARE, pos[rows][sel], delta[sel],
                                  dnormal[sel], share=group))
    return targets


def target_weights(targets: list[Target], contractions: np.ndarray) -> np.ndarray:
    """The weight of every target for one contraction vector (indexed by deformer)."""
    c = np.asarray(contractions, dtype=np.float64)
    out = np.zeros(len(targets))
    for t, target in enumerate(targets):
        cm = float(c[target.deformer])
        if target.rule == LINEAR:
            out[t] = cm
        elif target.rule == SINE:
            out[t] = math.sin(cm * target.angle) / _sin_scale(target.angle)
        elif target.rule == VERSINE:
            out[t] = (1.0 - math.cos(cm * target.angle)) / _vers_scale(target.angle)
        else:
            den = sum(abs(float(c[j])) for j in target.share)
            out[t] = abs(cm) * cm / den if den > 0.0 else 0.0
    return out


def apply_targets(rest: np.ndarray, normals: np.ndarray, targets: list[Target],
                  weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """rest + Σ w·Δ (and the normalised normals): what a glTF viewer computes, over welded positions."""
    pos = rest.astype(np.float64).copy()
    nrm = normals.astype(np.float64).copy()
    for target, w in zip(targets, weights, strict=True):
        if w != 0.0:
            np.add.at(pos, target.position, w * target.dpos)
            np.add.at(nrm, target.position, w * target.dnrm)
    length = np.linalg.norm(nrm, axis=1, keepdims=True)
    return pos, np.divide(nrm, length, out=np.zeros_like(nrm), where=length > 1e-30)


__all__ = ["ADD", "Target", "build_targets", "target_weights", "apply_targets", "scene_influence"]
