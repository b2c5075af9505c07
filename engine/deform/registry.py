"""The registry of deformer kinds a scene can name: everything a kind needs lives on its ``DeformerType``.

A kind belongs to one of two scene sections, ``zones`` (named by ``shape:``, the thesis' flat shapes) or
``muscles`` (named by ``type:``); the section gives the YAML key, the default range and the ECS component.
Built-in kinds are modules of ``engine.deform.kinds`` and ``engine.face.kinds``; installed packages add kinds
through the entry-point group ``mimika.deformers`` (docs/plugins.md). ``load_kinds`` imports both, once,
before a scene is validated, so ``check``, ``render``, ``edit``, ``export`` and hot reload all know them.
"""

from __future__ import annotations

import importlib
import pkgutil
import threading
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from engine.core import entrypoints
from engine.core.log import log
from engine.core.schema import Ctx, Field, PointRef
from engine.deform.basis import Basis
from engine.deform.spread import SurfaceGraph, surface_graph
from engine.geometry.mesh import MeshData

ENTRY_POINT_GROUP = "mimika.deformers"


@dataclass(frozen=True)
class Section:
    """A top-level scene list of deformers: its YAML key, the key naming an entry's kind, and defaults."""

    name: str  # "zones"
    key: str  # "shape"
    noun: str  # "zone", for messages
    default_range: tuple[float, float]
    doc: str


ZONES = Section("zones", "shape", "zone", (-1.0, 1.0), "flat deformation zones (thesis)")
MUSCLES = Section("muscles", "type", "muscle", (0.0, 1.0), "muscle deformers")
SECTIONS = (ZONES, MUSCLES)


@dataclass
class BuildContext(Ctx):
    """What a kernel may read: the rest mesh, landmarks, the scene frame, where to report errors."""

    mesh: MeshData
    landmarks: dict[str, Any]
    file: str
    default_objects: list[str]
    zone_objects: dict[str, np.ndarray] = field(default_factory=dict)  # flat OBJ objects used as zone corners
    # mesh.follow: positions that move as the selectable position they lie on does (followers, leaders)
    welded: tuple[np.ndarray, np.ndarray] = field(
        default_factory=lambda: (np.zeros(0, np.int64), np.zeros(0, np.int64)))
    _coords: dict[tuple[str, ...], tuple] = field(default_factory=dict, repr=False, compare=False)
    _graphs: dict[tuple[str, ...], tuple] = field(default_factory=dict, repr=False, compare=False)

    def point(self, ref: PointRef) -> np.ndarray:
        return np.asarray(ref.resolve(self.landmarks, self.file), dtype=np.float64)

    def scalar(self, name: str, line: int) -> float:
        value = self.landmarks.get(name)
        if not isinstance(value, int | float):
            raise self.fail(f"landmark '{name}' must be a number in the landmarks file", line)
        return float(value)

    def candidates(self, objects: list[str] | None) -> np.ndarray:
        return self.mesh.positions_of(objects or self.default_objects)

    def candidate_coords(self, objects: list[str] | None) -> tuple[np.ndarray, np.ndarray]:
        """Candidates and their rest positions in the scene frame, cached: every zone of a scene asks for the
        same ones, and at 1M positions the gather + frame change cost more than the zone test itself."""
        key = tuple(objects or self.default_objects)
        cached = self._coords.get(key)
        if cached is None or cached[2] is not self.mesh.rest:
            index = self.candidates(objects)
            cached = (index, self.to_frame(self.mesh.rest[index]), self.mesh.rest)
            self._coords[key] = cached
        return cached[0], cached[1]

    def surface(self, objects: list[str] | None) -> SurfaceGraph:
        """The surface graph of these objects (default: the selectable ones), built once per mesh."""
        key = tuple(objects or self.default_objects)
        cached = self._graphs.get(key)
        if cached is None or cached[1] is not self.mesh.rest:
            graph = surface_graph(self.mesh.rest, self.mesh.triangles, self.candidates(objects))
            cached = (graph, self.mesh.rest)
            self._graphs[key] = cached
        return cached[0]

    def to_frame(self, points: np.ndarray) -> np.ndarray:
        # A contiguous matrix: matmul with a transposed 3x3 view is ~5x slower on (N, 3) arrays.
        return points @ np.ascontiguousarray(self.mesh.frame.T)

    def from_frame(self, vectors: np.ndarray) -> np.ndarray:
        return vectors @ self.mesh.frame


