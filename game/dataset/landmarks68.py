"""The 68 iBUG landmarks as data (data/ibug68.yaml): curves through head points, snapped to skin vertices.

``locate`` turns the file into 68 position indices of one scene's mesh (at rest); a dataset worker then reads
the deformed positions of those vertices for every image (``engine.deform.evaluate``, the shader's twin), so
the points ride on the skin through every expression, and projects them with the image's camera.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from engine.core.errors import SceneError
from engine.core.schema import Ctx, Field, check_mapping
from engine.core.yamlio import LineList, load_yaml
from engine.geometry.mesh import MeshData, nearest
from game.dataset.headpoints import HeadFrame, HeadPoint, parse_point

DEFAULT_LANDMARKS = Path(__file__).resolve().parents[2] / "data" / "ibug68.yaml"
COUNT = 68

CURVE = {
    "name": Field("str", "what the curve follows", required=True),
    "count": Field("int", "points along it", required=True, extra={"min": 1, "max": 68}),
    "ends": Field("bool", "keep the two ends (false: only the points between them)", default=True),
    "through": Field("list", "control points: landmark names or {at|mix, offset}", required=True),
}


@dataclass(frozen=True)
class Curve:
    name: str
    count: int
    ends: bool
    through: tuple[HeadPoint, ...]


def load_curves(path: Path = DEFAULT_LANDMARKS) -> list[Curve]:
    ctx = Ctx(str(path))
    doc = load_yaml(path)
    top = check_mapping(ctx, doc, {"curves": Field("list", "the curves in iBUG order", required=True)},
                        "the landmark file")
    curves = []
    for i, node in enumerate(top["curves"]):
        c = check_mapping(ctx, node, CURVE, f"curve {i + 1}")
        through: LineList = c["through"]
        if len(through) < (1 if c["count"] == 1 else 2):
            raise ctx.fail(f"curve '{c['name']}' needs at least two points in 'through'", c["__line__"])
        points = tuple(parse_point(ctx, p, f"a point of curve '{c['name']}'") for p in through)
        curves.append(Curve(c["name"], int(c["count"]), c["ends"], points))
    total = sum(c.count for c in curves)
    if total != COUNT:
        raise SceneError(f"the curves give {total} points; the iBUG layout has {COUNT}", path, doc.line)
    return curves


def needed_landmarks(curves: list[Curve] | None = None) -> list[str]:
    """The landmark names the curves are placed by, sorted."""
    return sorted({name for c in (curves or load_curves()) for p in c.through for name, _ in p.weights})


def _along(points: np.ndarray, count: int, ends: bool) -> np.ndarray:
    """``count`` points evenly spaced by length along the polyline (ends dropped: spaced between them)."""
    if len(points) == 1:
        return np.repeat(points, count, axis=0)
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    t = np.linspace(0.0, 1.0, count) if ends else np.linspace(0.0, 1.0, count + 2)[1:-1]
    at = t * s[-1]
    return np.column_stack([np.interp(at, s, points[:, k]) for k in range(3)])


def locate(curves: list[Curve], mesh: MeshData, frame: HeadFrame, objects: list[str]) -> np.ndarray:
    """(68,) position indices: each target point snapped to the nearest rest vertex of ``objects``."""
    targets = np.vstack([_along(np.array([frame.resolve(p) for p in c.through]), c.count, c.ends) for c in curves])
    candidates = mesh.positions_of(objects)
    return candidates[nearest(mesh.rest[candidates], targets)]
