"""Waters' linear muscle (eq. 1.8–1.10): vertices in a cone from the attachment move toward it."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.muscle import CONE, check_falloff, muscle_basis
from engine.deform.registry import MUSCLES, BuildContext, DeformerType, register
from engine.deform.waters import bulge_delta, linear_delta


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    a, i = ctx.point(params["attachment"]), ctx.point(params["insertion"])
    length = float(np.linalg.norm(i - a))
    if length <= 1e-9 * ctx.mesh.size:
        raise ctx.fail("attachment and insertion coincide", params["__lines__"].get("insertion", params["__line__"]))
    rs = params["falloff_start"] if params["falloff_start"] is not None else length
    rf = params["falloff_end"] if params["falloff_end"] is not None else 1.5 * rs
    rs, rf = check_falloff(params, ctx, rs, rf)
    index = ctx.candidates(params["objects"])
    points = ctx.mesh.rest[index]
    smooth = params["edge"] == "smooth"
    delta = linear_delta(points, a, i, params["angle"], rs, rf, params["strength"], smooth)
    extra = None
    if params["bulge"]:
        extra = bulge_delta(points, ctx.mesh.normals[index], a, i, params["angle"], rs, rf, params["bulge"],
                            smooth)
    return muscle_basis(params, ctx, index, delta, extra)


LINEAR = register(DeformerType(
    "linear", MUSCLES,
    {"attachment": Field("point", "A: the bone end the skin is pulled toward", required=True),
     "insertion": Field("point", "I: the skin end; the cone of influence opens from A through I", required=True),
     "falloff_start": Field("float", "Rs: distance from A of full effect (default |AI|)", extra={"positive": True}),
     "falloff_end": Field("float", "Rf: distance from A where the effect ends (default 1.5·Rs)",
                          extra={"positive": True}),
     "bulge": Field("float", "push along the skin normal at full weight, mesh units (the belly thickening)",
                    default=0.0),
     "edge": Field("str", "how the weight reaches 0 at the cone's edge and at Rf: 'linear' (the thesis' δA and "
                   "cosine falloff, meet 0 at a slope) or 'smooth' (smoothstep, meet 0 flat: no seam)",
                   default="linear", extra={"choices": ("linear", "smooth")}),
     **CONE},
    _build,
    "Waters linear muscle (eq. 1.8–1.10): vertices in the cone move toward the attachment.",
))
