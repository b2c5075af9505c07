"""Points on a head written in its own terms: a landmark (or a weighted mix of landmarks) plus an offset in cm in
the head's frame (x toward the head's left, y up, z front), resolved into a scene's OBJ coordinates.

The 68 iBUG points (``landmarks68``) and the mask classes (``classes``) are written this way, so one file serves
the generated heads and any head rigged by ``mimika rig`` (same landmark names, any units and axes).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from engine.core.errors import SceneError, did_you_mean
from engine.core.schema import Ctx, Field, check_mapping
from engine.core.yamlio import LineDict
from engine.geometry.mesh import MeshData

INTEROCULAR_CM = 6.3  # eye centre to eye centre of the default head: the yardstick when a head's units differ

POINT = {
    "at": Field("str", "landmark name"),
    "mix": Field("mapping", "landmark -> weight: a weighted mean of landmarks (weights are normalised)"),
    "offset": Field("vec3", "added, in cm in the head's frame (x its left, y up, z front)", default=(0.0, 0.0, 0.0)),
}


@dataclass(frozen=True)
class HeadPoint:
    weights: tuple[tuple[str, float], ...]
    offset: tuple[float, float, float]
    file: str
    line: int


def parse_point(ctx: Ctx, node: Any, what: str) -> HeadPoint:
    if isinstance(node, str):
        return HeadPoint(((node, 1.0),), (0.0, 0.0, 0.0), ctx.file, 1)
    out = check_mapping(ctx, node, POINT, what)
    line = out["__line__"]
    if (out["at"] is None) == (out["mix"] is None):
        raise ctx.fail(f"{what} needs exactly one of 'at: LANDMARK' or 'mix: {{LANDMARK: weight, …}}'", line)
    if out["at"] is not None:
        weights: tuple[tuple[str, float], ...] = ((out["at"], 1.0),)
    else:
        mix: LineDict = out["mix"]
        items = []
        for name, w in mix.items():
            if isinstance(w, bool) or not isinstance(w, int | float) or w <= 0:
                raise ctx.fail(f"mix weight of '{name}' must be a number > 0, got {w!r}", mix.line_of(name))
            items.append((str(name), float(w)))
        if not items:
            raise ctx.fail("'mix' needs at least one landmark", line)
        total = sum(w for _, w in items)
        weights = tuple((n, w / total) for n, w in items)
    return HeadPoint(weights, tuple(out["offset"]), ctx.file, line)  # type: ignore[arg-type]


@dataclass(frozen=True)
class HeadFrame:
    """How a scene's OBJ relates to the head's frame: axes (rows right, up, front) and OBJ units per cm."""

    landmarks: dict[str, Any]
    axes: np.ndarray
    units_per_cm: float
    scene: str

    @classmethod
    def of(cls, mesh: MeshData, landmarks: dict[str, Any], scene: str) -> HeadFrame:
        eyes = [landmarks.get(f"eye_{s}_center") for s in "RL"]
        if all(isinstance(e, tuple) for e in eyes):
            scale = float(np.linalg.norm(np.subtract(eyes[0], eyes[1]))) / INTEROCULAR_CM
        else:
            scale = mesh.size / 40.0  # the default head's drawn diagonal is about 40 cm
        return cls(landmarks, np.asarray(mesh.frame, dtype=np.float64), scale or 1.0, scene)

    def resolve(self, point: HeadPoint) -> np.ndarray:
        base = np.zeros(3)
        for name, w in point.weights:
            value = self.landmarks.get(name)
            if not isinstance(value, tuple):
                hint = did_you_mean(name, self.landmarks) if self.landmarks else " (the scene has no landmarks)"
                why = "is a number, not a point" if name in self.landmarks else f"is not a landmark of {self.scene}"
                raise SceneError(f"'{name}' {why}{hint}", point.file, point.line)
            base += w * np.asarray(value, dtype=np.float64)
        return base + self.units_per_cm * (np.asarray(point.offset) @ self.axes)

    def cm(self, length: float) -> float:
        return length * self.units_per_cm
