"""Which way is up and which way the face looks: every axis pair is tried, and the one whose midline profile
best matches the template face's (forehead, nose, lips, chin) wins."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from engine.geometry.mesh import AXES
from game.rig.locate import Head, Template, nose_tip, sagittal_profile
from game.rig.register import profile_scale


@dataclass
class Fit:
    up: str
    front: str
    scale: float  # OBJ units per template centimetre
    cost: float  # mean squared misfit of the profiles, template cm²


def orientations() -> list[tuple[str, str]]:
    return [(u, f) for u in AXES for f in AXES if np.dot(AXES[u], AXES[f]) == 0]


def profile_fit(head: Head, template: Template) -> tuple[float, float]:
    """(scale, cost) of the head's midline profile against the template's, as the head is turned now."""
    tip = nose_tip(head)
    used = head.coords[head.drawn]
    width = float(np.ptp(used[:, 0]))
    y, z = sagittal_profile(head, tip, 0.6 * float(np.ptp(used[:, 1])))
    ty, tz = template.profile
    keep = (ty > -9.0) & (ty < 7.0)
    scales = width / 17.0 * np.exp(np.linspace(-1.2, 1.2, 241))  # heads are 12-22 cm wide with ears
    return profile_scale(y, z, ty[keep], tz[keep], scales)


def fits(head: Head, template: Template, up: str | None = None, front: str | None = None) -> list[Fit]:
    """Every allowed axis pair with its profile fit, best first."""
    out = []
    for u, f in orientations():
        if (up is not None and u != up) or (front is not None and f != front):
            continue
        scale, cost = profile_fit(head.turned(u, f), template)
        out.append(Fit(u, f, scale, cost))
    return sorted(out, key=lambda fit: fit.cost)


def mirror_misfit(points: np.ndarray, tree) -> float:
    """Mean distance from the points mirrored in x = mean(x) to the nearest original point."""
    mirrored = points.copy()
    mirrored[:, 0] = 2.0 * points[:, 0].mean() - points[:, 0]
    return float(tree.query(mirrored)[0].mean())


def symmetry_turn(head: Head, limit: float = 20.0) -> tuple[float, float]:
    """(yaw, roll) in degrees that make the head most mirror-symmetric about its middle plane: a scan is rarely
    turned exactly along the OBJ's axes. Searched coarse to fine within ±``limit``."""
    used = head.coords[head.drawn]
    rng = np.random.default_rng(0)
    sample = used[rng.choice(len(used), min(len(used), 3000), replace=False)]
    centre = sample.mean(axis=0)

    def misfit(yaw: float, roll: float) -> float:
        points = (sample - centre) @ turn_matrix(yaw, roll).T
        return mirror_misfit(points, cKDTree(points))

    best = (0.0, 0.0)
    for step in (4.0, 1.0, 0.25):
        span = limit if step == 4.0 else 4.0 * step
        grid = np.arange(-span, span + 1e-9, step)
        yaws = [best[0] + g for g in grid]
        yaw = min(yaws, key=lambda y: misfit(y, best[1]))
        rolls = [best[1] + g for g in grid]
        roll = min(rolls, key=lambda r: misfit(yaw, r))
        best = (yaw, roll)
    return best


def turn_matrix(yaw: float, roll: float) -> np.ndarray:
    """Rotation of frame coordinates: ``yaw`` about up (y), then ``roll`` about front (z), degrees."""
    a, b = np.radians(yaw), np.radians(roll)
    about_up = np.array([[np.cos(a), 0.0, np.sin(a)], [0.0, 1.0, 0.0], [-np.sin(a), 0.0, np.cos(a)]])
    about_front = np.array([[np.cos(b), -np.sin(b), 0.0], [np.sin(b), np.cos(b), 0.0], [0.0, 0.0, 1.0]])
    return about_front @ about_up
