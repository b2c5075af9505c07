"""Muscle deformers: Waters linear muscles, sphincters and sheets (thesis 1.4.2), as ADD bases from rest.

Every kernel here is a pure numpy function of rest positions, so it can be checked against hand-computed values;
the ``_build_*`` wrappers resolve YAML parameters (points, landmark names) and register the types. Rotation
muscles (jaw, eyelids, gaze) live in engine/rotations.py and register on import of this module.

Because each displacement is computed from the rest pose and summed, firing order does not matter — unlike the
classic Waters C demo, which moves the current vertices in place.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.basis import ADD, Basis
from engine.deformers import BuildContext, DeformerType, register
from engine.schema import Field

# --- kernels --------------------------------------------------------------------------------------------------


def smoothstep(t: np.ndarray) -> np.ndarray:
    """3t² − 2t³ on [0, 1] (clamped): 0 and 1 at the ends with zero slope there."""
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def waters_weights(points: np.ndarray, attachment: np.ndarray, insertion: np.ndarray, angle_deg: float,
                   falloff_start: float, falloff_end: float, smooth: bool = False) -> np.ndarray:
    """δA·δR of eq. 1.9–1.10 per point: 0 outside the cone of half-angle β around A→I or beyond Rf.

    The thesis' δA meets 0 at the cone's edge at a slope and δR meets 0 at Rf at a slope, so the displacement
    has a kink there (a shading seam on the skin). ``smooth`` replaces δA by smoothstep(δA) and the outer
    falloff by (1 + cos(u·π))/2, u = (|AV| − Rs)/(Rf − Rs): both reach 0 flat, and still equal 1 on the axis
    at Rs.
    """
    av = points - attachment
    dist = np.linalg.norm(av, axis=1)
    ai = insertion - attachment
    cos_b = np.cos(np.radians(angle_deg))
    cos_a = (av @ ai) / np.maximum(dist * np.linalg.norm(ai), 1e-300)
    d_angle = np.where(cos_a > cos_b, (cos_a - cos_b) / (1.0 - cos_b), 0.0)
    rs, rf = falloff_start, falloff_end
    inner = np.cos((1.0 - dist / rs) * np.pi / 2.0)
    u = (dist - rs) / max(rf - rs, 1e-300)
    if smooth:
        d_angle = smoothstep(d_angle)
        outer = 0.5 * (1.0 + np.cos(np.clip(u, 0.0, 1.0) * np.pi))
    else:
        outer = np.cos(u * np.pi / 2.0)
    d_radial = np.where(dist <= rs, inner, np.where(dist <= rf, outer, 0.0))
    return d_angle * np.clip(d_radial, 0.0, 1.0)


def linear_delta(points: np.ndarray, attachment: np.ndarray, insertion: np.ndarray, angle_deg: float,
                 falloff_start: float, falloff_end: float, strength: float = 1.0,
                 smooth: bool = False) -> np.ndarray:
    """Eq. 1.8 at Cf = 1: δV = −strength · δA · δR · (V − A); the thesis has strength 1 (V reaches A)."""
    k = waters_weights(points, attachment, insertion, angle_deg, falloff_start, falloff_end, smooth)
    return -strength * k[:, None] * (points - attachment)


def bulge_delta(points: np.ndarray, normals: np.ndarray, attachment: np.ndarray, insertion: np.ndarray,
                angle_deg: float, falloff_start: float, falloff_end: float, bulge: float,
                smooth: bool = False) -> np.ndarray:
    """The belly thickening as it shortens: δV = bulge · δA · δR · N(V), along the vertex normal (mesh units)."""
    k = waters_weights(points, attachment, insertion, angle_deg, falloff_start, falloff_end, smooth)
    return bulge * k[:, None] * normals


def sheet_delta(points: np.ndarray, attachments: np.ndarray, insertions: np.ndarray, angle_deg: float,
                falloff: tuple[float, float], strength: float = 1.0) -> np.ndarray:
    """A sheet of parallel fibres, fibre i from attachments[i] to insertions[i], each a linear muscle.

    Where fibres overlap, their pulls are averaged weighted by each fibre's own influence k_i, so a vertex
    under two fibres moves no further than under one: D = Σ k_i D_i / Σ k_i. ``falloff`` is (Rs, Rf) as
    fractions of each fibre's length |A_i I_i|.
    """
    total = np.zeros_like(points)
    weight = np.zeros(len(points))
    for a, i in zip(attachments, insertions, strict=True):
        length = float(np.linalg.norm(i - a))
        k = waters_weights(points, a, i, angle_deg, falloff[0] * length, falloff[1] * length)
        total += k[:, None] * (-strength * k[:, None] * (points - a))
        weight += k
    return np.divide(total, weight[:, None], out=np.zeros_like(total), where=weight[:, None] > 0.0)


def fibre_ends(first: np.ndarray, last: np.ndarray, count: int) -> np.ndarray:
    """``count`` points evenly spaced from ``first`` to ``last`` (both included)."""
    t = np.linspace(0.0, 1.0, count)[:, None] if count > 1 else np.full((1, 1), 0.5)
    return first + t * (last - first)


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
    t = np.clip((off - (half - feather / 2.0)) / feather, 0.0, 1.0)
    return 1.0 - t * t * (3.0 - 2.0 * t)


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


def slide(delta: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Drop the part of each displacement along the skin normal: skin slides over the head, not into it."""
    return delta - np.sum(delta * normals, axis=1, keepdims=True) * normals


