"""Drawing a zone on the face (the thesis' triangle/rectangle selection, interactive): `Z` starts, each left click
adds a corner on the front-most surface under the mouse, Backspace takes the last one back, Enter saves the zone
into the scene file (3 corners: a triangle, 4: a rectangle, more: a polygon), Esc cancels. The vertices the
zone would select are worked out after every click, so the window can show them while drawing."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from engine.core.errors import MimikaError
from engine.core.schema import Ctx
from engine.core.yamlio import parse_yaml
from engine.deform.registry import REGISTRY, ZONES, BuildContext
from engine.geometry.camera import OrbitCamera
from engine.scene.build import build_deformer
from engine.scene.spec import deformer_spec
from game.zone_draw_save import append_zone, free_key_pair, fresh_name, zone_block
from game.zone_pick import front_most, pick, pixel_ray

SHAPE_BY_CORNERS = {3: "triangle", 4: "rectangle"}  # more corners: a polygon
MANY = "polygon"
COVER_TOLERANCE = 0.004  # of the mesh size: a surface this close in front of a vertex does not hide it


def shape_for(corners: int) -> str:
    return SHAPE_BY_CORNERS.get(corners, MANY)


@dataclass
class DrawnSelection:
    index: np.ndarray  # welded positions the zone selects
    depth_pad: float  # what the zone needs so its depth test reaches the front-most skin inside the outline


def drawn_selection(corners: np.ndarray, ctx: BuildContext, triangles: np.ndarray) -> DrawnSelection:
    """What a zone with these corners (mesh space) selects once saved. ``depth_pad`` widens the corners' depth
    range to reach every candidate inside the outline that is the front-most surface; the selection is then
    that of the zone's YAML, validated and built as the scene loader does (a shape may select beyond its
    outline, e.g. a rectangle's fade band), so what is shown is what the saved zone takes."""
    kind = REGISTRY[shape_for(len(corners))]
    assert kind.inside is not None
    frame_corners = ctx.to_frame(np.asarray(corners, dtype=np.float64))
    index, coords = ctx.candidate_coords(None)
    inside = np.nonzero(kind.inside(coords, frame_corners))[0]
    if not len(inside):
        return DrawnSelection(np.zeros(0, dtype=np.int64), 0.0)
    mesh = ctx.mesh
    seen = front_most(mesh.rest[index[inside]], mesh.frame, mesh.rest, triangles, COVER_TOLERANCE * mesh.size)
    depths = coords[inside[seen], 2]
    lo, hi = frame_corners[:, 2].min(), frame_corners[:, 2].max()
    need = max(0.0, lo - depths.min(), depths.max() - hi) if len(depths) else 0.0
    pad = math.ceil(need * 1.05 * 1e4) / 1e4 if need > 0 else 0.0
    return DrawnSelection(built_selection(corners, pad, ctx), pad)


def built_selection(corners: np.ndarray, depth_pad: float, ctx: BuildContext) -> np.ndarray:
    """The positions the zone's YAML block selects (empty when it selects none)."""
    text = "\n".join(zone_block("drawn", shape_for(len(corners)), [tuple(p) for p in corners], depth_pad, None,
                                 ""))
    node = parse_yaml(text, ctx.file)[0]
    try:
        spec = deformer_spec(Ctx(ctx.file), node, ZONES, node.line, {})
        return build_deformer(spec, ctx).index
    except MimikaError:
        return np.zeros(0, dtype=np.int64)


@dataclass
class ZoneDrawing:
    active: bool = False
    corners: list[np.ndarray] = field(default_factory=list)
    selection: DrawnSelection | None = None

    def start(self) -> None:
        self.active, self.corners, self.selection = True, [], None

    def cancel(self) -> None:
        self.active, self.corners, self.selection = False, [], None

    def click(self, x: float, y: float, width: int, height: int, cam: OrbitCamera, positions: np.ndarray,
              ctx: BuildContext, triangles: np.ndarray) -> bool:
        """Add the corner under window pixel (x, y); False when the click missed the mesh."""
        origin, direction = pixel_ray(x, y, width, height, cam.view(), cam.projection(width / max(height, 1)))
        point = pick(positions, triangles, origin, direction)
        if point is None:
            return False
        self.corners.append(point)
        self._reselect(ctx, triangles)
        return True

    def undo(self, ctx: BuildContext, triangles: np.ndarray) -> None:
        if self.corners:
            self.corners.pop()
            self._reselect(ctx, triangles)

    def _reselect(self, ctx: BuildContext, triangles: np.ndarray) -> None:
        self.selection = (drawn_selection(np.stack(self.corners), ctx, triangles) if len(self.corners) >= 3
                          else None)

    def finish(self, scene_file: Path, names: list[str], used_keys: list[str | None]) -> str:
        """Append the zone to the scene file; its name. MimikaError when it cannot be a zone (yet)."""
        if len(self.corners) < 3:
            raise MimikaError(f"a zone needs at least 3 corners, {len(self.corners)} clicked "
                              "(left-click on the face; Esc cancels)")
        if self.selection is None or not len(self.selection.index):
            raise MimikaError("this outline selects no vertex of the mesh; Backspace removes the last corner")
        name = fresh_name(names)
        append_zone(scene_file, name, shape_for(len(self.corners)), [tuple(p) for p in self.corners],
                    self.selection.depth_pad, free_key_pair(used_keys))
        self.cancel()
        return name


def project(points: np.ndarray, cam: OrbitCamera, width: int, height: int) -> np.ndarray:
    """Window pixels (origin bottom left) of mesh-space points; points behind the camera come out as NaN."""
    clip = np.c_[points, np.ones(len(points))] @ (cam.projection(width / max(height, 1)) @ cam.view()).T
    w = np.where(clip[:, 3] > 1e-9, clip[:, 3], np.nan)
    return np.c_[(clip[:, 0] / w + 1) * 0.5 * width, (clip[:, 1] / w + 1) * 0.5 * height]


def outline_distance(point: tuple[float, float], polygon: np.ndarray) -> float:
    """Pixel distance from a window point to a closed polyline (window pixels)."""
    p = np.asarray(point, dtype=np.float64)
    a, b = polygon, np.roll(polygon, -1, axis=0)
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12), 0, 1)
    d = np.linalg.norm(p - (a + t[:, None] * ab), axis=1)
    return float(np.nanmin(d)) if np.isfinite(d).any() else math.inf
