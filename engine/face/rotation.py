"""Rotation rigs: V = V0 + w·(R(c·θ)(V0 − p) + p − V0), with weights computed once from rest positions.

Angles about an axis through the pivot are measured in the plane perpendicular to the axis, from a reference
direction (the mouth for the jaw, the lid margin for a lid), positive in the direction the rotation moves
things. The kinds (jaw, eyelid, gaze) are in ``engine.face.kinds``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.errors import did_you_mean
from engine.core.numeric import ramp
from engine.core.schema import Field
from engine.deform.basis import Basis
from engine.deform.registry import BuildContext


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


def scalar_param(params: dict[str, Any], ctx: BuildContext, key: str) -> float:
    value = params[key]
    line = params["__lines__"].get(key, params["__line__"])
    if isinstance(value, str) and value not in ctx.landmarks:
        raise ctx.fail(f"unknown landmark '{value}'{did_you_mean(value, ctx.landmarks)}", line)
    out = ctx.scalar(value, line) if isinstance(value, str) else float(value)
    if out <= 0.0:
        raise ctx.fail(f"'{key}' must be greater than 0, got {out:g}", line)
    return out


def rotation_axis(params: dict[str, Any], ctx: BuildContext, default_row: int) -> np.ndarray:
    axis = np.asarray(params["axis"] if params["axis"] is not None else ctx.mesh.frame[default_row], float)
    if np.linalg.norm(axis) < 1e-12:
        raise ctx.fail("'axis' must not be zero", params["__lines__"].get("axis", params["__line__"]))
    return axis / np.linalg.norm(axis)


def rotation_basis(params: dict[str, Any], ctx: BuildContext, index: np.ndarray, weight: np.ndarray, pivot, axis,
                   angle_deg: float, arc: bool = False) -> Basis:
    basis = Basis.rotation(index, weight, pivot, axis, np.radians(angle_deg), arc)
    if basis.count == 0:
        raise ctx.fail("the rotation moves no vertex (check its points, weights and 'objects')", params["__line__"])
    return basis


def rigid_positions(params: dict[str, Any], ctx: BuildContext, skin: np.ndarray) -> np.ndarray:
    """Positions of the ``rigid`` objects (teeth, tongue) that are not already in ``skin``; an object the OBJ
    lacks is an error at the key."""
    rigid = params["rigid"] or []
    for name in rigid:
        if name not in ctx.mesh.part_positions:
            raise ctx.fail(f"'rigid' names object '{name}', which the OBJ does not have",
                           params["__lines__"].get("rigid", params["__line__"]))
    extra = ctx.mesh.positions_of(rigid)
    return extra[~np.isin(extra, skin)]


AXIS = Field("vec3", "rotation axis in mesh coordinates (default: the scene's right axis)")
