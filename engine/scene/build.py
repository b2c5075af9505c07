"""Building a validated scene: load the OBJ, build the render mesh and every deformer's basis."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from engine.core.cache import cache_beside
from engine.core.errors import SceneError, SceneErrors, did_you_mean
from engine.deform.basis import Basis, follow
from engine.deform.muscle import keep_half_space
from engine.deform.registry import ZONES, BuildContext
from engine.deform.spread import spread_cached
from engine.geometry.mesh import MeshData, build_mesh
from engine.geometry.objfile import ObjData, merge_obj, read_obj
from engine.scene.basis_cache import build_all
from engine.scene.spec import DeformerSpec, SceneSpec, is_file, load_scene_spec


@dataclass
class Scene:
    spec: SceneSpec
    obj: ObjData
    mesh: MeshData
    bases: list[Basis]
    warnings: list[str]
    context: BuildContext  # what the bases were built with; selection rebuilds with the same one


def _check_parts(spec: SceneSpec, obj: ObjData, names: list[str], key: str) -> None:
    for name in names:
        if name not in obj.parts:
            files = " + ".join(p.name for p in [obj.path, *spec.extra_paths])
            raise SceneError(
                f"'{key}' names object '{name}', but {files} {'have' if spec.extra_paths else 'has'}: "
                f"{', '.join(obj.parts)}"
                f"{did_you_mean(name, obj.parts)}",
                spec.path, spec.lines.get(f"mesh.{key}", spec.lines["mesh"]),
            )


def zone_object_names(spec: SceneSpec) -> set[str]:
    return {d.params["object"] for d in spec.deformers if d.kind.section is ZONES and d.params.get("object")}


def build_scene(spec: SceneSpec, obj: ObjData | None = None) -> Scene:
    """Load the OBJ, build the render mesh and every deformer's basis."""
    if obj is None:
        if not is_file(spec.obj_path):
            problem = "is a folder, not a file" if is_file(spec.obj_path, folder=True) else "not found"
            raise SceneError(f"OBJ file '{spec.obj_path}' {problem}", spec.path, spec.lines.get("mesh.obj"))
        obj = read_obj(spec.obj_path, cache_beside(spec.path))  # the parse kept beside the scene (issue 16)
        for extra in spec.extra_paths:
            obj = merge_obj(obj, read_obj(extra, cache_beside(spec.path)))
    zone_parts = zone_object_names(spec)
    draw = spec.draw if spec.draw is not None else [p for p in obj.parts if p not in zone_parts]
    _check_parts(spec, obj, draw, "draw")
    if not any(obj.parts[name].materials for name in draw):  # build_mesh needs at least one triangle
        raise SceneError(f"nothing to draw: the objects drawn ({', '.join(draw) or 'none'}) have no faces",
                         spec.path, spec.lines.get("mesh.draw", spec.lines["mesh"]))
    select = spec.select if spec.select is not None else draw
    _check_parts(spec, obj, select, "select")
    obj = _with_materials(spec, obj)
    mesh = build_mesh(obj, draw, spec.up, spec.front, cache_beside(spec.path))
    if not mesh.size > 0.0:  # the camera distance and every tolerance are multiples of the size
        raise SceneError("the drawn mesh has no extent: all its vertices are at the same point", obj.path)
    if spec.camera.target is not None:  # checked here so 'mimika check' reports it, not only the editor
        spec.camera.target.resolve(spec.landmarks, str(spec.path))
    zone_objects = {name: obj.positions[list(dict.fromkeys(part.corners_v))]
                    for name, part in obj.parts.items() if name in zone_parts}
    _check_parts(spec, obj, spec.follow, "follow")
    welded = coincident(mesh, [n for n in spec.follow if n not in select], select)
    warnings = list(obj.warnings)
    for name in spec.follow:
        if name in select or not welded_count(mesh, welded, name):
            where = f"{spec.path}:{spec.lines.get('mesh.follow', spec.lines['mesh'])}"
            warnings.append(f"{where}: 'follow' names '{name}', but " + (
                "it is selectable itself (mesh.select): it moves as the skin does already" if name in select else
                "none of its vertices lies on a vertex of the selectable objects: nothing of it is welded"))
    ctx = BuildContext(mesh, spec.landmarks, str(spec.path), select, zone_objects, welded=welded)
    bases = build_all(spec.deformers, ctx, _build_bases)  # through the scene's cache (issue 16)
    return Scene(spec, obj, mesh, bases, warnings, ctx)


