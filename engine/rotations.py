"""Rotation muscles: jaw drop, eyelid close, eye gaze — ROTATE bases V = V0 + w·(R(c·θ)(V0 − p) + p − V0).

Weights are computed once from rest positions. Angles about an axis through the pivot are measured in the
plane perpendicular to the axis, from a reference direction (the mouth for the jaw, the lid margin for a lid),
positive in the direction the rotation moves things.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.basis import Basis
from engine.deformers import BuildContext, DeformerType, register
from engine.errors import did_you_mean
from engine.schema import Field


def smoothstep(t: np.ndarray) -> np.ndarray:
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def angles_about(points: np.ndarray, pivot: np.ndarray, axis: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Signed angle (degrees) of each point around ``axis`` from ``reference``; positive is the way a positive
    rotation about ``axis`` turns the reference (right-hand rule)."""
    axis = axis / np.linalg.norm(axis)
    r0 = reference - pivot
    r0 = r0 - (r0 @ axis) * axis
    r0 /= np.linalg.norm(r0)
    b = np.cross(axis, r0)
    rel = points - pivot
    return np.degrees(np.arctan2(rel @ b, rel @ r0))


def ramp(x: np.ndarray, start: float, end: float) -> np.ndarray:
    """Smooth 0 → 1 as x goes from start to end (either order)."""
    return smoothstep((x - start) / (end - start))


def jaw_weights(points: np.ndarray, pivot: np.ndarray, axis: np.ndarray, mouth: np.ndarray,
                blend: tuple[float, float], fade: tuple[float, float] | None) -> np.ndarray:
    """0 above the plane through the jaw axis and the mouth, rising smoothly to 1 below it over ``blend``
    (degrees below the plane), and, with ``fade``, falling back to 0 further round (the throat)."""
    phi = angles_about(points, pivot, axis, mouth)
    w = ramp(phi, blend[0], blend[1])
    if fade is not None:
        w = w * (1.0 - ramp(phi, fade[0], fade[1]))
    return w


def lid_weights(points: np.ndarray, center: np.ndarray, axis: np.ndarray, lid: np.ndarray, right: np.ndarray,
                margin: float, hold: float, reach: float, width: float, shell: float) -> np.ndarray:
    """Lid skin beyond the margin (away from where the lid closes to): 1 from ``margin`` degrees before the
    margin to ``hold`` beyond it, 0 at ``reach``; fading out sideways by ``width`` from the centre and
    radially at ``shell`` from the eye centre, so the corners and the brow stay."""
    psi = -angles_about(points, center, axis, lid)  # > 0 beyond the margin, away from the closing direction
    w_ang = ramp(psi, -margin, 0.0) * (1.0 - ramp(psi, hold, reach))
    lateral = np.abs((points - center) @ right)
    w_lat = 1.0 - ramp(lateral, 0.45 * width, width)
    dist = np.linalg.norm(points - center, axis=1)
    w_rad = 1.0 - ramp(dist, 0.75 * shell, shell)
    return w_ang * w_lat * w_rad


# --- YAML wrappers --------------------------------------------------------------------------------------------

def _scalar(params: dict[str, Any], ctx: BuildContext, key: str) -> float:
    value = params[key]
    line = params["__lines__"].get(key, params["__line__"])
    if isinstance(value, str) and value not in ctx.landmarks:
        raise ctx.fail(f"unknown landmark '{value}'{did_you_mean(value, ctx.landmarks)}", line)
    out = ctx.scalar(value, line) if isinstance(value, str) else float(value)
    if out <= 0.0:
        raise ctx.fail(f"'{key}' must be greater than 0, got {out:g}", line)
    return out


def _axis(params: dict[str, Any], ctx: BuildContext, default_row: int) -> np.ndarray:
    axis = np.asarray(params["axis"] if params["axis"] is not None else ctx.mesh.frame[default_row], float)
    if np.linalg.norm(axis) < 1e-12:
        raise ctx.fail("'axis' must not be zero", params["__lines__"].get("axis", params["__line__"]))
    return axis / np.linalg.norm(axis)


