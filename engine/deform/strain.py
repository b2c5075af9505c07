"""Skin strain: the small-strain tensor each linear deformer's displacement causes on the rest surface.

Strain is linear in the contractions to first order, like the displacement, so it rides in the same influence
entries: three numbers per ADD/BLEND entry, the strain of that deformer at contraction 1 at that position,
``(e_tt, e_bb, e_tb)`` in a per-position tangent frame that the shader rebuilds from the rest normal alone
(``strain_frame``; shaders/deform.glsl's ``strain_frame`` is the same rule), so no frame has to be stored. ROTATE
entries are rigid: no strain. The shader sums the numbers like the displacement, finds the most compressive principal
direction per vertex and weights the line families across it (deform.glsl line_weights, twin ``line_weights``);
shaders/face.frag draws the grooves.

Per triangle the displacement field's gradient is taken in the triangle's plane (the deformation gradient of
the linear interpolation), its symmetric in-plane part is the strain; each position averages the strains of the
triangles around it, weighted by area (triangles the deformer does not move count with zero strain).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from engine.deform.basis import ADD, BLEND, ROTATE
from engine.deform.evaluate import _contractions
from engine.deform.influence import Influence

# The line families (shaders/deform.glsl line_weights): plane normals in the mesh frame (right, up, front). Lines
# run along the surface where it cuts these planes: horizontal (up), vertical (right) and the two diagonals of the
# front view: the orientations skin lines take on a head seen from the front, each within ~22 degrees of one
# family. Four, so the fragment shader's work is one vec4 wide (a side surface, which sees 'right' edge-on, gets
# horizontal lines).
_R = 0.5 ** 0.5
FAMILIES = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [_R, _R, 0.0], [_R, -_R, 0.0]])
SATURATION = 0.25  # deform.glsl's: compression beyond the threshold for 1 - 1/e of the full effect

# |up × n|² below this (the normal within ~6° of the up axis: crown, under the chin) takes the frame from the
# front axis instead: any tangent field has a singular point, this rule keeps it off skin that moves
FRAME_SWITCH = 0.01


@dataclass(frozen=True)
class Wrinkles:
    """Skin-line shading settings (scene key ``wrinkles:``, docs/scene-format.md)."""

    enabled: bool = True
    # chosen on the bundled head and MakeHuman (presets joy, surprise, anger, sadness at 512²): by eye, and by
    # the classifier of benchmarks/expression_reading.py over threshold 0.1/0.15/0.2 (strength 1.0/1.3/1.5): mean
    # p(intended) 0.56/0.61/0.61 (0.47 without lines); 0.2 keeps joy smoother but loses most of anger's lines on
    # the bundled head (compressed ~0.17-0.29 there)
    strength: float = 1.3  # normal tilt at full effect (slope of the line profile at its steepest)
    wavelength: float = 0.02  # line spacing as a fraction of the drawn mesh's bounding-box diagonal (8 mm there)
    threshold: float = 0.15  # compression (principal strain) below which skin stays smooth
    cavity: float = 0.35  # how much the bottom of a line darkens at full effect (0: none)

    def uniforms(self, size: float) -> tuple[float, float, float, float]:
        """``u_wrinkle``: (strength, wavelength in scene units, threshold, cavity) for a mesh of this size."""
        return (self.strength, self.wavelength * size, self.threshold, self.cavity)


def strain_frame(normals: np.ndarray, up: np.ndarray, front: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per position the unit tangent ``t`` (horizontal: up × n; front × n near the poles) and ``b = n × t``."""
    n = np.asarray(normals, dtype=np.float64)
    t = np.cross(np.asarray(up, dtype=np.float64)[None, :], n)
    polar = np.einsum("ij,ij->i", t, t) < FRAME_SWITCH
    t[polar] = np.cross(np.asarray(front, dtype=np.float64)[None, :], n[polar])
    length = np.linalg.norm(t, axis=1)
    t = np.divide(t, length[:, None], out=np.zeros_like(t), where=length[:, None] > 0.0)
    return t, np.cross(n, t)


# the six distinct components of a symmetric 3x3 tensor, in the order of shaders' (v_strain_d, v_strain_o)
PAIRS = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))


