"""The jaw drop (AU26/27): a weighted rotation about the jaw hinge; lower lip, chin and lower teeth follow."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.registry import MUSCLES, BuildContext, DeformerType, register
from engine.face.rotation import AXIS, angles_about, jaw_weights, rigid_positions, rotation_axis, rotation_basis


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    pivot, mouth = ctx.point(params["pivot"]), ctx.point(params["mouth"])
    axis = rotation_axis(params, ctx, 0)
    index = ctx.candidates(params["objects"])
    weight = jaw_weights(ctx.mesh.rest[index], pivot, axis, mouth, params["blend"], params["fade"])
    extra = rigid_positions(params, ctx, index)
    if len(extra):
        below = angles_about(ctx.mesh.rest[extra], pivot, axis, mouth) > params["split"]
        index = np.concatenate([index, extra])
        weight = np.concatenate([weight, below.astype(np.float64)])
    return rotation_basis(params, ctx, index, weight, pivot, axis, params["angle"])


JAW = register(DeformerType(
    "jaw", MUSCLES,
    {"pivot": Field("point", "the jaw hinge (a point on the axis through both jaw joints)", required=True),
     "mouth": Field("point", "a point on the lip line; skin below the plane through it and the axis moves",
                    required=True),
     "axis": AXIS,
     "angle": Field("float", "opening angle at contraction 1, degrees", default=20.0),
     "blend": Field("range", "degrees below the mouth plane over which the weight rises from 0 to 1",
                    default=(-1.0, 6.0)),
     "fade": Field("range", "degrees below the mouth plane over which the weight falls back to 0 (throat)"),
     "objects": Field("str_list", "skin objects weighted smoothly (default: mesh.select)"),
     "rigid": Field("str_list", "objects (teeth, tongue) whose vertices below the mouth plane follow fully"),
     "split": Field("float", "degrees below the mouth plane where rigid objects split", default=0.0)},
    _build,
    "Jaw drop (AU26/27): weighted rotation about the jaw hinge; lower lip, chin and lower teeth follow.",
))