def _rotation(params: dict[str, Any], ctx: BuildContext, index: np.ndarray, weight: np.ndarray, pivot, axis,
              angle_deg: float) -> Basis:
    basis = Basis.rotation(index, weight, pivot, axis, np.radians(angle_deg))
    if basis.count == 0:
        raise ctx.fail("the rotation moves no vertex (check its points, weights and 'objects')", params["__line__"])
    return basis


def _jaw(params: dict[str, Any], ctx: BuildContext) -> Basis:
    pivot, mouth = ctx.point(params["pivot"]), ctx.point(params["mouth"])
    axis = _axis(params, ctx, 0)
    index = ctx.candidates(params["objects"])
    weight = jaw_weights(ctx.mesh.rest[index], pivot, axis, mouth, params["blend"], params["fade"])
    rigid = params["rigid"] or []
    for name in rigid:
        if name not in ctx.mesh.part_positions:
            raise ctx.fail(f"'rigid' names object '{name}', which the OBJ does not have",
                           params["__lines__"].get("rigid", params["__line__"]))
    if rigid:
        extra = ctx.mesh.positions_of(rigid)
        below = angles_about(ctx.mesh.rest[extra], pivot, axis, mouth) > params["split"]
        keep = ~np.isin(extra, index)
        index = np.concatenate([index, extra[keep]])
        weight = np.concatenate([weight, below[keep].astype(np.float64)])
    return _rotation(params, ctx, index, weight, pivot, axis, params["angle"])


def _eyelid(params: dict[str, Any], ctx: BuildContext) -> Basis:
    center, lid = ctx.point(params["center"]), ctx.point(params["lid"])
    axis = _axis(params, ctx, 0)
    radius = _scalar(params, ctx, "radius")
    if params["closed_at"] is not None:
        angle = float(angles_about(ctx.point(params["closed_at"])[None], center, axis, lid)[0])
        if angle < 0.0:  # turn the axis so a positive contraction always closes the lid
            axis, angle = -axis, -angle
        angle *= params["overshoot"]
    elif params["angle"] is not None:
        angle = params["angle"]
    else:
        raise ctx.fail("an eyelid needs 'closed_at' (a point the lid reaches) or 'angle'", params["__line__"])
    width = _scalar(params, ctx, "width") if params["width"] is not None else 1.3 * radius
    index = ctx.candidates(params["objects"])
    right = ctx.mesh.frame[0]
    weight = lid_weights(ctx.mesh.rest[index], center, axis, lid, right, params["margin"], params["hold"],
                         params["reach"], width, params["shell"] * radius)
    return _rotation(params, ctx, index, weight, center, axis, angle)


def _gaze(params: dict[str, Any], ctx: BuildContext) -> Basis:
    names = params["objects"]
    for name in names:
        if name not in ctx.mesh.part_positions:
            raise ctx.fail(f"'objects' names '{name}', which the OBJ does not have",
                           params["__lines__"].get("objects", params["__line__"]))
    index = ctx.mesh.positions_of(names)
    rest = ctx.mesh.rest[index]
    pivot = (ctx.point(params["center"]) if params["center"] is not None
             else 0.5 * (rest.min(axis=0) + rest.max(axis=0)))
    axis = _axis(params, ctx, 1)
    return _rotation(params, ctx, index, np.ones(len(index)), pivot, axis, params["angle"])


AXIS = Field("vec3", "rotation axis in mesh coordinates (default: the scene's right axis)")

register(DeformerType(
    "jaw", "muscles",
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
    _jaw,
    "Jaw drop (AU26/27): weighted rotation about the jaw hinge; lower lip, chin and lower teeth follow.",
))
register(DeformerType(
    "eyelid", "muscles",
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
    _eyelid,
    "Eyelid close (AU43/45): lid skin rotates about the eye centre, staying on the eyeball.",
))
register(DeformerType(
    "gaze", "muscles",
    {"objects": Field("str_list", "eye objects (eyeball, cornea, iris) that turn rigidly", required=True),
     "center": Field("point", "centre of rotation (default: the objects' bounding-box centre)"),
     "axis": Field("vec3", "rotation axis in mesh coordinates (default: up, turning sideways)"),
     "angle": Field("float", "turn at contraction 1, degrees", default=30.0)},
    _gaze,
    "Eye gaze: the eye objects turn rigidly about the eye centre (weight 1).",
))
