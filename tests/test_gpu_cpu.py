"""The vertex shader and its numpy twin agree, for random contractions and overlapping zones, on every head."""

from __future__ import annotations

import numpy as np
import pytest

from engine.deform.evaluate import evaluate, rotation_uniforms
from engine.ecs.components import DeformState
from engine.scene.build import load_scene
from tests.conftest import SCENES
from tests.helpers import grid_scene

TOLERANCE = 1e-4  # of the head's size


def gpu_and_cpu(scene, contractions: np.ndarray):
    from engine.ecs.runtime import make_app
    from engine.ecs.world import names, set_contraction
    from engine.gl.capture import capture
    from engine.gl.systems import add_gl_systems

    app = make_app(scene)
    renderer = add_gl_systems(app)
    for name, value in zip(names(), contractions, strict=True):
        set_contraction(name, value)
    from engine.gl.offscreen import render_offscreen

    render_offscreen(app, 32, 32, samples=0)  # runs selection + deformation upload like a frame
    state = app.get(DeformState)
    mats, pivots = rotation_uniforms(state.influence, state.contractions)
    gpu_pos, gpu_nrm = capture(renderer, state.contractions, mats, pivots)
    cpu_pos, cpu_nrm = evaluate(scene.mesh.rest, scene.mesh.normals, state.influence, state.contractions)
    app.stop()
    renderer.delete()
    vp = scene.mesh.vertex_pos
    return gpu_pos, cpu_pos[vp], gpu_nrm, cpu_nrm[vp], scene.mesh.rest[vp]


def _random_in_range(scene, rng) -> np.ndarray:
    return np.array([rng.uniform(*d.range) for d in scene.spec.deformers])


@pytest.mark.parametrize("scene_name", ["grid", "makehuman.yaml", "lee_perry_smith.yaml", "ict.yaml"])
def test_gpu_equals_cpu(gl_window, tmp_path, scene_name):
    path = grid_scene(tmp_path) if scene_name == "grid" else SCENES / scene_name
    scene = load_scene(path)
    rng = np.random.default_rng(7)
    for _ in range(3):
        gpu, cpu, gpu_n, cpu_n, rest = gpu_and_cpu(scene, _random_in_range(scene, rng))
        moved = np.linalg.norm(cpu - rest, axis=1).max()
        assert moved > 1e-3 * scene.mesh.size, "the test must actually deform the mesh"
        assert np.abs(gpu - cpu).max() <= TOLERANCE * scene.mesh.size
        assert np.abs(gpu_n - cpu_n).max() <= 1e-3


def test_overlapping_zones_really_overlap_on_the_grid(tmp_path):
    scene = load_scene(grid_scene(tmp_path))
    tri, overlap = scene.bases[1], scene.bases[2]
    assert len(np.intersect1d(tri.index, overlap.index)) > 5