# --- YAML wrappers --------------------------------------------------------------------------------------------

OBJECTS = Field("str_list", "objects whose vertices the muscle moves (default: mesh.select)")
STRENGTH = Field("float", "fraction of the way to the attachment at contraction 1 (thesis: 1)", default=1.0)
SLIDE = Field("bool", "keep the skin on the surface: remove the pull's component along the vertex normal",
              default=False)


def _basis(params: dict[str, Any], ctx: BuildContext, index: np.ndarray, delta: np.ndarray,
           extra: np.ndarray | None = None) -> Basis:
    if params.get("slide"):
        delta = slide(delta, ctx.mesh.normals[index])
    if extra is not None:  # added after sliding (a bulge is along the normal on purpose)
        delta = delta + extra
    basis = Basis.linear(index, delta, ADD)
    if basis.count == 0:
        raise ctx.fail("the muscle moves no vertex of the mesh (check its points, angle, falloff and 'objects')",
                       params["__line__"])
    return basis


def _falloff(params: dict[str, Any], ctx: BuildContext, length: float) -> tuple[float, float]:
    rs = params["falloff_start"] if params["falloff_start"] is not None else length
    rf = params["falloff_end"] if params["falloff_end"] is not None else 1.5 * rs
    if not 0.0 < rs < rf:
        raise ctx.fail(f"falloff needs 0 < falloff_start < falloff_end, got {rs:g} and {rf:g}",
                       params["__lines__"].get("falloff_end", params["__line__"]))
    return rs, rf


def _linear(params: dict[str, Any], ctx: BuildContext) -> Basis:
    a, i = ctx.point(params["attachment"]), ctx.point(params["insertion"])
    length = float(np.linalg.norm(i - a))
    if length <= 1e-9 * ctx.mesh.size:
        raise ctx.fail("attachment and insertion coincide", params["__lines__"].get("insertion", params["__line__"]))
    rs, rf = _falloff(params, ctx, length)
    index = ctx.candidates(params["objects"])
    points = ctx.mesh.rest[index]
    smooth = params.get("edge") == "smooth"
    delta = linear_delta(points, a, i, params["angle"], rs, rf, params["strength"], smooth)
    extra = None
    if params.get("bulge"):
        extra = bulge_delta(points, ctx.mesh.normals[index], a, i, params["angle"], rs, rf, params["bulge"],
                            smooth)
    return _basis(params, ctx, index, delta, extra)


