"""Ambient occlusion per position, baked once from the rest surface: how much of the sky above each point its own
mesh hides. The renderer dims the light that comes from everywhere (ambient, fill, rim) by it, so a cavity —
the inside of a mouth that has no separate interior, a nostril, the fold above an eyelid, behind an ear — is
dark where the shading alone lights it like the cheek (engine/gl/renderer.py; the key light has its shadow map).

The sky is ``DIRECTIONS`` directions spread evenly over the sphere; from each, the mesh's depth is rasterised as
the shadow map is (engine.geometry.shadow, with its polygon offset, both faces), and a point sees that direction
where nothing in the map lies nearer to it than itself. Its occlusion is the cosine-weighted share of the
directions above its tangent plane it does not see, on whichever side of the surface sees more (a mesh's normals
may face inward). A point is looked up a little off the surface (``LIFT`` map texels along its normal, to that
side), so a curved surface does not hide itself.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from engine.core.cache import cached, key_of, source_digest
from engine.geometry import shadow
from engine.geometry.mesh import MeshData
from engine.geometry.shadow import CASTER_CELL, casters, depth_map, light_matrix, lit

DIRECTIONS = 64  # enough that a mouth, a nostril and an ear read; each costs one depth map (~10 ms per 10k triangles)
SIZE = 256  # depth-map side: a texel is 1/256 of the drawn mesh's bounding-box diagonal (1.6 mm on a 41 cm one)
LIFT = 1.5  # map texels a point is moved along its normal before the lookup
BIAS = 2.0  # map texels of depth a surface may lie behind the map and still count as seen
# The occluders are the mesh clustered as the shadow casters are (engine.geometry.shadow.casters, CASTER_CELL of
# the bounding box's diagonal): of the bundled head's 68k triangles 29k, 2.1 s instead of 3.3, occlusion within
# 0.11 of the full mesh's at the 99th percentile (0.006 on average). Its skin alone, as the renderer bakes it
# (mesh_occlusion): 1.4 s; ICT-FaceKit's 1.0 s, MakeHuman's 0.5 s, once per mesh.


def sphere_directions(count: int) -> np.ndarray:
    """(count, 3) unit vectors spread evenly over the sphere (a Fibonacci lattice)."""
    i = np.arange(count, dtype=np.float64) + 0.5
    z = 1.0 - 2.0 * i / count
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    phi = i * np.pi * (3.0 - np.sqrt(5.0))
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


def ambient_occlusion(positions: np.ndarray, triangles: np.ndarray, normals: np.ndarray, points: np.ndarray,
                      count: int = DIRECTIONS, size: int = SIZE) -> np.ndarray:
    """Per index in ``points`` (positions) the share of its cosine-weighted sky that the triangles hide, 0-1.
    ``normals`` are unit normals per position (a zero normal is treated as fully open)."""
    positions = np.asarray(positions, dtype=np.float64)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    points = np.asarray(points, dtype=np.int64)
    if len(points) == 0 or len(triangles) == 0:
        return np.zeros(len(points))
    drawn = positions[np.unique(triangles)]
    lo, hi = drawn.min(axis=0), drawn.max(axis=0)
    radius = max(0.5 * float(np.linalg.norm(hi - lo)), 1e-12)
    occluders = casters(positions, triangles, CASTER_CELL * 2.0 * radius)
    texel = 2.0 * radius / size
    p, n = positions[points], np.asarray(normals, dtype=np.float64)[points]
    # both sides of the surface: a mesh's winding (and so its normals) may face into the head, as ICT-FaceKit's
    # back of the head does; the side that sees more of the sky is the outside
    seen = np.zeros((2, len(points)))
    total = np.zeros((2, len(points)))
    for d in sphere_directions(count):
        matrix = light_matrix(d, lo, hi)
        depth = depth_map(positions, occluders, matrix, size, cull=False)
        for side, sign in enumerate((1.0, -1.0)):
            weight = sign * (n @ d)
            up = weight > 0.0
            # (a texel of depth is 1/size of the map's range)
            visible = lit(p[up] + (sign * LIFT * texel) * n[up], depth, matrix, BIAS / size)
            seen[side, up] += weight[up] * visible
            total[side, up] += weight[up]
    with np.errstate(invalid="ignore", divide="ignore"):
        open_share = np.where(total > 0.0, seen / np.maximum(total, 1e-30), 1.0)
    return 1.0 - open_share.max(axis=0)


def mesh_occlusion(rest: np.ndarray, triangles: np.ndarray, normals: np.ndarray, receivers: np.ndarray,
                   cache: Path | None = None) -> np.ndarray:
    """Per position: ``ambient_occlusion`` of the ``receivers`` (position indices) under their own triangles, 0
    for the other positions; through the ``cache`` folder (engine.core.cache; seconds on a 30k-position head).
    The receivers are the skin, and it shades itself only: eyeballs, teeth and lashes turn and slide over it
    (gaze, jaw, lids), so what they hide at rest is not what they hide once they moved."""
    receivers = np.unique(np.asarray(receivers, dtype=np.int64))

    def compute() -> dict[str, np.ndarray]:
        out = np.zeros(len(rest), dtype=np.float32)
        own = np.asarray(triangles)[np.isin(triangles, receivers).all(axis=1)]
        out[receivers] = ambient_occlusion(rest, own, normals, receivers)
        return {"occlusion": out}

    code = [source_digest(__file__), source_digest(shadow.__file__)]
    if cache is None or None in code:
        return compute()["occlusion"]
    key = key_of(b"occlusion-2", *[c.encode() for c in code if c], np.asarray(rest), np.asarray(triangles),
                 np.asarray(normals), receivers)
    found = cached(cache, key, compute)["occlusion"]
    return found if found.shape == (len(rest),) else compute()["occlusion"]


def with_material_occlusion(occlusion: np.ndarray, mesh: MeshData) -> np.ndarray:
    """``occlusion`` per position with the positions of each material that gives its own (a scene's
    ``mesh.materials: {NAME: {occlusion: …}}``) set to it: teeth, a tongue or a mouth sack move inside the face, so
    what hides their rest surface is not what hides it once the mouth opens, and unbaked they would see the whole
    sky (lit by the ambient, fill and rim light like the cheek)."""
    fixed = [g for g in mesh.groups if g.material.occlusion is not None]
    if not fixed:
        return occlusion
    out = np.array(occlusion, dtype=np.float32)
    for group in fixed:
        out[mesh.vertex_pos[mesh.indices[group.first:group.first + group.count]]] = group.material.occlusion
    return out


__all__ = ["DIRECTIONS", "SIZE", "sphere_directions", "ambient_occlusion", "mesh_occlusion",
           "with_material_occlusion"]
