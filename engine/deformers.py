"""The registry of deformer types a scene can name, with their YAML fields and the kernel that builds a Basis.

Zones (the thesis' flat shapes) and muscles (issue-level models) both register here; a new type is a
``register(DeformerType(...))`` call in any module, including a plugin.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from engine.basis import BLEND, Basis
from engine.errors import SceneError
from engine.mesh import MeshData
from engine.schema import Field, PointRef
from engine.selection import select, triangle_area
from engine.zones import rectangle_delta, slide_on_surface, triangle_delta


@dataclass
class BuildContext:
    """What a kernel may read: the rest mesh, landmarks, the scene frame, where to report errors."""

    mesh: MeshData
    landmarks: dict[str, Any]
    file: str
    default_objects: list[str]
    zone_objects: dict[str, np.ndarray] = field(default_factory=dict)  # flat OBJ objects used as zone corners
    _coords: dict[tuple[str, ...], tuple] = field(default_factory=dict, repr=False, compare=False)

    def point(self, ref: PointRef) -> np.ndarray:
        return np.asarray(ref.resolve(self.landmarks, self.file), dtype=np.float64)

    def scalar(self, name: str, line: int) -> float:
        value = self.landmarks.get(name)
        if not isinstance(value, int | float):
            raise SceneError(f"landmark '{name}' must be a number in the landmarks file", self.file, line)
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

    def to_frame(self, points: np.ndarray) -> np.ndarray:
        # A contiguous matrix: matmul with a transposed 3x3 view is ~5x slower on (N, 3) arrays.
        return points @ np.ascontiguousarray(self.mesh.frame.T)

    def from_frame(self, vectors: np.ndarray) -> np.ndarray:
        return vectors @ self.mesh.frame

    def fail(self, message: str, line: int) -> SceneError:
        return SceneError(message, self.file, line)


Kernel = Callable[[dict[str, Any], BuildContext], Basis]


@dataclass(frozen=True)
class DeformerType:
    name: str
    section: str  # "zones" (the key is 'shape') or "muscles" (the key is 'type')
    fields: dict[str, Field]
    build: Kernel
    doc: str


REGISTRY: dict[str, DeformerType] = {}


def register(kind: DeformerType) -> DeformerType:
    REGISTRY[kind.name] = kind
    return kind


def types_of(section: str) -> dict[str, DeformerType]:
    return {name: kind for name, kind in REGISTRY.items() if kind.section == section}


# --- the thesis zones -----------------------------------------------------------------------------------------

ZONE_FIELDS = {
    "corners": Field("points", "corners of the flat zone: 4 for a rectangle, 3 for a triangle",
                     extra={"counts": (3, 4)}),
    "object": Field("str", "name of a flat object in the OBJ whose vertices are the corners"),
    "depth_pad": Field("float", "widen the depth test by this much on both sides (mesh units)", default=0.0,
                       extra={"min": 0.0}),
    "objects": Field("str_list", "objects whose vertices the zone may select (default: mesh.select)"),
    "feather": Field("float", "fraction of the zone over which motion fades to zero at edges that would "
                     "tear (0: the thesis' hard edge)", default=0.3, extra={"min": 0.0, "max": 1.0}),
}


def _zone_corners(params: dict[str, Any], ctx: BuildContext, count: int) -> np.ndarray:
    line = params["__line__"]
    if (params["corners"] is None) == (params["object"] is None):
        raise ctx.fail("a zone needs exactly one of 'corners' or 'object'", line)
    if params["corners"] is not None:
        pts = np.stack([ctx.point(p) for p in params["corners"]])
        where = params["__lines__"].get("corners", line)
    else:
        name = params["object"]
        where = params["__lines__"].get("object", line)
        if name not in ctx.zone_objects:
            raise ctx.fail(f"the OBJ has no object '{name}' to use as zone corners", where)
        pts = ctx.zone_objects[name]
    if len(pts) != count:
        raise ctx.fail(f"a {'triangle' if count == 3 else 'rectangle'} zone needs {count} corners, got {len(pts)}",
                       where)
    frame_pts = ctx.to_frame(pts)
    extent = np.ptp(frame_pts[:, :2], axis=0)
    flat = triangle_area(frame_pts[:3]) if count == 3 else float(extent[0] * extent[1])
    if flat <= (1e-6 * ctx.mesh.size) ** 2:
        raise ctx.fail("the zone's corners are collinear or coincide in the front plane (zero area)", where)
    return frame_pts


def _select(params: dict[str, Any], ctx: BuildContext, shape: str, corners: np.ndarray) -> np.ndarray:
    index, coords = ctx.candidate_coords(params["objects"])
    # Broad phase: only candidates inside the corners' box in the front plane can pass the zone test.
    lo, hi = corners[:, :2].min(axis=0), corners[:, :2].max(axis=0)
    near = np.nonzero((coords[:, 0] >= lo[0]) & (coords[:, 0] <= hi[0]) & (coords[:, 1] >= lo[1])
                      & (coords[:, 1] <= hi[1]))[0]
    mask = select(shape, coords[near], corners, params["depth_pad"])
    if not mask.any():
        raise ctx.fail("the zone selects no vertex of the mesh (check its corners, depth and 'objects')",
                       params["__line__"])
    return index[near[mask]]


def _rectangle(params: dict[str, Any], ctx: BuildContext) -> Basis:
    corners = _zone_corners(params, ctx, 4)
    index = _select(params, ctx, "rectangle", corners)
    delta = rectangle_delta(ctx.to_frame(ctx.mesh.rest[index]), corners, params["ratio"], params["anchor"],
                            params["feather"])
    return Basis.linear(index, ctx.from_frame(delta), BLEND)


def _triangle(params: dict[str, Any], ctx: BuildContext) -> Basis:
    corners = _zone_corners(params, ctx, 3)
    index = _select(params, ctx, "triangle", corners)
    delta = ctx.from_frame(triangle_delta(ctx.to_frame(ctx.mesh.rest[index]), corners, params["root"],
                                          params["feather"]))
    if params["slide"]:
        delta = slide_on_surface(delta, ctx.mesh.normals[index])
    return Basis.linear(index, delta, BLEND)


register(DeformerType(
    "rectangle", "zones",
    {**ZONE_FIELDS,
     "ratio": Field("float", "depth moved per unit of height (thesis: -0.1, up pushes the skin in)", default=-0.1),
     "anchor": Field("str", "'top': the highest corner stays (thesis root A); 'bottom': the lowest",
                     default="top", extra={"choices": ("top", "bottom")})},
    _rectangle,
    "Thesis rectangle: every selected vertex gets the full contraction, moving up/down toward the anchor edge.",
))
register(DeformerType(
    "triangle", "zones",
    {**ZONE_FIELDS,
     "root": Field("int", "index (0-2) of the root corner A; vertices move away from it", default=0,
                   extra={"min": 0, "max": 2}),
     "slide": Field("bool", "keep the motion tangent to the skin (false: the thesis' V − A in 3D)",
                    default=True)},
    _triangle,
    "Thesis triangle: vertices move along (V − A), fully on the line from A to the opposite side's midpoint.",
))


def zone_polygon(params: dict[str, Any], ctx: BuildContext, shape: str) -> np.ndarray:
    """The zone's outline in mesh space, for overlays: the triangle, or the rectangle the test really uses
    (the corners' extent in the front plane, at their mean depth)."""
    corners = _zone_corners(params, ctx, 3 if shape == "triangle" else 4)
    if shape == "rectangle":
        (x0, y0), (x1, y1) = corners[:, :2].min(axis=0), corners[:, :2].max(axis=0)
        z = corners[:, 2].mean()
        corners = np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]])
    return ctx.from_frame(corners)
