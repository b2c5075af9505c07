"""Eyelids turn on their circle: partly weighted lid skin keeps its distance from the eye centre (arc_push), so a
closing lid never cuts the chord through the eyeball, on the GPU, in the twin and in glTF alike."""

from __future__ import annotations

import numpy as np
import pytest

from engine.deform.basis import arc_push, rotation_matrix
from engine.scene.build import load_scene
from tests.conftest import ROOT


@pytest.mark.parametrize("full", [30.0, 60.0])
def test_arc_push_keeps_points_on_their_circle_at_every_angle(full):
    rng = np.random.default_rng(3)
    axis = np.array([1.0, 0.2, -0.1]) / np.linalg.norm([1.0, 0.2, -0.1])
    pivot = np.array([0.3, -0.2, 0.5])
    rest = pivot + rng.normal(size=(200, 3))
    weight = rng.uniform(0.0, 1.0, 200)
    theta = np.radians(full)
    push = arc_push(rest, weight, pivot, axis, theta)

    def off_axis(points: np.ndarray) -> np.ndarray:
        r = points - pivot
        return np.linalg.norm(r - np.outer(r @ axis, axis), axis=1)

    radius = off_axis(rest)
    for c, tolerance in ((0.25, 3e-3), (0.5, 3e-3), (1.0, 1e-9), (-0.6, 3e-2)):
        phi = c * theta
        turn = rotation_matrix(axis, phi) - np.eye(3)
        chord = rest + weight[:, None] * ((rest - pivot) @ turn.T)
        arc = chord + (1.0 - np.cos(phi)) * push
        assert np.abs(off_axis(arc) / radius - 1.0).max() < tolerance, c
        if c > 0.4:
            assert (1.0 - off_axis(chord) / radius).max() > 5e-3, "the chord alone must cut inside"


def test_a_blink_on_the_default_head_keeps_the_lids_off_the_eyeballs():
    from benchmarks.ict_fidelity import Fields

    scene = load_scene(ROOT / "data" / "default.yaml")
    mesh, marks = scene.mesh, scene.spec.landmarks
    fields = Fields(scene)
    skin = np.isin(fields.drawn, mesh.part_positions["skin"])
    rest = mesh.rest[fields.drawn][skin]
    for side in "RL":
        centre = np.asarray(marks[f"eye_{side}_center"])
        eye = mesh.part_positions[f"eye_{side}"]
        radius = np.percentile(np.linalg.norm(mesh.rest[eye] - centre, axis=1), 95)
        moved = fields({f"AU45{side}": 1.0})[skin]
        outside = np.linalg.norm(rest - centre, axis=1) >= radius
        lid = outside & (np.linalg.norm(moved, axis=1) > 1e-3)
        assert lid.sum() > 50, "the blink must move the lid"
        depth = radius - np.linalg.norm(rest[lid] + moved[lid] - centre, axis=1)
        assert depth.max() < 0.02, f"lid skin enters the {side} eyeball by {depth.max() * 10:.2f} mm"