def triangle_strains(rest: np.ndarray, triangles: np.ndarray, delta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per triangle the in-plane small-strain tensor of the displacement ``delta`` (per position) as a
    tangential tensor in mesh coordinates, (F, 6) in PAIRS order, and the triangle's area (0 for degenerate
    ones, whose strain is 0)."""
    a = rest[triangles[:, 0]]
    e1, e2 = rest[triangles[:, 1]] - a, rest[triangles[:, 2]] - a
    cross = np.cross(e1, e2)
    area2 = np.linalg.norm(cross, axis=1)
    ok = area2 > 1e-12 * max(float(np.max(area2, initial=0.0)), 1e-300)
    l1 = np.linalg.norm(e1, axis=1)
    tu = np.divide(e1, l1[:, None], out=np.zeros_like(e1), where=ok[:, None])
    nu = np.divide(cross, area2[:, None], out=np.zeros_like(cross), where=ok[:, None])
    bu = np.cross(nu, tu)
    # corners (0, 0), (x1, 0), (x2, y2) in the frame (tu, bu): the gradient of the interpolated displacement
    x2, y2 = np.einsum("ij,ij->i", e2, tu), np.einsum("ij,ij->i", e2, bu)
    d0 = delta[triangles[:, 0]]
    g_u = (delta[triangles[:, 1]] - d0) * np.divide(1.0, l1, out=np.zeros_like(l1), where=ok)[:, None]
    g_v = (delta[triangles[:, 2]] - d0 - g_u * x2[:, None]) * np.divide(
        1.0, y2, out=np.zeros_like(y2), where=ok & (y2 != 0.0))[:, None]
    e_uu = np.einsum("ij,ij->i", g_u, tu)
    e_vv = np.einsum("ij,ij->i", g_v, bu)
    e_uv = 0.5 * (np.einsum("ij,ij->i", g_u, bu) + np.einsum("ij,ij->i", g_v, tu))
    out = np.empty((len(triangles), 6))
    for k, (i, j) in enumerate(PAIRS):
        out[:, k] = e_uu * tu[:, i] * tu[:, j] + e_vv * bu[:, i] * bu[:, j] + e_uv * (tu[:, i] * bu[:, j]
                                                                                       + bu[:, i] * tu[:, j])
    return out, np.where(ok, 0.5 * area2, 0.0)


def _project(tensor6: np.ndarray, t: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(k, 6) tensors → (k, 3): (t·E t, b·E b, t·E b)."""
    out = np.zeros((len(t), 3))
    for k, (i, j) in enumerate(PAIRS):
        scale = 1.0 if i == j else 2.0  # off-diagonal pairs stand for E_ij and E_ji
        c = tensor6[:, k]
        out[:, 0] += c * t[:, i] * t[:, j] * scale
        out[:, 1] += c * b[:, i] * b[:, j] * scale
        out[:, 2] += c * (t[:, i] * b[:, j] + (t[:, j] * b[:, i] if i != j else 0.0))
    return out


def entry_strains(influence: Influence, rest: np.ndarray, triangles: np.ndarray, normals: np.ndarray,
                  up: np.ndarray, front: np.ndarray) -> np.ndarray:
    """(entries, 3) float32: each ADD/BLEND entry's (e_tt, e_bb, e_tb) at contraction 1 in ``strain_frame``;
    zeros for ROTATE entries. Touches only the triangles around each deformer's moved positions."""
    rest = np.asarray(rest, dtype=np.float64)
    triangles = np.asarray(triangles, dtype=np.int64)
    out = np.zeros((len(influence.position), 3), np.float32)
    linear = np.flatnonzero(influence.kind != ROTATE)
    if not len(linear) or not len(triangles):
        return out
    size = len(rest)
    t_frame, b_frame = strain_frame(normals, up, front)
    corner = (rest[triangles[:, 1]] - rest[triangles[:, 0]], rest[triangles[:, 2]] - rest[triangles[:, 0]])
    area = 0.5 * np.linalg.norm(np.cross(*corner), axis=1)
    vertex_area = np.zeros(size)
    for k in range(3):
        vertex_area += np.bincount(triangles[:, k], weights=area, minlength=size)
    order = linear[np.argsort(influence.deformer[linear], kind="stable")]
    deformer = influence.deformer[order]
    starts = np.flatnonzero(np.r_[True, deformer[1:] != deformer[:-1]])
    delta = np.zeros((size, 3))
    for lo, hi in zip(starts, np.r_[starts[1:], len(order)], strict=True):
        entries = order[lo:hi]
        pos = influence.position[entries].astype(np.int64)
        moving = np.any(influence.delta[entries] != 0.0, axis=1)
        if not moving.any():
            continue
        delta[pos] = influence.delta[entries]
        moved = np.zeros(size, dtype=bool)
        moved[pos[moving]] = True
        faces = triangles[moved[triangles[:, 0]] | moved[triangles[:, 1]] | moved[triangles[:, 2]]]
        # on the positions these triangles use only, as engine.deform.influence.normal_delta does
        used = np.zeros(size, dtype=bool)
        used[faces] = True
        local = np.flatnonzero(used)
        remap = np.cumsum(used) - 1
        local_faces = remap[faces]
        tensor, face_area = triangle_strains(rest[local], local_faces, delta[local])
        delta[pos] = 0.0  # the scratch array is all zeros again for the next deformer
        weighted = tensor * face_area[:, None]
        summed = np.zeros((len(local), 6))
        for k in range(3):
            for j in range(6):
                summed[:, j] += np.bincount(local_faces[:, k], weights=weighted[:, j], minlength=len(local))
        inside = used[pos]  # entries off these triangles (none expected) keep zero strain
        entries, pos = entries[inside], pos[inside]
        inv = np.divide(1.0, vertex_area[pos], out=np.zeros(len(pos)), where=vertex_area[pos] > 0)
        out[entries] = _project(summed[remap[pos]] * inv[:, None], t_frame[pos], b_frame[pos])
    return out


