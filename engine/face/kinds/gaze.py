"""Eye gaze: the eye objects turn rigidly about the eye centre (weight 1)."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.registry import MUSCLES, BuildContext, DeformerType, register
from engine.face.rotation import rotation_axis, rotation_basis


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    names = params["objects"]
    for name in names:
        if name not in ctx.mesh.part_positions:
            raise ctx.fail(f"'objects' names '{name}', which the OBJ does not have",
                           params["__lines__"].get("objects", params["__line__"]))
    index = ctx.mesh.positions_of(names)
    rest = ctx.mesh.rest[index]
    pivot = (ctx.point(params["center"]) if params["center"] is not None
             else 0.5 * (rest.min(axis=0) + rest.max(axis=0)))
    axis = rotation_axis(params, ctx, 1)
    return rotation_basis(params, ctx, index, np.ones(len(index)), pivot, axis, params["angle"])


GAZE = register(DeformerType(
    "gaze", MUSCLES,
    {"objects": Field("str_list", "eye objects (eyeball, cornea, iris) that turn rigidly", required=True),
     "center": Field("point", "centre of rotation (default: the objects' bounding-box centre)"),
     "axis": Field("vec3", "rotation axis in mesh coordinates (default: up, turning sideways)"),
     "angle": Field("float", "turn at contraction 1, degrees", default=30.0)},
    _build,
    "Eye gaze: the eye objects turn rigidly about the eye centre (weight 1).",
))
