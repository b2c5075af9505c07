"""ECS components and resources. Components are plain dataclasses stored in the esper world."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from engine.basis import Basis
from engine.camera import OrbitCamera
from engine.deformers import BuildContext
from engine.influence import Influence
from engine.mesh import MeshData
from engine.scene import DeformerSpec, Scene


@dataclass
class Mesh:
    data: MeshData


@dataclass
class DeformZone:
    """A thesis zone: a flat shape selecting vertices, with its deformer. ``slot`` is its uniform index."""

    spec: DeformerSpec
    slot: int
    basis: Basis | None = None
    dirty: bool = True


@dataclass
class Muscle:
    """A muscle deformer (linear, sphincter, sheet, rotation…). Same machinery as zones, other kernels."""

    spec: DeformerSpec
    slot: int
    basis: Basis | None = None
    dirty: bool = True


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


@dataclass
class Viewport:
    width: int
    height: int
