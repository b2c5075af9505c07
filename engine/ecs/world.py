"""Turning a built scene into entities, and looking them up by name: the small API plugins use."""

from __future__ import annotations

from collections.abc import Mapping

import esper
import numpy as np

from engine.core.errors import MimikaError, did_you_mean
from engine.deform.basis import Basis
from engine.ecs.app import App
from engine.ecs.components import (
    DEFORMER_COMPONENTS,
    Camera,
    Contraction,
    Deformer,
    DeformState,
    Input,
    KeyEvents,
    KeyState,
    Mesh,
    RenderSettings,
    SceneState,
    component_for,
)
from engine.face.facs import Facs, Fail
from engine.geometry.camera import OrbitCamera, front_target
from engine.scene.build import Scene
from engine.scene.spec import DeformerSpec


def populate(app: App, scene: Scene) -> None:
    app.activate()
    mesh = scene.mesh
    spec = scene.spec
    app.insert(SceneState(scene, scene.context))
    app.insert(KeyState())
    app.insert(KeyEvents())
    app.insert(DeformState())
    app.insert(RenderSettings())
    esper.create_entity(Mesh(mesh))
    for slot, (d, basis) in enumerate(zip(spec.deformers, scene.bases, strict=True)):
        add_deformer(d, slot, basis)
    cam = spec.camera
    drawn = mesh.positions_of([g.part for g in mesh.groups])
    target = (np.asarray(cam.target.resolve(spec.landmarks, str(spec.path))) if cam.target is not None
              else front_target(mesh.rest[drawn], mesh.frame, mesh.size))
    esper.create_entity(Camera(OrbitCamera(mesh.frame, target, mesh.size, cam.yaw, cam.pitch, cam.distance,
                                           cam.fov)))


def add_deformer(spec: DeformerSpec, slot: int, basis: Basis | None) -> int:
    """A deformer entity: its section's component, Input from its keys, Contraction at its initial value."""
    return esper.create_entity(component_for(spec)(spec, slot, basis, dirty=False),
                               Input(spec.increase, spec.decrease, spec.rate), Contraction(spec.value, *spec.range))


def deformer_entities() -> list[tuple[int, Deformer]]:
    """(entity, component) of every zone and muscle, in uniform-slot order: the one "all deformers" query."""
    found = [(e, c) for kind in DEFORMER_COMPONENTS for e, c in esper.get_component(kind)]
    return sorted(found, key=lambda item: item[1].slot)


def deformers() -> list[Deformer]:
    """Every zone and muscle component, in uniform-slot order."""
    return [c for _, c in deformer_entities()]


def contraction(name: str) -> Contraction | None:
    for entity, d in deformer_entities():
        if d.spec.name == name:
            return esper.component_for_entity(entity, Contraction)
    return None


def names() -> list[str]:
    return [d.spec.name for d in deformers()]


def set_contraction(name: str, value: float, where: str = "") -> None:
    """Set (clamped to its range); an unknown name is a MimikaError reported at ``where`` (the caller's option
    or file)."""
    con = contraction(name)
    if con is None:
        raise MimikaError(f"the scene has no zone or muscle named '{name}'{did_you_mean(name, names())}; "
                          f"it has: {', '.join(names())}", where)
    con.set(value)


def set_contractions(values: Mapping[str, float], where: str = "") -> None:
    """``set_contraction`` for each name, with one query of the deformers for all of them."""
    found = {d.spec.name: entity for entity, d in deformer_entities()}
    for name, value in values.items():
        if name not in found:
            set_contraction(name, value, where)  # raises, naming what there is
        esper.component_for_entity(found[name], Contraction).set(value)


def reset() -> None:
    """Back to the rest pose exactly: deformation is always from rest, so zero contraction is the rest mesh."""
    for _, c in esper.get_component(Contraction):
        c.set(0.0)


def apply_face(facs: Facs, terms: Mapping[str, float], fail: Fail | None = None, reset_first: bool = True) -> dict:
    """Set the contractions to the face ``terms`` describe (from neutral unless ``reset_first`` is False);
    values are clamped to each deformer's range. Returns the resolved contractions."""
    values = facs.resolve(terms, fail)
    if reset_first:
        reset()
    for name, value in values.items():
        set_contraction(name, value)
    return values


def camera() -> OrbitCamera:
    return next(iter(esper.get_component(Camera)))[1].orbit
