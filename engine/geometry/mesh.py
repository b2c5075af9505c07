"""Render-ready mesh data: welded positions for deformation, split vertices for UV seams, normals, tangents."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from engine.core.cache import cached, key_of, source_digest
from engine.core.numeric import normalize
from engine.geometry.objfile import Material, ObjData

AXES = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0), "+z": (0, 0, 1), "-z": (0, 0, -1)}


def frame_matrix(up: str, front: str) -> np.ndarray:
    """Rows (right, up, front) in mesh coordinates; right = up × front (the viewer's right in a front view)."""
    u = np.array(AXES[up], dtype=np.float64)
    f = np.array(AXES[front], dtype=np.float64)
    return np.stack([np.cross(u, f), u, f])


@dataclass
class DrawGroup:
    part: str
    material: Material
    first: int  # offset into ``indices`` (in indices, not bytes)
    count: int


@dataclass
class MeshData:
    """Everything a renderer and the deformers need. Position index = the OBJ's ``v`` line order."""

    rest: np.ndarray  # (P, 3) float64 rest positions
    normals: np.ndarray  # (P, 3) float64 smooth normals per welded position
    triangles: np.ndarray  # (F, 3) int64 position indices of drawn triangles
    vertex_pos: np.ndarray  # (R, ) int64 render vertex -> position index
    vertex_uv: np.ndarray  # (R, 2) float32
    vertex_tangent: np.ndarray  # (R, 4) float32, w = handedness
    indices: np.ndarray  # (3F,) uint32 render-vertex indices, grouped by draw group
    groups: list[DrawGroup]
    part_positions: dict[str, np.ndarray]  # part -> sorted unique position indices
    frame: np.ndarray  # (3, 3) rows right, up, front
    size: float  # diagonal of the drawn bounding box, the yardstick for tolerances and camera

    def positions_of(self, parts: list[str]) -> np.ndarray:
        if not parts:
            return np.zeros(0, dtype=np.int64)
        if len(set(parts)) == 1:
            return self.part_positions[parts[0]]  # already sorted and unique
        return sorted_unique(np.concatenate([self.part_positions[p] for p in parts]))


def sorted_unique(values: np.ndarray) -> np.ndarray:
    """np.unique by sorting: numpy 2.x's hash-based unique is several times slower on index arrays."""
    ordered = np.sort(values)
    return ordered[np.concatenate(([True], ordered[1:] != ordered[:-1]))] if len(ordered) else ordered


def face_normal_sums(positions: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Area-weighted sum of face normals at each position (unnormalised)."""
    a, b, c = (positions[triangles[:, k]] for k in range(3))
    cross = np.cross(b - a, c - a)
    sums = np.zeros_like(positions)
    for k in range(3):
        for axis in range(3):
            sums[:, axis] += np.bincount(triangles[:, k], weights=cross[:, axis], minlength=len(positions))
    return sums


def smooth_normals(positions: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Unit area-weighted normals at each position: the rest normals, and the renderer's normals of a deformed
    face (shaders/normals_tf.vert is the twin)."""
    return normalize(face_normal_sums(positions, triangles))


def normal_fans(vertex_pos: np.ndarray, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """What shaders/normals_tf.vert sums: per render vertex an (offset, count) span into pairs, and the pairs,
    the other two corners (render vertices, in winding order) of each triangle around its welded position.
    Summing cross(b - p, c - p) over a vertex's pairs is face_normal_sums at its position, seams included."""
    tris = np.asarray(indices, dtype=np.int64).reshape(-1, 3)
    centre = np.asarray(vertex_pos, dtype=np.int64)[tris].ravel()  # corner k of triangle t at 3t + k
    # cross(b - a, c - a) is the same for the three rotations of a triangle's corners
    others = np.stack([tris[:, [1, 2]], tris[:, [2, 0]], tris[:, [0, 1]]], axis=1).reshape(-1, 2)
    pairs = np.ascontiguousarray(others[np.argsort(centre, kind="stable")], dtype=np.int32)
    count = np.bincount(centre, minlength=int(vertex_pos.max(initial=-1)) + 1)
    start = np.cumsum(count) - count
    spans = np.stack([start[vertex_pos], count[vertex_pos]], axis=1).astype(np.int32)
    return spans, pairs


def build_mesh(obj: ObjData, draw: list[str], up: str, front: str, cache: Path | None = None) -> MeshData:
    """Triangles of the ``draw`` parts, split per distinct (position, uv) for rendering. With a ``cache`` folder
    (engine.core.cache; a scene's) the split, normals and tangents are kept there, keyed by the corners,
    positions and texture coordinates they come from and by this module's source."""
    corner_v: list[np.ndarray] = []
    corner_t: list[np.ndarray] = []
    group_keys: list[tuple[str, str]] = []
    group_tris: list[np.ndarray] = []
    part_positions: dict[str, np.ndarray] = {}
    for name, part in obj.parts.items():
        v = np.asarray(part.corners_v, dtype=np.int64)
        part_positions[name] = sorted_unique(v)
        if name not in draw:
            continue
        t = np.asarray(part.corners_vt, dtype=np.int64)
        mats = np.asarray(part.materials)
        for mat in dict.fromkeys(part.materials):
            tri = np.nonzero(mats == mat)[0]
            corners = (tri[:, None] * 3 + np.arange(3)).ravel()
            corner_v.append(v[corners])
            corner_t.append(t[corners])
            group_keys.append((name, mat))
            group_tris.append(tri)
    cv = np.concatenate(corner_v)
    ct = np.concatenate(corner_t)
    rest = obj.positions
    uvs = obj.uvs if len(obj.uvs) else np.zeros((1, 2))
    code = source_digest(__file__)
    if cache is not None and code is not None:
        key = key_of(b"mesh-1", code, rest, uvs, cv, ct)
        arrays = cached(cache, key, lambda: _split(rest, uvs, cv, ct))
    else:
        arrays = _split(rest, uvs, cv, ct)
    triangles = cv.reshape(-1, 3)
    groups: list[DrawGroup] = []
    first = 0
    for (name, mat), tris in zip(group_keys, group_tris, strict=True):
        count = len(tris) * 3
        material = obj.materials.get(mat) or Material(mat or name)
        groups.append(DrawGroup(name, material, first, count))
        first += count
    drawn = sorted_unique(cv)
    lo, hi = rest[drawn].min(axis=0), rest[drawn].max(axis=0)
    return MeshData(
        rest=rest,
        normals=arrays["normals"],
        triangles=triangles,
        vertex_pos=arrays["vertex_pos"],
        vertex_uv=arrays["vertex_uv"],
        vertex_tangent=arrays["vertex_tangent"],
        indices=arrays["indices"],
        groups=groups,
        part_positions=part_positions,
        frame=frame_matrix(up, front),
        size=float(np.linalg.norm(hi - lo)),
    )


def _split(rest: np.ndarray, uvs: np.ndarray, cv: np.ndarray, ct: np.ndarray) -> dict[str, np.ndarray]:
    """Render vertices, their triangles' indices, normals and tangents from the drawn corners (position and uv
    index of each)."""
    # one render vertex per distinct (position, uv) pair, in (position, uv) order: a 1-D key and a sort, ~10x
    # faster than np.unique(axis=0) on the pairs
    span = int(ct.max(initial=-1)) + 2
    keys = cv * span + (ct + 1)
    order = np.argsort(keys, kind="stable")
    ordered = keys[order]
    fresh = np.concatenate(([True], ordered[1:] != ordered[:-1])) if len(ordered) else np.zeros(0, bool)
    inverse = np.empty(len(keys), np.int64)
    inverse[order] = np.cumsum(fresh) - 1
    unique_keys = ordered[fresh]
    vertex_pos = unique_keys // span
    uv_index = unique_keys % span - 1
    vertex_uv = np.where(uv_index[:, None] >= 0, uvs[np.clip(uv_index, 0, None)], 0.0).astype(np.float32)
    normals = smooth_normals(rest, cv.reshape(-1, 3))
    indices = inverse.astype(np.uint32)
    tangents = vertex_tangents(rest[vertex_pos], vertex_uv, normals[vertex_pos], indices.reshape(-1, 3))
    return {"vertex_pos": vertex_pos, "vertex_uv": vertex_uv, "indices": indices, "normals": normals,
            "vertex_tangent": tangents}


def vertex_tangents(pos: np.ndarray, uv: np.ndarray, nrm: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """Per-vertex tangent frames from UV gradients (Lengyel's method), w = bitangent handedness."""
    p0, p1, p2 = (pos[tris[:, k]] for k in range(3))
    w0, w1, w2 = (uv[tris[:, k]].astype(np.float64) for k in range(3))
    e1, e2 = p1 - p0, p2 - p0
    d1, d2 = w1 - w0, w2 - w0
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    r = np.divide(1.0, det, out=np.zeros_like(det), where=np.abs(det) > 1e-20)[:, None]
    sdir = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) * r
    tdir = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) * r
    tan = np.zeros_like(pos)
    bit = np.zeros_like(pos)
    for k in range(3):
        for axis in range(3):
            tan[:, axis] += np.bincount(tris[:, k], weights=sdir[:, axis], minlength=len(pos))
            bit[:, axis] += np.bincount(tris[:, k], weights=tdir[:, axis], minlength=len(pos))
    tan = tan - nrm * np.sum(nrm * tan, axis=1, keepdims=True)
    fallback = np.cross(nrm, np.where(np.abs(nrm[:, 1:2]) < 0.9, [[0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0]]))
    tan = np.where(np.linalg.norm(tan, axis=1, keepdims=True) > 1e-12, tan, fallback)
    tan = normalize(tan)
    hand = np.where(np.sum(np.cross(nrm, tan) * bit, axis=1) < 0.0, -1.0, 1.0)
    return np.concatenate([tan, hand[:, None]], axis=1).astype(np.float32)


def nearest(points: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """(K,) index of the point (N, 3) nearest each target (K, 3), by exact squared distance, first on a tie.
    One target at a time: 68 targets among 22k points take ~17 ms, where scipy's KD-tree cost every process
    that snaps a few points (a dataset's main process and each worker) ~0.2-0.3 s of imports (scipy.spatial)."""
    points = np.asarray(points, dtype=np.float64)
    out = np.empty(len(targets), dtype=np.intp)
    for k, target in enumerate(np.asarray(targets, dtype=np.float64)):
        d = points - target
        out[k] = int(np.argmin(np.einsum("ij,ij->i", d, d)))
    return out
