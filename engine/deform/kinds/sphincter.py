"""A sphincter (orbicularis oris/oculi): skin inside an ellipse of the front plane squeezed toward its centre."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.numeric import smoothstep
from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.muscle import HALF_SPACE, OBJECTS, SLIDE, muscle_basis
from engine.deform.registry import MUSCLES, BuildContext, DeformerType, register


def sector_weight(coords: np.ndarray, center: np.ndarray, sector: tuple[float, float] | None,
                  feather: float = 30.0) -> np.ndarray:
    """1 inside the angular sector [from, to] (degrees counter-clockwise from the right axis, seen from the
    front), 0 outside, with a smooth edge ``feather`` degrees wide; all ones without a sector."""
    if sector is None:
        return np.ones(len(coords))
    rel = coords - center
    angle = np.degrees(np.arctan2(rel[:, 1], rel[:, 0]))
    mid, half = 0.5 * (sector[0] + sector[1]), 0.5 * (sector[1] - sector[0])
    off = np.abs((angle - mid + 180.0) % 360.0 - 180.0)
    return 1.0 - smoothstep((off - (half - feather / 2.0)) / feather)


def sphincter_delta(coords: np.ndarray, center: np.ndarray, radii: tuple[float, float], inner: float,
                    strength: float, protrude: float, sector: tuple[float, float] | None = None,
                    squeeze: tuple[float, float] = (1.0, 1.0), smooth: bool = False) -> np.ndarray:
    """Squeeze toward the centre inside an ellipse of the front plane (frame coordinates in and out).

    e = √((x/a)² + (y/b)²) is the elliptical distance; weight 1 for e ≤ ``inner`` (lips, lid margin move
    as a whole), cos(u·π/2) with u = (e − inner)/(1 − inner) out to the rim, 0 beyond — or, with ``smooth``,
    (1 + cos(u·π))/2, which also meets 0 with zero slope, so the rim leaves no crease. The squeeze is in the
    front plane: δ = −strength · w · (sx·x, sy·y, 0) with ``squeeze`` = (sx, sy) (an arc of fibres below the
    eye mostly rises as it shortens: sx < 1); ``protrude`` adds w · protrude along the front axis (a pucker).
    """
    rel = coords - center
    e = np.sqrt((rel[:, 0] / radii[0]) ** 2 + (rel[:, 1] / radii[1]) ** 2)
    u = np.clip((e - inner) / max(1.0 - inner, 1e-12), 0.0, 1.0)
    profile = 0.5 * (1.0 + np.cos(u * np.pi)) if smooth else np.cos(u * np.pi / 2.0)
    w = np.where(e < 1.0, profile, 0.0) * sector_weight(coords, center, sector)
    delta = np.zeros_like(coords)
    delta[:, :2] = -strength * w[:, None] * rel[:, :2] * np.asarray(squeeze, dtype=np.float64)
    delta[:, 2] = protrude * w
    return delta


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    center = ctx.to_frame(ctx.point(params["center"])[None])[0]
    radii = (params["width"] / 2.0, params["height"] / 2.0)
    index = ctx.candidates(params["objects"])
    coords = ctx.to_frame(ctx.mesh.rest[index])
    # the depth test of the thesis zones, softened: full effect within 60 % of 'depth' of the centre's depth,
    # none beyond it (a hard cut would leave a crease where the cheek curves away)
    dz = np.abs(coords[:, 2] - center[2])
    near = dz <= params["depth"]
    index, coords, dz = index[near], coords[near], dz[near]
    depth_weight = 1.0 - smoothstep((dz - 0.6 * params["depth"]) / (0.4 * params["depth"]))
    delta = sphincter_delta(coords, center, radii, params["inner"], params["strength"], params["protrude"],
                            params["sector"], (params["sideways"], 1.0),
                            params["profile"] == "smooth") * depth_weight[:, None]
    return muscle_basis(params, ctx, index, ctx.from_frame(delta))


SPHINCTER = register(DeformerType(
    "sphincter", MUSCLES,
    {"center": Field("point", "the point skin is squeezed toward", required=True),
     "width": Field("float", "full width of the elliptical region (along the scene's right axis)", required=True,
                    extra={"positive": True}),
     "height": Field("float", "full height of the region (along up)", required=True, extra={"positive": True}),
     "depth": Field("float", "vertices within this distance of the centre's depth (fading out over the "
                    "last 40 %)", required=True,
                    extra={"positive": True}),
     "inner": Field("float", "elliptical radius (0-1) inside which the weight is 1", default=0.0,
                    extra={"min": 0.0, "max": 0.99}),
     "strength": Field("float", "fraction of the way to the centre at weight 1", default=0.3),
     "protrude": Field("float", "forward push at weight 1, mesh units (a pucker)", default=0.0),
     "sideways": Field("float", "the sideways squeeze relative to the vertical one (0.2: the skin below the "
                       "centre mostly rises)", default=1.0, extra={"min": 0.0}),
     "profile": Field("str", "weight from 'inner' to the rim: 'cos' (thesis-like, meets 0 at a slope) or "
                      "'smooth' (meets 0 flat: no crease at the rim)", default="cos",
                      extra={"choices": ("cos", "smooth")}),
     "sector": Field("range", "only this angular part of the ring: [from, to] degrees counter-clockwise from "
                     "the right axis seen from the front, e.g. [180, 360] for the lower half"),
     "slide": SLIDE,
     "objects": OBJECTS,
     "half_space": HALF_SPACE},
    _build,
    "Sphincter (orbicularis oris/oculi): skin in an ellipse squeezed toward its centre, with falloff.",
))