def _build_bases(specs: list[DeformerSpec], ctx: BuildContext) -> list[Basis]:
    bases, errors = [], []
    for d in specs:  # every deformer is tried, so all that fail are reported at once, in file order
        try:
            bases.append(build_deformer(d, ctx))
        except SceneError as exc:
            errors.append(exc)
    if errors:
        raise SceneErrors.of(errors, str(ctx.file))
    return bases


def _with_materials(spec: SceneSpec, obj: ObjData) -> ObjData:
    """The OBJ with the scene's ``mesh.materials`` overrides applied (the file's own data is not changed)."""
    if not spec.materials:
        return obj
    materials = dict(obj.materials)
    for name, values in spec.materials.items():
        if name not in materials:
            known = sorted(materials)
            raise SceneError(f"'materials' names '{name}', but the OBJ's materials are: {', '.join(known) or 'none'}"
                             f"{did_you_mean(name, known)}", spec.path, values["__line__"])
        changes = {k: (tuple(v) if k == "diffuse" else v.path if k == "diffuse_map" else v)
                   for k, v in values.items() if not k.startswith("__") and v is not None}
        materials[name] = replace(materials[name], **changes)
    return replace(obj, materials=materials)


def build_deformer(spec: DeformerSpec, ctx: BuildContext) -> Basis:
    parts = ctx.mesh.part_positions
    for name in spec.params.get("objects") or []:  # before the kernel, which would fail on a KeyError
        if name not in parts:
            raise ctx.fail(f"'objects' names '{name}', but the OBJ has: {', '.join(parts)}{did_you_mean(name, parts)}",
                           spec.params.get("__lines__", {}).get("objects", spec.line))
    basis = spec.kind.build(spec.params, ctx)
    if spec.spread > 0.0:
        graph = ctx.surface(spec.params.get("objects"))
        basis = spread_cached(basis, graph, spec.spread, cache_beside(ctx.file))
    if spec.params.get("half_space") is not None:
        basis = keep_half_space(basis, ctx, spec.params["half_space"])
    if basis.delta is not None and not np.all(np.isfinite(basis.delta)):
        raise ctx.fail(f"'{spec.name}' produced non-finite displacements; check its geometry", spec.line)
    return follow(basis, *ctx.welded)


def welded_count(mesh: MeshData, welded: tuple[np.ndarray, np.ndarray], name: str) -> int:
    """How many of object ``name``'s positions ``welded`` (``coincident``'s followers and leaders) moves with
    the skin."""
    return int(np.isin(mesh.part_positions[name], welded[0]).sum())


def coincident(mesh: MeshData, followers: list[str], leaders: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """The positions of the ``followers`` objects that lie on one of the ``leaders`` objects' (within a
    millionth of the mesh size: an OBJ writes a copied vertex as the same text), and that position of each."""
    mine = np.setdiff1d(mesh.positions_of(followers), mesh.positions_of(leaders)) if followers else []
    if len(mine) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    theirs = mesh.positions_of(leaders)
    # the same point is the same grid cell (no KD-tree: importing scipy.spatial costs every scene ~0.3 s)
    cells = np.round(mesh.rest[np.concatenate([theirs, mine])] / (1e-6 * mesh.size)).astype(np.int64)
    _, cell = np.unique(cells, axis=0, return_inverse=True)
    cell = cell.ravel()
    first = np.full(cell.max() + 1, -1, dtype=np.int64)
    first[cell[:len(theirs)][::-1]] = np.arange(len(theirs))[::-1]  # a leader in each cell, the first
    at = first[cell[len(theirs):]]
    on = at >= 0
    return np.asarray(mine, np.int64)[on], np.asarray(theirs, np.int64)[at[on]]


def load_scene(path: Path | str, reserved_keys: dict[str, str] | None = None) -> Scene:
    return build_scene(load_scene_spec(path, reserved_keys))
