"""Rendered images change where, and only where, a zone moves; modes and overlays show what they claim."""

from __future__ import annotations

import numpy as np
import pytest

from engine.scene.build import load_scene
from tests.conftest import SCENES

SIZE = 256


@pytest.fixture(scope="module")
def app_and_renderer(gl_window):
    from engine.ecs.runtime import make_app
    from engine.gl.systems import add_gl_systems

    scene = load_scene(SCENES / "makehuman.yaml")
    app = make_app(scene)
    renderer = add_gl_systems(app)
    yield app, scene
    app.stop()
    renderer.delete()


def render(app, **values) -> np.ndarray:
    from engine.ecs.world import reset, set_contraction
    from engine.gl.offscreen import render_offscreen

    reset()
    for name, value in values.items():
        set_contraction(name, value)
    return render_offscreen(app, SIZE, SIZE, samples=0)[..., :3].astype(np.int16)


def screen_box(app, scene, zone: str, margin: int) -> tuple[slice, slice]:
    """Pixel rows/cols covered by the zone's outline, projected with the render camera, plus a margin."""
    from engine.ecs.components import SceneState
    from engine.ecs.world import camera

    spec = scene.spec.deformer(zone)
    poly = spec.kind.outline(spec.params, app.get(SceneState).context)
    cam = camera()
    clip = (cam.projection(1.0) @ cam.view() @ np.c_[poly, np.ones(len(poly))].T).T
    ndc = clip[:, :2] / clip[:, 3:4]
    cols = (ndc[:, 0] + 1) / 2 * SIZE
    rows = (1 - ndc[:, 1]) / 2 * SIZE
    return (slice(max(int(rows.min()) - margin, 0), int(rows.max()) + margin),
            slice(max(int(cols.min()) - margin, 0), int(cols.max()) + margin))


@pytest.mark.parametrize(("zone", "value"), [("brow_R", 0.5), ("brow_L", -0.5), ("lip_corner_L", 0.3)])
def test_image_changes_only_around_the_moving_zone(app_and_renderer, zone, value):
    from engine.ecs.components import RenderSettings

    app, scene = app_and_renderer
    settings = app.get(RenderSettings)
    settings.shadows = False  # what the zone moves, not where its shadow falls (the lip's reaches the neck)
    try:
        neutral = render(app)
        moved = render(app, **{zone: value})
    finally:
        settings.shadows = True
    diff = np.abs(moved - neutral).max(axis=2)
    rows, cols = screen_box(app, scene, zone, margin=6)
    inside = diff[rows, cols]
    outside = diff.copy()
    outside[rows, cols] = 0
    # > 6, not more: a zone that does not crease changes the shading gently (a fold made > 12 easy)
    assert (inside > 6).sum() > 40, f"{zone} at {value} should visibly change its region"
    assert (outside > 12).sum() == 0, f"{zone} changed pixels outside its region"


def test_reset_renders_the_neutral_image_exactly(app_and_renderer):
    app, _ = app_and_renderer
    neutral = render(app)
    render(app, brow_R=0.5, lip_corner_R=0.3)
    assert np.array_equal(render(app), neutral)


def test_wireframe_and_clay_modes_differ_from_textured(app_and_renderer):
    from engine.ecs.components import RenderSettings

    app, _ = app_and_renderer
    settings = app.get(RenderSettings)
    textured = render(app)
    settings.mode = "wireframe"
    wire = render(app)
    settings.mode = "clay"
    clay = render(app)
    settings.mode = "textured"
    # Wireframe draws dark edge lines over a clay surface: many near-black pixels on the head.
    head = np.abs(textured - textured[0, 0]).max(axis=2) > 10
    assert head.mean() > 0.2
    assert (wire.max(axis=2)[head] < 60).mean() > 0.1
    assert (textured.max(axis=2)[head] < 60).mean() < 0.05
    assert np.abs(clay - textured).max() > 30


def test_zone_overlays_tint_their_regions(app_and_renderer):
    from engine.ecs.components import RenderSettings

    app, scene = app_and_renderer
    settings = app.get(RenderSettings)
    plain = render(app)
    settings.show_zones = True
    shown = render(app)
    settings.show_zones = False
    rows, cols = screen_box(app, scene, "brow_R", margin=-3)
    region = shown[rows, cols] - plain[rows, cols]
    # brow_R is the first zone: overlay colour (0.95, 0.35, 0.25) pushes red up relative to blue.
    assert (region[..., 0] - region[..., 2]).mean() > 15


def test_selected_vertices_show_as_points_inside_the_zone(app_and_renderer):
    """L in the editor: the zone in use shows its selected vertices (yellow points), and only there."""
    from engine.ecs.components import RenderSettings

    app, scene = app_and_renderer
    settings = app.get(RenderSettings)
    plain = render(app)
    settings.highlight, settings.show_selection = "lip_corner_R", True
    shown = render(app)
    settings.highlight, settings.show_selection = None, False
    yellow = (shown[..., 0] > 200) & (shown[..., 1] > 170) & (shown[..., 2] < 90) & (np.abs(shown - plain).max(2) > 40)
    rows, cols = screen_box(app, scene, "lip_corner_R", margin=4)
    inside = yellow[rows, cols].sum()
    assert inside > 30
    assert yellow.sum() == inside
