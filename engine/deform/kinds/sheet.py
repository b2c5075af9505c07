"""A sheet muscle (frontalis): near-parallel linear fibres between two lines, overlaps averaged."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.muscle import CONE, check_falloff, muscle_basis
from engine.deform.registry import MUSCLES, BuildContext, DeformerType, register
from engine.deform.waters import fibre_ends, sheet_delta


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    atts = [ctx.point(p) for p in params["attachments"]]
    ins = [ctx.point(p) for p in params["insertions"]]
    count = params["fibres"]
    a = fibre_ends(atts[0], atts[1], count)
    i = fibre_ends(ins[0], ins[1], count)
    if np.any(np.linalg.norm(i - a, axis=1) <= 1e-9 * ctx.mesh.size):
        raise ctx.fail("a fibre's attachment and insertion coincide", params["__line__"])
    index = ctx.candidates(params["objects"])
    fall = check_falloff(params, ctx, params["falloff_start"], params["falloff_end"])
    delta = sheet_delta(ctx.mesh.rest[index], a, i, params["angle"], fall, params["strength"])
    return muscle_basis(params, ctx, index, delta)


SHEET = register(DeformerType(
    "sheet", MUSCLES,
    {"attachments": Field("points", "the two ends of the attachment line (bone side)", required=True,
                          extra={"counts": (2,)}),
     "insertions": Field("points", "the two ends of the insertion line (skin side), same order", required=True,
                         extra={"counts": (2,)}),
     "fibres": Field("int", "number of parallel linear fibres between the two lines", default=5,
                     extra={"min": 1, "max": 64}),
     "falloff_start": Field("float", "Rs as a fraction of each fibre's length", default=1.0,
                            extra={"positive": True}),
     "falloff_end": Field("float", "Rf as a fraction of each fibre's length", default=1.5,
                          extra={"positive": True}),
     **CONE},
    _build,
    "Sheet muscle (frontalis): near-parallel linear fibres over an area, overlaps averaged.",
))
