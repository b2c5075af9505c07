"""Which way is up and which way the face looks: every axis pair is tried, and the one whose midline profile
best matches the template face's (forehead, nose, lips, chin) wins."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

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
    used = head.coords[np.unique(head.mesh.triangles)]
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
