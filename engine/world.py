"""Turning a built scene into entities, and looking them up by name."""

from __future__ import annotations

import esper
import numpy as np

from engine.camera import OrbitCamera
from engine.components import (
    Camera,
    Contraction,
    DeformState,
    DeformZone,
    Input,
    KeyEvents,
    KeyState,
    Mesh,
    Muscle,
    RenderSettings,
    SceneState,
)
from engine.ecs import App
from engine.errors import UsageError, did_you_mean
from engine.scene import Scene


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
        kind = DeformZone if d.section == "zones" else Muscle
        esper.create_entity(
            kind(d, slot, basis, dirty=False),
            Input(d.increase, d.decrease, d.rate),
            Contraction(d.value, *d.range),
        )
    cam = spec.camera
    drawn = mesh.positions_of([g.part for g in mesh.groups])
    target = (np.asarray(cam.target.resolve(spec.landmarks, str(spec.path))) if cam.target is not None
              else 0.5 * (mesh.rest[drawn].min(axis=0) + mesh.rest[drawn].max(axis=0)))
    esper.create_entity(Camera(OrbitCamera(mesh.frame, target, mesh.size, cam.yaw, cam.pitch, cam.distance,
                                           cam.fov)))


def contraction(name: str) -> Contraction | None:
    for _, (z, c) in esper.get_components(DeformZone, Contraction):
        if z.spec.name == name:
            return c
    for _, (m, c) in esper.get_components(Muscle, Contraction):
        if m.spec.name == name:
            return c
    return None


def names() -> list[str]:
    out = [(z.slot, z.spec.name) for _, z in esper.get_component(DeformZone)]
    out += [(m.slot, m.spec.name) for _, m in esper.get_component(Muscle)]
    return [n for _, n in sorted(out)]


def set_contraction(name: str, value: float, option: str = "--set") -> None:
    con = contraction(name)
    if con is None:
        raise UsageError(f"the scene has no zone or muscle named '{name}'{did_you_mean(name, names())}; "
                         f"it has: {', '.join(names())}", option)
    con.set(value)


def reset() -> None:
    """Back to the rest pose exactly: deformation is always from rest, so zero contraction is the rest mesh."""
    for _, c in esper.get_component(Contraction):
        c.set(0.0)


def camera() -> OrbitCamera:
    return next(iter(esper.get_component(Camera)))[1].orbit
