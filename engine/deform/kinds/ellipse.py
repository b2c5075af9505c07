"""An ellipse zone: the skin inside an ellipse in a plane facing the head (or any plane) moves along one
direction, fully in the middle and fading to nothing at the rim, so the skin never tears at the edge."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.registry import ZONES, BuildContext, DeformerType, register
from engine.deform.zone import MOTION_FIELDS, fade, feather_of, motion_amount, motion_basis

RIM = 48  # outline points


def plane(params: dict[str, Any], ctx: BuildContext) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(centre, u, v, n) in mesh coordinates: n the plane's normal (default the scene's front), u the scene's right
    axis laid into the plane (the first radius), v = n × u (the second)."""
    centre = ctx.point(params["center"])
    n = np.asarray(params["normal"] if params["normal"] is not None else ctx.mesh.frame[2], dtype=np.float64)
    if np.linalg.norm(n) < 1e-12:
        raise ctx.fail("'normal' must not be zero", params["__lines__"].get("normal", params["__line__"]))
    n = n / np.linalg.norm(n)
    u = ctx.mesh.frame[0] - (ctx.mesh.frame[0] @ n) * n
    if np.linalg.norm(u) < 1e-6:  # a plane facing sideways: lay the scene's up axis in first
        u = ctx.mesh.frame[1] - (ctx.mesh.frame[1] @ n) * n
    u = u / np.linalg.norm(u)
    return centre, u, np.cross(n, u), n


def elliptic_radius(points: np.ndarray, centre: np.ndarray, u: np.ndarray, v: np.ndarray,
                    radii: tuple[float, float]) -> np.ndarray:
    """0 at the centre, 1 on the rim, for points projected into the plane."""
    rel = points - centre
    return np.hypot((rel @ u) / radii[0], (rel @ v) / radii[1])


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    centre, u, v, n = plane(params, ctx)
    radii = params["radii"]
    index = ctx.candidates(params["objects"])
    points = ctx.mesh.rest[index]
    e = elliptic_radius(points, centre, u, v, radii)
    depth = params["depth"] if params["depth"] is not None else max(radii)
    keep = (e <= 1.0) & (np.abs((points - centre) @ n) <= depth)
    if not keep.any():
        raise ctx.fail("the ellipse selects no vertex of the mesh (check its center, radii, depth and 'objects')",
                       params["__line__"])
    index, e = index[keep], e[keep]
    feather = feather_of(params, motion_amount(params, 2.0 * radii[1]), min(radii))
    return motion_basis(params, ctx, index, fade(1.0 - e, feather), 2.0 * radii[1])


def _outline(params: dict[str, Any], ctx: BuildContext) -> np.ndarray:
    centre, u, v, _ = plane(params, ctx)
    t = np.linspace(0.0, 2.0 * np.pi, RIM, endpoint=False)[:, None]
    return centre + params["radii"][0] * np.cos(t) * u + params["radii"][1] * np.sin(t) * v


ELLIPSE = register(DeformerType(
    "ellipse", ZONES,
    {"center": Field("point", "centre of the ellipse", required=True),
     "radii": Field("pair", "[a, b]: half-width along the scene's right axis, half-height across it, mesh units",
                    required=True, extra={"positive": True}),
     "normal": Field("vec3", "the ellipse's plane faces this way, mesh coordinates (default: the scene's front)"),
     "depth": Field("float", "vertices within this distance of the plane (default: the larger radius)",
                    extra={"positive": True}),
     "feather": Field("feather", "fraction of the radius over which the motion fades to 0 at the rim (auto: as "
                      "narrow as the zone's range allows without creasing)", default="auto",
                      extra={"min": 0.0, "max": 1.0}),
     "objects": Field("str_list", "objects whose vertices the zone may select (default: mesh.select)"),
     **MOTION_FIELDS},
    _build,
    "Ellipse: the skin inside moves along 'direction', fully at the centre, fading to 0 at the rim.",
    outline=_outline,
))
