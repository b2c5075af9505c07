"""A face that holds still is deformed once (transform feedback) and drawn from that buffer: the same pixels as
deforming per vertex, and a change of any contraction or of the selection is drawn at once."""

from __future__ import annotations

import numpy as np

from tests.helpers import grid_scene


def test_still_frames_draw_the_captured_face_with_the_same_pixels(gl_window, tmp_path):
    from engine.ecs.components import Viewport
    from engine.ecs.runtime import make_app
    from engine.ecs.world import set_contraction
    from engine.gl.framebuffer import Offscreen
    from engine.gl.offscreen import render_into
    from engine.gl.systems import add_gl_systems
    from engine.scene.build import load_scene

    app = make_app(load_scene(grid_scene(tmp_path)))
    renderer = add_gl_systems(app)
    app.insert(Viewport(120, 120))
    target = Offscreen(120, 120)
    try:
        set_contraction("rect", 1.0, "--set")
        render_into(app, target)
        moving = target.read()
        assert renderer.still is None  # a one-frame render never builds the still-frame programs
        render_into(app, target)
        still = target.read()
        assert renderer._captured[0] == renderer.gpu.influence_version, "the second frame drew the captured face"
        assert np.array_equal(moving, still)
        set_contraction("rect", -1.0, "--set")
        render_into(app, target)
        closed = target.read()
        assert (np.abs(closed.astype(int) - still.astype(int)).max(axis=2) > 2).sum() > 20  # drawn at once
        render_into(app, target)
        assert np.array_equal(target.read(), closed)  # and captured again
    finally:
        target.delete()
        app.stop()
