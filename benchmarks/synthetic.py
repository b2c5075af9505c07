"""Synthetic heads of a chosen vertex count, and synthetic muscles, for benchmarks that must show growth.

Heads: the bundled head, midpoint-subdivided until it has at least the target count, then cropped to the
target count of positions nearest a point in front of the face (so every size is a face, not a random
patch). Muscles: Waters-like linear pulls, each moving a fixed fraction of the vertices (the figure quoted for
Blender's shape keys used ~3 %: 5k of 164k), with a cosine falloff; ADD bases, as the muscle kinds produce.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np

from engine.core.numeric import normalize
from engine.deform.basis import ADD, Basis
from engine.deform.influence import Influence, pack
from engine.geometry.mesh import DrawGroup, MeshData, face_normal_sums, frame_matrix
from engine.geometry.objfile import Material

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SCENE = ROOT / "data" / "default.yaml"
COVERAGE = 0.03  # fraction of the vertices each synthetic muscle moves


@cache
def default_scene():
    from engine.scene.build import load_scene

    return load_scene(DEFAULT_SCENE)


def _subdivide(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One midpoint subdivision (each triangle into four), sharing edge midpoints."""
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    mid = 0.5 * (vertices[unique[:, 0]] + vertices[unique[:, 1]])
    m = inverse.reshape(3, -1).T + len(vertices)  # midpoints of edges (01, 12, 20) per face
    a, b, c = faces[:, 0], faces[:, 1], faces[:, 2]
    new = np.concatenate([np.stack([a, m[:, 0], m[:, 2]], 1), np.stack([m[:, 0], b, m[:, 1]], 1),
                          np.stack([m[:, 2], m[:, 1], c], 1), m])
    return np.concatenate([vertices, mid]), new


@cache
def _level(level: int) -> tuple[np.ndarray, np.ndarray]:
    if level == 0:
        mesh = default_scene().mesh
        used = np.unique(mesh.triangles)
        remap = np.full(len(mesh.rest), -1)
        remap[used] = np.arange(len(used))
        return mesh.rest[used].copy(), remap[mesh.triangles]
    return _subdivide(*_level(level - 1))


def _crop(vertices: np.ndarray, faces: np.ndarray, target: int) -> tuple[np.ndarray, np.ndarray]:
    """Keep about ``target`` positions nearest a point in front of the face, and the triangles among them."""
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    eye = np.array([0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), hi[2] + 0.5 * (hi[2] - lo[2])])
    dist = np.linalg.norm(vertices - eye, axis=1)
    if target >= len(vertices):
        keep = np.ones(len(vertices), dtype=bool)
    else:
        keep = dist <= np.partition(dist, target - 1)[target - 1]
    faces = faces[keep[faces].all(axis=1)]
    used = np.unique(faces)
    remap = np.full(len(vertices), -1)
    remap[used] = np.arange(len(used))
    return vertices[used], remap[faces]


@cache
def head(target: int) -> MeshData:
    """A MeshData of about ``target`` positions (one draw group, no UV seams: render vertex = position)."""
    level = 0
    while len(_level(level)[0]) < target:
        level += 1
    rest, tris = _crop(*_level(level), target)
    tris = tris.astype(np.int64)
    normals = normalize(face_normal_sums(rest, tris))
    count = len(rest)
    tangent = np.zeros((count, 4), np.float32)
    tangent[:, 0] = 1.0
    tangent[:, 3] = 1.0
    lo, hi = rest.min(axis=0), rest.max(axis=0)
    return MeshData(
        rest=rest, normals=normals, triangles=tris, vertex_pos=np.arange(count), vertex_uv=np.zeros((count, 2),
                                                                                                    np.float32),
        vertex_tangent=tangent, indices=tris.ravel().astype(np.uint32),
        groups=[DrawGroup("skin", Material("skin", diffuse=(0.8, 0.7, 0.65)), 0, tris.size)],
        part_positions={"skin": np.arange(count)}, frame=frame_matrix("+y", "+z"),
        size=float(np.linalg.norm(hi - lo)),
    )


def muscles(mesh: MeshData, count: int, seed: int = 0, coverage: float = COVERAGE) -> list[Basis]:
    """``count`` linear pulls centred on random vertices, each moving ``coverage`` of the positions."""
    rng = np.random.default_rng(seed)
    rest = mesh.rest
    k = max(int(coverage * len(rest)), 4)
    out = []
    for centre in rng.choice(len(rest), size=count, replace=False):
        dist = np.linalg.norm(rest - rest[centre], axis=1)
        radius = np.partition(dist, k)[k]
        index = np.nonzero(dist < radius)[0]
        fall = 0.5 * (1.0 + np.cos(np.pi * dist[index] / radius))
        attachment = rest[centre] + 2.0 * radius * normalize(rng.normal(size=3)[None])[0]
        pull = normalize(attachment - rest[index])
        out.append(Basis.linear(index, 0.2 * radius * fall[:, None] * pull, ADD))
    return out


def influence(mesh: MeshData, bases: list[Basis]) -> Influence:
    return pack(list(bases), mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))


def sizes(quick: bool) -> list[int]:
    return [10_000] if quick else [10_000, 100_000, 1_000_000]


def muscle_counts(quick: bool) -> list[int]:
    return [8, 32] if quick else [8, 32, 64]


@cache
def rig(size: int, count: int) -> tuple[MeshData, list[Basis], Influence]:
    """The head of ``size`` with ``count`` muscles and their packed influence, built once per run."""
    mesh = head(size)
    bases = muscles(mesh, count)
    return mesh, bases, influence(mesh, bases)
