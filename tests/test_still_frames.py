"""Every frame is drawn from buffers that transform feedback filled (deform_tf.vert, then normals_tf.vert): a face
that holds still is drawn again without deforming anything, with the same pixels, and a change of any contraction
or of the selection is drawn at once. The drawn normals are the deformed surface's own: the numpy twin
(engine.geometry.mesh.smooth_normals of the deformed positions) agrees."""

from __future__ import annotations

import numpy as np
import pytest

from engine.deform.evaluate import evaluate_positions
from engine.ecs.components import DeformState
from engine.geometry.mesh import smooth_normals
from engine.scene.build import load_scene
from tests.conftest import SCENES
from tests.helpers import grid_scene


def test_still_frames_draw_the_captured_face_with_the_same_pixels(gl_window, tmp_path):
    from engine.ecs.components import Viewport
    from engine.ecs.runtime import make_app
    from engine.ecs.world import set_contraction
    from engine.gl.framebuffer import Offscreen
    from engine.gl.offscreen import render_into
    from engine.gl.systems import add_gl_systems

    app = make_app(load_scene(grid_scene(tmp_path)))
    renderer = add_gl_systems(app)
    app.insert(Viewport(120, 120))
    target = Offscreen(120, 120)
    try:
        set_contraction("rect", 1.0, "--set")
        render_into(app, target)
        moving = target.read()
        captured = renderer._captured
        render_into(app, target)
        assert renderer._captured is captured, "the second frame deformed nothing"
        assert np.array_equal(moving, target.read())
        set_contraction("rect", -1.0, "--set")
        render_into(app, target)
        closed = target.read()
        assert renderer._captured is not captured
        assert (np.abs(closed.astype(int) - moving.astype(int)).max(axis=2) > 2).sum() > 20  # drawn at once
        render_into(app, target)
        assert np.array_equal(target.read(), closed)
    finally:
        target.delete()
        app.stop()


@pytest.mark.parametrize("scene_name", ["grid", "ict.yaml"])
def test_drawn_normals_are_the_deformed_surfaces_own(gl_window, tmp_path, scene_name):
    """Where a jaw opens or a cheek bulges, the first-order normals of deform.glsl are off by tens of degrees
    (71 at most on ICT's surprise); the drawn ones are those of the deformed triangles, seams welded."""
    from engine.ecs.runtime import make_app
    from engine.ecs.world import names, set_contraction
    from engine.gl.offscreen import render_offscreen
    from engine.gl.systems import add_gl_systems

    scene = load_scene(grid_scene(tmp_path) if scene_name == "grid" else SCENES / scene_name)
    mesh = scene.mesh
    app = make_app(scene)
    renderer = add_gl_systems(app)
    rng = np.random.default_rng(5)
    try:
        for rest in (True, False):
            for name, d in zip(names(), scene.spec.deformers, strict=True):
                set_contraction(name, 0.0 if rest else rng.uniform(*d.range))
            render_offscreen(app, 32, 32, samples=0)
            gpu_pos, gpu_nrm = renderer.deformed()
            state = app.get(DeformState)
            cpu_pos = evaluate_positions(mesh.rest, state.influence, state.contractions)
            assert np.abs(gpu_pos[:, :3] - cpu_pos[mesh.vertex_pos]).max() <= 1e-4 * mesh.size
            cpu_nrm = smooth_normals(cpu_pos, mesh.triangles)[mesh.vertex_pos]
            assert np.abs(gpu_nrm - cpu_nrm).max() <= 2e-3
            turned = np.degrees(np.arccos(np.clip((gpu_nrm * mesh.normals[mesh.vertex_pos]).sum(1), -1, 1)))
            if rest:
                assert turned.max() < 0.1, "at rest the drawn normals are the rest normals"
            else:
                assert turned.max() > 3, "the test must actually turn the surface"
    finally:
        app.stop()
        renderer.delete()
