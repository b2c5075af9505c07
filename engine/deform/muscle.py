"""What muscle kinds share: their common YAML fields and the checks on the basis they build."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.numeric import slide, smoothstep
from engine.core.schema import Field
from engine.deform.basis import ADD, ROTATE, Basis
from engine.deform.registry import BuildContext

OBJECTS = Field("str_list", "objects whose vertices the muscle moves (default: mesh.select)")
STRENGTH = Field("float", "fraction of the way to the attachment at contraction 1 (thesis: 1)", default=1.0)
SLIDE = Field("bool", "keep the skin on the surface: remove the pull's component along the vertex normal",
              default=False)
HALF_SPACE_FIELDS = {
    "point": Field("point", "a point of the plane", required=True),
    "keep": Field("str", "the side kept, along the scene frame's right axis: '+x' or '-x'", required=True,
                  extra={"choices": ("+x", "-x")}),
    "blend": Field("float", "width of the fade from full effect to none, centred on the plane, mesh units",
                   required=True, extra={"positive": True}),
}
HALF_SPACE = Field("mapping", "keep the deformer on one side of the plane through 'point' normal to the scene "
                   "frame's right axis: {point, keep: +x | -x, blend}; the displacement fades to 0 across it "
                   "(after any spread)", extra={"fields": HALF_SPACE_FIELDS})
CONE = {
    "angle": Field("float", "β: half-angle of the cone of influence around A→I, degrees", default=40.0,
                   extra={"min": 1.0, "max": 179.0}),
    "strength": STRENGTH,
    "slide": SLIDE,
    "objects": OBJECTS,
    "half_space": HALF_SPACE,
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


def half_space_weight(x: np.ndarray, plane: float, keep: str, blend: float) -> np.ndarray:
    """1 on the kept side, 0 on the other, a smoothstep between over ``blend`` centred on the plane: it meets
    both flat (no crease), and a mirrored pair's weights sum to 1 everywhere, so the two sides firing together
    move the skin about the plane as the unclipped pair does where their fields are alike."""
    side = 1.0 if keep == "+x" else -1.0
    return smoothstep(side * (np.asarray(x, dtype=np.float64) - plane) / blend + 0.5)


def keep_half_space(basis: Basis, ctx: BuildContext, half: dict[str, Any]) -> Basis:
    """The basis faded out across a ``half_space`` plane (a displacement, or a rotation's weight). Applied to
    the finished basis, after the spread, which would otherwise carry the motion back across."""
    x = ctx.to_frame(ctx.mesh.rest[basis.index])[:, 0]
    plane = float(ctx.to_frame(ctx.point(half["point"])[None, :])[0, 0])
    w = half_space_weight(x, plane, half["keep"], half["blend"])
    if basis.kind == ROTATE:
        assert basis.weight is not None and basis.pivot is not None and basis.axis is not None
        out = Basis.rotation(basis.index, basis.weight * w, basis.pivot, basis.axis, basis.angle, basis.arc)
    else:
        assert basis.delta is not None
        out = Basis.linear(basis.index, basis.delta * w[:, None], basis.kind)
    if out.count == 0:
        raise ctx.fail("'half_space' leaves the deformer no vertex to move (check its point and 'keep')",
                       half["__line__"])
    return out