def _sheet(params: dict[str, Any], ctx: BuildContext) -> Basis:
    atts = [ctx.point(p) for p in params["attachments"]]
    ins = [ctx.point(p) for p in params["insertions"]]
    count = params["fibres"]
    a = fibre_ends(atts[0], atts[1], count)
    i = fibre_ends(ins[0], ins[1], count)
    if np.any(np.linalg.norm(i - a, axis=1) <= 1e-9 * ctx.mesh.size):
        raise ctx.fail("a fibre's attachment and insertion coincide", params["__line__"])
    index = ctx.candidates(params["objects"])
    fall = (params["falloff_start"] or 1.0, params["falloff_end"] or 1.5)
    if not 0.0 < fall[0] < fall[1]:
        raise ctx.fail(f"falloff needs 0 < falloff_start < falloff_end, got {fall[0]:g} and {fall[1]:g}",
                       params["__line__"])
    delta = sheet_delta(ctx.mesh.rest[index], a, i, params["angle"], fall, params["strength"])
    return _basis(params, ctx, index, delta)


def _sphincter(params: dict[str, Any], ctx: BuildContext) -> Basis:
    center = ctx.to_frame(ctx.point(params["center"])[None])[0]
    radii = (params["width"] / 2.0, params["height"] / 2.0)
    index = ctx.candidates(params["objects"])
    coords = ctx.to_frame(ctx.mesh.rest[index])
    # the depth test of the thesis zones, softened: full effect within 60 % of 'depth' of the centre's depth,
    # none beyond it (a hard cut would leave a crease where the cheek curves away)
    dz = np.abs(coords[:, 2] - center[2])
    near = dz <= params["depth"]
    index, coords, dz = index[near], coords[near], dz[near]
    t = np.clip((dz - 0.6 * params["depth"]) / (0.4 * params["depth"]), 0.0, 1.0)
    delta = sphincter_delta(coords, center, radii, params["inner"], params["strength"], params["protrude"],
                            params["sector"], (params["sideways"], 1.0),
                            params.get("profile") == "smooth") * (1.0 - t * t * (3.0 - 2.0 * t))[:, None]
    return _basis(params, ctx, index, ctx.from_frame(delta))


CONE = {
    "angle": Field("float", "β: half-angle of the cone of influence around A→I, degrees", default=40.0,
                   extra={"min": 1.0, "max": 179.0}),
    "strength": STRENGTH,
    "slide": SLIDE,
    "objects": OBJECTS,
}

BULGE = Field("float", "push along the skin normal at full weight, mesh units (the belly thickening)", default=0.0)

register(DeformerType(
    "linear", "muscles",
    {"attachment": Field("point", "A: the bone end the skin is pulled toward", required=True),
     "insertion": Field("point", "I: the skin end; the cone of influence opens from A through I", required=True),
     "falloff_start": Field("float", "Rs: distance from A of full effect (default |AI|)", extra={"positive": True}),
     "falloff_end": Field("float", "Rf: distance from A where the effect ends (default 1.5·Rs)",
                          extra={"positive": True}),
     "bulge": BULGE,
     "edge": Field("str", "how the weight reaches 0 at the cone's edge and at Rf: 'linear' (the thesis' δA and "
                   "cosine falloff, meet 0 at a slope) or 'smooth' (smoothstep, meet 0 flat: no seam)",
                   default="linear", extra={"choices": ("linear", "smooth")}),
     **CONE},
    _linear,
    "Waters linear muscle (eq. 1.8–1.10): vertices in the cone move toward the attachment.",
))
register(DeformerType(
    "sheet", "muscles",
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
    _sheet,
    "Sheet muscle (frontalis): near-parallel linear fibres over an area, overlaps averaged.",
))
register(DeformerType(
    "sphincter", "muscles",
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
     "objects": OBJECTS},
    _sphincter,
    "Sphincter (orbicularis oris/oculi): skin in an ellipse squeezed toward its centre, with falloff.",
))

import engine.rotations  # noqa: E402,F401  (registers jaw, eyelid, gaze)