Kernel = Callable[[dict[str, Any], BuildContext], Basis]
Inside = Callable[[np.ndarray, np.ndarray], np.ndarray]  # (frame coords, frame corners) -> bool mask
Outline = Callable[[dict[str, Any], BuildContext], np.ndarray]  # -> (n, 3) polygon in mesh space


@dataclass(frozen=True)
class DeformerType:
    """A deformer kind. ``build(params, ctx)`` returns the Basis; ``params`` holds the checked ``fields``
    (plus ``__line__`` and ``__lines__`` for messages). Zone shapes also give ``inside`` (the front-plane test
    their selection uses) and ``outline`` (the polygon the editor's zone overlay draws)."""

    name: str
    section: Section
    fields: dict[str, Field]
    build: Kernel
    doc: str
    inside: Inside | None = None
    outline: Outline | None = None
    range: tuple[float, float] | None = None  # default contraction range (else the section's)

    @property
    def default_range(self) -> tuple[float, float]:
        return self.range if self.range is not None else self.section.default_range


REGISTRY: dict[str, DeformerType] = {}
LOAD_ERRORS: list[str] = []  # deformer plugins that could not be loaded, for messages and `mimika check`
PLUGIN_KINDS: dict[str, str] = {}  # kind name -> the entry point that added it
_loaded: set[str] = set()
_LOCK = threading.RLock()


def register(kind: DeformerType) -> DeformerType:
    """Add a kind; a name that is taken by another kind is a ValueError (kinds never replace each other)."""
    if not isinstance(kind, DeformerType):
        raise TypeError(f"expected an engine.deform.registry.DeformerType, got {type(kind).__name__}")
    if kind.section not in SECTIONS:
        raise ValueError(f"deformer kind '{kind.name}' has an unknown section (use ZONES or MUSCLES)")
    current = REGISTRY.get(kind.name)
    if current is not None and current is not kind:
        raise ValueError(f"a deformer kind named '{kind.name}' exists already (a {current.section.noun} kind)")
    REGISTRY[kind.name] = kind
    return kind


def types_of(section: Section) -> dict[str, DeformerType]:
    return {name: kind for name, kind in REGISTRY.items() if kind.section is section}


def _plugin_kinds(value: Any) -> list[DeformerType]:
    """An entry point's value: a DeformerType, a list of them, or a zero-argument callable returning either."""
    if callable(value) and not isinstance(value, DeformerType):
        value = value()
    kinds = [value] if isinstance(value, DeformerType) else list(value) if isinstance(value, list | tuple) else []
    if not kinds or not all(isinstance(k, DeformerType) for k in kinds):
        raise TypeError("the entry point must name a DeformerType, a list of them, or a function returning one")
    return kinds


def load_kinds(packages: Iterable[str], entry_points: bool = True) -> None:
    """Import every module of ``packages`` (built-in kinds) and, once, the ``mimika.deformers`` entry points.

    A broken deformer package is reported (stderr and ``LOAD_ERRORS``) and left out; the rest keeps working.
    """
    with _LOCK:  # a package is marked loaded before its modules are: another thread must wait, not read a part
        for package in packages:
            if package in _loaded:
                continue
            _loaded.add(package)
            module = importlib.import_module(package)
            for info in sorted(pkgutil.iter_modules(module.__path__), key=lambda m: m.name):
                importlib.import_module(f"{package}.{info.name}")
        if not entry_points or ENTRY_POINT_GROUP in _loaded:
            return
        _loaded.add(ENTRY_POINT_GROUP)
        for ep in entrypoints.entry_points(ENTRY_POINT_GROUP):  # read once per process
            try:
                for kind in _plugin_kinds(ep.load()):
                    register(kind)
                    PLUGIN_KINDS[kind.name] = f"{ep.name} ({ep.value})"
            except Exception as exc:  # a broken package must not take every scene down with it
                message = f"deformer plugin '{ep.name}' ({ep.value}) not loaded: {type(exc).__name__}: {exc}"
                LOAD_ERRORS.append(message)
                log.warning(message)
                log.debug("".join(traceback.format_exception(exc)))
