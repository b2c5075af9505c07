"""An eyelid close (AU43/45): lid skin rotates about the eye centre, so it stays on the eyeball."""

from __future__ import annotations

from typing import Any

from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.registry import MUSCLES, BuildContext, DeformerType, register
from engine.face.rotation import AXIS, angles_about, lid_weights, rotation_axis, rotation_basis, scalar_param


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    center, lid = ctx.point(params["center"]), ctx.point(params["lid"])
    axis = rotation_axis(params, ctx, 0)
    radius = scalar_param(params, ctx, "radius")
    if params["closed_at"] is not None:
        angle = float(angles_about(ctx.point(params["closed_at"])[None], center, axis, lid)[0])
        if angle < 0.0:  # turn the axis so a positive contraction always closes the lid
            axis, angle = -axis, -angle
        angle *= params["overshoot"]
    elif params["angle"] is not None:
        angle = params["angle"]
    else:
        raise ctx.fail("an eyelid needs 'closed_at' (a point the lid reaches) or 'angle'", params["__line__"])
    width = scalar_param(params, ctx, "width") if params["width"] is not None else 1.3 * radius
    index = ctx.candidates(params["objects"])
    right = ctx.mesh.frame[0]
    weight = lid_weights(ctx.mesh.rest[index], center, axis, lid, right, params["margin"], params["hold"],
                         params["reach"], width, params["shell"] * radius)
    # arc: where the weight fades (the lid's inner surface, the skin toward the brow) points turn on their
    # circle about the eye centre instead of cutting the chord through the eyeball
    return rotation_basis(params, ctx, index, weight, center, axis, angle, arc=True)


EYELID = register(DeformerType(
    "eyelid", MUSCLES,
    {"center": Field("point", "eyeball centre (the lid rotates about it, so it stays on the eyeball)",
                     required=True),
     "lid": Field("point", "middle of the lid margin that moves", required=True),
     "closed_at": Field("point", "where the margin arrives at contraction 1 (sets the angle)"),
     "angle": Field("float", "rotation at contraction 1, degrees (when 'closed_at' is not given)"),
     "overshoot": Field("float", "scale the angle from 'closed_at' (>1 so lids press together)", default=1.0,
                        extra={"positive": True}),
     "radius": Field("scalar", "eyeball radius: a number or a numeric landmark", required=True),
     "width": Field("scalar", "half-width of the lid sideways from the centre where the weight is 0 "
                    "(default 1.3·radius)"),
     "margin": Field("float", "degrees before the margin where the weight starts", default=4.0,
                     extra={"min": 0.0}),
     "hold": Field("float", "degrees beyond the margin with full weight", default=12.0, extra={"min": 0.0}),
     "reach": Field("float", "degrees beyond the margin where the weight reaches 0", default=45.0,
                    extra={"positive": True}),
     "shell": Field("float", "radial cut-off as a multiple of the radius", default=2.0, extra={"positive": True}),
     "axis": AXIS,
     "objects": Field("str_list", "skin objects (and lashes) that form the lid (default: mesh.select)")},
    _build,
    "Eyelid close (AU43/45): lid skin rotates about the eye centre, staying on the eyeball.",
))
