"""ECS components and resources. Components are plain dataclasses stored in the esper world."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from engine.deform.basis import Basis
from engine.deform.influence import Influence
from engine.deform.registry import MUSCLES, ZONES, BuildContext, Section
from engine.geometry.camera import OrbitCamera
from engine.geometry.mesh import MeshData
from engine.scene.build import Scene
from engine.scene.spec import DeformerSpec


@dataclass
class Mesh:
    data: MeshData


@dataclass
class Deformer:
    """The record every deformer entity carries: its spec, its uniform ``slot`` and its basis (rebuilt when
    ``dirty``). Entities hold one of the thin kinds below, chosen by the spec's section; query them all with
    ``engine.ecs.world.deformers``."""

    spec: DeformerSpec
    slot: int
    basis: Basis | None = None
    dirty: bool = True

    section: ClassVar[Section]


@dataclass
class DeformZone(Deformer):
    """A thesis zone: a flat shape selecting vertices (``zones:`` in the scene)."""

    section: ClassVar[Section] = ZONES


@dataclass
class Muscle(Deformer):
    """A muscle: linear, sheet, sphincter, rotation… (``muscles:`` in the scene)."""

    section: ClassVar[Section] = MUSCLES


DEFORMER_COMPONENTS: tuple[type[Deformer], ...] = (DeformZone, Muscle)


def component_for(spec: DeformerSpec) -> type[Deformer]:
    """The component class of a spec's section."""
    return next(c for c in DEFORMER_COMPONENTS if c.section is spec.kind.section)


@dataclass
class Input:
    increase: str | None
    decrease: str | None
    rate: float


@dataclass
class Contraction:
    value: float
    low: float
    high: float

    def set(self, value: float) -> None:
        self.value = min(self.high, max(self.low, float(value)))


@dataclass
class Camera:
    orbit: OrbitCamera


# -- resources (one per app) -----------------------------------------------------------------------------------

@dataclass
class KeyState:
    held: set[str] = field(default_factory=set)


@dataclass
class KeyEvents:
    """Keys pressed since the last frame (for plugins' own bindings); cleared after every frame."""

    pressed: list[str] = field(default_factory=list)


@dataclass
class SceneState:
    scene: Scene
    context: BuildContext


@dataclass
class DeformState:
    """What selection produced and what deformation sends: influence (per selection) and contractions."""

    influence: Influence | None = None
    version: int = 0
    contractions: np.ndarray = field(default_factory=lambda: np.zeros(0))


@dataclass
class RenderSettings:
    mode: str = "textured"  # textured | wireframe | clay
    show_zones: bool = False
    show_selection: bool = False  # draw the vertices selected by ``highlight``
    highlight: str | None = None  # the zone/muscle being edited (last key used, or last reloaded)
    background: tuple[float, float, float] = (0.16, 0.17, 0.19)
    shadows: bool = True  # the key light casts shadows (engine/gl/shadow.py)
    occlusion: bool = True  # ambient occlusion darkens cavities (engine/geometry/occlusion.py)


@dataclass
class Viewport:
    width: int
    height: int
