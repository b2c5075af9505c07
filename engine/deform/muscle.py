"""What muscle kinds share: their common YAML fields and the checks on the basis they build."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.numeric import slide
from engine.core.schema import Field
from engine.deform.basis import ADD, Basis
from engine.deform.registry import BuildContext

OBJECTS = Field("str_list", "objects whose vertices the muscle moves (default: mesh.select)")
STRENGTH = Field("float", "fraction of the way to the attachment at contraction 1 (thesis: 1)", default=1.0)
SLIDE = Field("bool", "keep the skin on the surface: remove the pull's component along the vertex normal",
              default=False)
CONE = {
    "angle": Field("float", "β: half-angle of the cone of influence around A→I, degrees", default=40.0,
                   extra={"min": 1.0, "max": 179.0}),
    "strength": STRENGTH,
    "slide": SLIDE,
    "objects": OBJECTS,
}


def muscle_basis(params: dict[str, Any], ctx: BuildContext, index: np.ndarray, delta: np.ndarray,
                 extra: np.ndarray | None = None) -> Basis:
    """An ADD basis from a displacement (slid onto the skin when ``slide`` is set); ``extra`` is added after
    sliding (a bulge is along the normal on purpose). A muscle that moves nothing is an error."""
    if params.get("slide"):
        delta = slide(delta, ctx.mesh.normals[index])
    if extra is not None:
        delta = delta + extra
    basis = Basis.linear(index, delta, ADD)
    if basis.count == 0:
        raise ctx.fail("the muscle moves no vertex of the mesh (check its points, angle, falloff and 'objects')",
                       params["__line__"])
    return basis


def check_falloff(params: dict[str, Any], ctx: BuildContext, rs: float, rf: float) -> tuple[float, float]:
    if not 0.0 < rs < rf:
        raise ctx.fail(f"falloff needs 0 < falloff_start < falloff_end, got {rs:g} and {rf:g}",
                       params["__lines__"].get("falloff_end", params["__line__"]))
    return rs, rf