def evaluate_strain(influence: Influence, strains: np.ndarray, contractions: np.ndarray) -> np.ndarray:
    """The numpy twin of deform.glsl's strain sum: (P, 3) frame components for these contractions, ADD entries
    summed, BLEND ones averaged with weights |c| as their displacement is (thesis eq. 3.1)."""
    size = len(influence.span)
    c = _contractions(influence, contractions)  # padded or cut to the deformers, as the displacement twin's
    pos = influence.position.astype(np.int64)
    cm = c[influence.deformer.astype(np.int64)]
    e = strains.astype(np.float64)
    out = np.zeros((size, 3))
    add = influence.kind == ADD
    for k in range(3):
        out[:, k] = np.bincount(pos[add], weights=cm[add] * e[add, k], minlength=size)
    bl = influence.kind == BLEND
    if bl.any():
        w = np.abs(cm[bl])
        den = np.bincount(pos[bl], weights=w, minlength=size)
        for k in range(3):
            num = np.bincount(pos[bl], weights=w * cm[bl] * e[bl, k], minlength=size)
            out[:, k] += np.divide(num, den, out=np.zeros(size), where=den > 0.0)
    return out


def skin_origin(mesh) -> np.ndarray:  # noqa: ANN001 - engine.geometry.mesh.MeshData
    """The centre of the drawn mesh's bounding box: where the families' phases start."""
    drawn = mesh.rest[mesh.vertex_pos] if len(mesh.vertex_pos) else np.zeros((1, 3))
    return 0.5 * (drawn.min(axis=0) + drawn.max(axis=0))


def _depth(x: np.ndarray) -> np.ndarray:
    """deform.glsl skin_depth."""
    return 0.6 + 0.4 * np.sin(x @ [0.57, -0.41, 0.49] + 0.6) * np.sin(x @ [-0.43, 0.61, 0.37] + 2.3)


def line_weights(strain: np.ndarray, rest: np.ndarray, normals: np.ndarray, frame: np.ndarray, origin: np.ndarray,
                 wrinkles: Wrinkles, size: float) -> np.ndarray:
    """The numpy twin of deform.glsl line_weights: (P, 4) per position, from the (P, 3) frame components of
    ``evaluate_strain``, the rest positions and normals, the mesh frame (rows right, up, front)."""
    e = np.asarray(strain, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    _, _, threshold, _ = wrinkles.uniforms(size)
    wavelength = wrinkles.wavelength * size
    mean = 0.5 * (e[:, 0] + e[:, 1])
    radius = np.sqrt(0.25 * (e[:, 0] - e[:, 1]) ** 2 + e[:, 2] ** 2)
    lowest = mean - radius
    over = -lowest - threshold
    t, b = strain_frame(n, frame[1], frame[2])
    v1 = np.stack([e[:, 2], lowest - e[:, 0]], axis=1)
    v2 = np.stack([lowest - e[:, 1], e[:, 2]], axis=1)
    v = np.where((np.einsum("ij,ij->i", v1, v1) > np.einsum("ij,ij->i", v2, v2))[:, None], v1, v2)
    vl = np.linalg.norm(v, axis=1)
    v = np.where((vl > 1e-20)[:, None], v / np.where(vl > 1e-20, vl, 1.0)[:, None], [1.0, 0.0])
    d = v[:, :1] * t + v[:, 1:] * b
    families = FAMILIES @ frame
    an = n @ families.T
    len2 = 1.0 - an * an
    c = d @ families.T
    cos2 = np.divide(c * c, len2, out=np.zeros_like(c), where=len2 > 1e-6)
    w = cos2 ** 8 * len2
    total = w.sum(axis=1)
    x = (np.asarray(rest, dtype=np.float64) - origin) / wavelength
    scale = np.where((over > 0.0) & (total > 0.0),
                     (1.0 - np.exp(-np.maximum(over, 0.0) / SATURATION)) * _depth(x)
                     / np.where(total > 0.0, total, 1.0), 0.0)
    return w * scale[:, None]
