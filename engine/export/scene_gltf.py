"""A mimika scene as binary glTF: rest mesh, one node per drawn OBJ object, morph targets, weight sets, animation.

Layout (docs/export.md):
- root node ``mimika``: maps the scene's (right, up, front) axes onto glTF's (+X, +Y, +Z) and its units to metres;
- one child node + mesh per drawn object (``skin``, ``eye_L`` …; one primitive per material), its origin at the
  object's bounding-box centre so an eye can be turned about itself;
- each mesh has the targets (engine/export/morph.py) that move any of its vertices, named in
  ``mesh.extras.targetNames`` (the convention Blender and three.js read);
- ``scenes[0].extras.mimika``: deformers → targets, and expressions / action units as named weight sets
  ``{target: weight}`` already passed through the weight rules;
- optional ``animations[0]``: a timeline (engine/animation.py) sampled at its fps as morph-weight channels.
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from engine.export.gltf import ELEMENT_ARRAY_BUFFER, UNSIGNED_INT, GltfWriter
from engine.export.morph import Target, build_targets, scene_influence, target_weights
from engine.face.animation import Timeline
from engine.geometry.objfile import Material
from engine.scene.build import Scene
from engine.scene.spec import UNIT_METRES, SceneSpec


def contractions_for(spec: SceneSpec, values: Mapping[str, float]) -> np.ndarray:
    """Contraction vector (deformer order) from name → value, clamped to each range like the editor does."""
    out = np.zeros(len(spec.deformers))
    for i, d in enumerate(spec.deformers):
        out[i] = min(d.range[1], max(d.range[0], float(values.get(d.name, 0.0))))
    return out


def weight_sets(scene: Scene, targets: list[Target]) -> dict[str, dict[str, dict[str, float]]]:
    """Expressions and action units (each side too) at intensity 1, as target weights."""
    facs = scene.spec.facs
    terms: dict[str, dict[str, float]] = {"expressions": {}, "action_units": {}}
    for name in facs.expressions:
        terms["expressions"][name] = facs.resolve({f"expression {name}": 1.0})
    for term in facs.au_terms():
        terms["action_units"][term] = facs.resolve({term: 1.0})
    out: dict[str, dict[str, dict[str, float]]] = {}
    for section, items in terms.items():
        out[section] = {}
        for name, values in items.items():
            w = target_weights(targets, contractions_for(scene.spec, values))
            out[section][name] = {t.name: round(float(x), 6) for t, x in zip(targets, w, strict=True) if x != 0.0}
    return out


def _image(writer: GltfWriter, path: Path, cache: dict[Path, int]) -> int:
    if path not in cache:
        data = path.read_bytes()
        mime = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg"}.get(path.suffix.lower())
        if mime is None:  # glTF core allows PNG and JPEG only
            buf = io.BytesIO()
            Image.open(path).save(buf, format="PNG")
            data, mime = buf.getvalue(), "image/png"
        image = writer.image(data, mime, path.stem)
        cache[path] = writer.add("textures", {"source": image, "sampler": 0})
    return cache[path]


def _material(writer: GltfWriter, mat: Material, textures: dict[Path, int]) -> int:
    # Blinn-Phong shininess → GGX roughness (the usual α = sqrt(2 / (n + 2))).
    pbr: dict[str, Any] = {"baseColorFactor": [*mat.diffuse, mat.opacity], "metallicFactor": 0.0,
                           "roughnessFactor": round(math.sqrt(2.0 / (mat.shininess + 2.0)), 4)}
    out: dict[str, Any] = {"name": mat.name, "pbrMetallicRoughness": pbr, "doubleSided": True}
    if mat.diffuse_map is not None and mat.diffuse_map.is_file():
        pbr["baseColorTexture"] = {"index": _image(writer, mat.diffuse_map, textures)}
    if mat.normal_map is not None and mat.normal_map.is_file():
        out["normalTexture"] = {"index": _image(writer, mat.normal_map, textures)}
    if mat.opacity < 1.0:
        out["alphaMode"] = "BLEND"
    return writer.add("materials", out)


def root_matrix(scene: Scene) -> list[float]:
    """Column-major 4x4: scene axes (right, up, front) → glTF (+X, +Y, +Z), units → metres."""
    m = np.eye(4)
    m[:3, :3] = UNIT_METRES.get(scene.spec.units, 1.0) * scene.mesh.frame
    return [float(v) for v in m.T.ravel()]


def export_glb(scene: Scene, timeline: Timeline | None = None, initial: Mapping[str, float] | None = None) -> bytes:
    """The whole scene as GLB bytes. ``initial``: deformer contractions for the meshes' default weights."""
    mesh = scene.mesh
    names = [d.name for d in scene.spec.deformers]
    influence = scene_influence(scene)
    targets = build_targets(influence, mesh.rest, mesh.normals, names)
    start = contractions_for(scene.spec, initial if initial is not None else
                             {d.name: d.value for d in scene.spec.deformers})
    start_w = target_weights(targets, start)
    # Per target, its deltas over all welded positions: primitives then just index by their vertices.
    full_pos = np.zeros((len(targets), len(mesh.rest), 3), dtype=np.float32)
    full_nrm = np.zeros_like(full_pos)
    for t, target in enumerate(targets):
        full_pos[t, target.position] = target.dpos
        full_nrm[t, target.position] = target.dnrm

    w = GltfWriter()
    w.add("samplers", {"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497})
    textures: dict[Path, int] = {}
    materials: dict[str, int] = {}
    children: list[int] = []
    node_targets: dict[int, list[int]] = {}
    parts = list(dict.fromkeys(g.part for g in mesh.groups))
    for part in parts:
        groups = [g for g in mesh.groups if g.part == part]
        verts = [np.unique(mesh.indices[g.first:g.first + g.count]) for g in groups]
        part_pos = np.unique(mesh.vertex_pos[np.concatenate(verts)])
        lo, hi = mesh.rest[part_pos].min(axis=0), mesh.rest[part_pos].max(axis=0)
        origin = 0.5 * (lo + hi)
        moved = [t for t in range(len(targets))
                 if np.any(full_pos[t, part_pos]) or np.any(full_nrm[t, part_pos])]
        primitives = []
        for g, vs in zip(groups, verts, strict=True):
            local = np.searchsorted(vs, mesh.indices[g.first:g.first + g.count])
            p = mesh.vertex_pos[vs]
            uv = mesh.vertex_uv[vs].astype(np.float64) * [1.0, -1.0] + [0.0, 1.0]  # OBJ v up, glTF v down
            attributes = {
                "POSITION": w.accessor(mesh.rest[p] - origin, minmax=True),
                "NORMAL": w.accessor(mesh.normals[p]),
                "TEXCOORD_0": w.accessor(uv),
            }
            if g.material.normal_map is not None and g.material.normal_map.is_file():
                attributes["TANGENT"] = w.accessor(mesh.vertex_tangent[vs])
            if g.material.name not in materials:
                materials[g.material.name] = _material(w, g.material, textures)
            prim: dict[str, Any] = {
                "attributes": attributes, "mode": 4, "material": materials[g.material.name],
                "indices": w.accessor(local.astype(np.uint32), ELEMENT_ARRAY_BUFFER, component=UNSIGNED_INT),
            }
            if moved:
                prim["targets"] = [{"POSITION": w.delta_accessor(full_pos[t, p], minmax=True),
                                    "NORMAL": w.delta_accessor(full_nrm[t, p])} for t in moved]
            primitives.append(prim)
        gmesh: dict[str, Any] = {"name": part, "primitives": primitives}
        if moved:
            gmesh["weights"] = [float(start_w[t]) for t in moved]
            gmesh["extras"] = {"targetNames": [targets[t].name for t in moved]}
        node = w.add("nodes", {"name": part, "mesh": w.add("meshes", gmesh),
                               "translation": [float(v) for v in origin]})
        children.append(node)
        if moved:
            node_targets[node] = moved
    root = w.add("nodes", {"name": "mimika", "children": children, "matrix": root_matrix(scene)})
    extras = {"mimika": {
        "units": scene.spec.units,
        "deformers": [{"name": d.name, "section": d.kind.section.name, "type": d.type, "range": list(d.range),
                       "targets": [t.name for t in targets if t.deformer == i]}
                      for i, d in enumerate(scene.spec.deformers)],
        "targets": [{"name": t.name, "deformer": names[t.deformer], "rule": t.rule, "angle": t.angle,
                     "share": [names[j] for j in t.share]} for t in targets],
        **weight_sets(scene, targets),
    }}
    w.doc["scenes"] = [{"name": scene.spec.path.stem, "nodes": [root], "extras": extras}]
    w.doc["scene"] = 0
    if timeline is not None and node_targets:
        _animation(w, scene, timeline, targets, node_targets)
    return w.glb()


def _animation(w: GltfWriter, scene: Scene, timeline: Timeline, targets: list[Target],
               node_targets: dict[int, list[int]]) -> None:
    times, rows = [], []
    for _, t, values in timeline.frames():
        times.append(t)
        rows.append(target_weights(targets, contractions_for(scene.spec, values)))
    weights = np.array(rows)
    time_acc = w.accessor(np.array(times), target=None, minmax=True)
    samplers, channels = [], []
    for node, moved in node_targets.items():
        out = w.accessor(weights[:, moved].ravel(), target=None)
        samplers.append({"input": time_acc, "output": out, "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": "weights"}})
    name = timeline.path.stem if timeline.path is not None else "animation"
    w.add("animations", {"name": name, "samplers": samplers, "channels": channels})
