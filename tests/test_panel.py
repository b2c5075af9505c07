"""The editor's control panel model (game.panel) and zone drawing's picking and YAML append (game.zone_draw*),
on the bundled scene without a window; tests/test_editor.py drives the same through the real window."""

from __future__ import annotations

import numpy as np
import pytest

from engine.core.errors import SceneError
from engine.ecs.runtime import make_app
from engine.ecs.world import camera, contraction, deformers
from engine.scene.build import load_scene
from game import DEFAULT_SCENE
from game.keymap import reserved
from game.panel import BAR_COLUMNS, ControlPanel, first_match, row_text
from game.panel_view import PANEL_WIDTH
from game.zone_draw import ZoneDrawing, project
from game.zone_draw_save import append_zone, free_key_pair, fresh_name
from game.zone_pick import front_most, pick, pixel_ray
from tests.helpers import grid_scene


@pytest.fixture(scope="module")
def scene():
    return load_scene(DEFAULT_SCENE, reserved())


@pytest.fixture
def panel(scene):
    make_app(scene)
    model = ControlPanel()
    model.sync(scene.spec.facs)
    return model


def test_every_zone_muscle_au_and_expression_is_a_control(panel, scene):
    facs = scene.spec.facs
    names = [c.name for c in panel.controls]
    assert names[:len(deformers())] == [d.spec.name for d in deformers()]
    for au_name, au in facs.action_units.items():
        assert au_name in names
        for side in au.sides:
            assert au_name + side in names
    assert set(facs.expressions) <= set(names)
    assert len(names) == len(set(names)), "one control per name"


def test_au_controls_drive_their_muscles_through_the_facs_library(panel, scene):
    facs = scene.spec.facs
    panel.select("AU12")
    panel.set(panel.current(), 1.0)
    wanted = facs.resolve({"AU12": 1.0})
    assert wanted, "AU12 moves muscles"
    for name, value in wanted.items():
        con = contraction(name)
        assert con.value == pytest.approx(min(con.high, max(con.low, value)))
    panel.zero()
    assert all(abs(contraction(name).value) < 1e-9 for name in wanted)
    panel.select("AU12R")
    panel.hold(True, False, 0.5)  # PageUp held for half a second at the AU rate
    right = facs.resolve({"AU12R": 0.5})
    assert {n for n, v in right.items() if abs(v) > 1e-9} == {n for n in wanted if n.endswith("_R")}
    assert all(abs(contraction(n).value) < 1e-9 for n in wanted if n.endswith("_L")), "only the right side"


def test_deformer_controls_set_directly_within_their_range(panel):
    control = panel.controls[0]
    panel.set(control, 99.0)
    assert contraction(control.name).value == control.high
    panel.move(-1)
    assert panel.selected == len(panel.controls) - 1, "Shift+Tab wraps around"
    panel.move(1)
    panel.wheel(-1.0)
    assert contraction(control.name).value == pytest.approx(control.high - 0.05 * (control.high - control.low))


def test_filter_selects_the_best_match(panel):
    assert first_match(panel.controls, "au12").name == "AU12"
    assert first_match(panel.controls, "zygomatic_major").name.startswith("zygomatic_major")
    assert first_match(panel.controls, "nothing like it") is None
    panel.open_filter()
    panel.type("AU1")
    panel.type("2")
    lines, _, _ = panel.rows(30)
    assert lines[0].startswith("/AU12_") and "AU12" in lines[0]
    assert panel.accept().name == "AU12" and panel.filter is None
    lines, selected, owners = panel.rows(30)
    assert lines[selected].startswith(">AU12 ") and owners[selected] == panel.selected
    panel.open_filter()
    panel.type("zzz")
    assert panel.filter_line() == "/zzz_  (no match)" and panel.accept() is None and panel.filter is None
    assert panel.current().name == "AU12", "no match keeps the selection"


def test_rows_fit_and_the_gauge_sits_where_the_mouse_sets_it(panel):
    lines, selected, owners = panel.rows(20)
    assert len(lines) <= 20 and len(owners) == len(lines) and selected is not None
    text = row_text(panel.controls[0], 0.0, False)
    left, right = BAR_COLUMNS
    assert text[left] == "[" and text[right] == "]"


def test_the_panel_never_covers_the_face_at_1280x720(scene):
    from game.panel_view import panel_fits

    assert panel_fits(1280, 720) and not panel_fits(640, 480), "drawn at 1280×720, left out where it would cover"
    make_app(scene)
    mesh = scene.mesh
    drawn = mesh.positions_of([g.part for g in mesh.groups])
    pixels = project(mesh.rest[drawn], camera(), 1280, 720)
    assert np.nanmax(pixels[:, 0]) < 1280 - PANEL_WIDTH - 8 - 20, "the head ends left of the panel"


def test_a_click_picks_the_front_most_surface(tmp_path):
    path = grid_scene(tmp_path)
    grid = load_scene(path)
    make_app(grid)
    mesh = grid.mesh
    origin, direction = np.array([0.1, 0.2, 5.0]), np.array([0.0, 0.0, -1.0])
    point = pick(mesh.rest, mesh.triangles, origin, direction)
    assert point is not None and point[2] > 0.0, "the front sheet (z > 0), not the back one at z = -1"
    assert pick(mesh.rest, mesh.triangles, np.array([5.0, 5.0, 5.0]), direction) is None
    back = mesh.positions_of(["back"])[:5]
    front = mesh.positions_of(["front"])[:5]
    seen = front_most(mesh.rest[np.r_[front, back]], mesh.frame, mesh.rest, mesh.triangles, 1e-3)
    assert seen[:5].all() and not seen[5:].any(), "the back sheet is covered by the front one"
    origin, direction = pixel_ray(320, 240, 640, 480, camera().view(), camera().projection(640 / 480))
    assert np.allclose(origin + direction * np.dot(camera().target - origin, direction), camera().target), \
        "the middle pixel looks at the camera's target"


def test_four_clicks_make_a_rectangle_appended_to_the_yaml(tmp_path):
    text = grid_scene(tmp_path).read_text().replace("zones:\n", "# my zones\nzones:\n", 1) + "# the end\n"
    path = tmp_path / "scene.yaml"
    path.write_text(text)
    grid = load_scene(path, reserved())
    make_app(grid)
    drawing = ZoneDrawing()
    drawing.start()
    cam = camera()
    centre = project(np.array([[0.0, 0.0, 0.3]]), cam, 640, 480)[0]
    for dx, dy in ((-30, -30), (30, -30), (30, 30), (-30, 30)):
        assert drawing.click(centre[0] + dx, centre[1] + dy, 640, 480, cam, grid.mesh.rest, grid.context,
                             grid.mesh.triangles)
    assert drawing.selection is not None and len(drawing.selection.index) > 3
    expected = drawing.selection.index.copy()
    name = drawing.finish(path, [d.spec.name for d in deformers()], ["Q", "A", "R", "F"])
    assert name == "drawn_1" and not drawing.active
    saved = path.read_text()
    assert saved.startswith(text.split("  - name: overlap")[0]), "everything before stays as it was"
    assert "# my zones" in saved and saved.endswith("# the end\n")
    assert "  - name: drawn_1\n    shape: rectangle\n" in saved and "keys: {increase: U, decrease: J}" in saved
    again = load_scene(path, reserved())
    basis = next(b for d, b in zip(again.spec.deformers, again.bases, strict=True) if d.name == "drawn_1")
    assert set(basis.index) == set(expected), "the saved zone selects what was shown while drawing"


def test_zone_append_layouts(tmp_path):
    assert fresh_name(["drawn_1", "brow"]) == "drawn_2"
    assert free_key_pair(["U", "I"]) == ("O", "SEMICOLON")
    bare = tmp_path / "bare.yaml"
    bare.write_text("mesh:\n  obj: x.obj\n")
    append_zone(bare, "z", "triangle", [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    assert bare.read_text() == ("mesh:\n  obj: x.obj\n\nzones:\n  - name: z\n    shape: triangle\n"
                                "    corners: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n")
    empty = tmp_path / "empty.yaml"
    empty.write_text("mesh:\n  obj: x.obj\nzones: []\nmuscles: []\n")
    append_zone(empty, "z", "triangle", [(0, 0, 0), (1, 0, 0), (0, 1, 0)], 0.5, ("U", "J"))
    assert empty.read_text().splitlines()[2:5] == ["zones:", "  - name: z", "    shape: triangle"]
    assert "depth_pad: 0.5" in empty.read_text() and empty.read_text().endswith("muscles: []\n")
    flow = tmp_path / "flow.yaml"
    flow.write_text("zones: [{name: a, shape: triangle}]\n")
    with pytest.raises(SceneError, match="flow list"):
        append_zone(flow, "z", "triangle", [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    assert flow.read_text() == "zones: [{name: a, shape: triangle}]\n", "a file it cannot edit is left alone"


def test_the_panel_draws_over_the_rendered_face(gl_window, scene):
    """Real GL (headless EGL): after the renderer drew the head, the panel's box and text appear at the right edge
    and the face stays clear. Catches a 3D pass that leaves pyglet's 2D state unusable (a uniform buffer bound
    at pyglet's WindowBlock binding made every 2D shape collapse to a point)."""
    from pyglet import gl

    from engine.gl.context import create_window
    from engine.gl.framebuffer import Offscreen
    from engine.gl.systems import add_gl_systems
    from engine.gl.window import overlay_pass
    from game.panel_view import PanelView

    window = create_window(1280, 720, visible=False, samples=0)
    try:
        app = make_app(scene)
        add_gl_systems(app)
        from engine.ecs.components import Viewport

        app.insert(Viewport(1280, 720))
        panel = PanelView(window, app)
        target = Offscreen(1280, 720, samples=0)
        frames = []
        for with_panel in (False, True):
            target.bind()
            app.step(0.0)
            overlay_pass(1280, 720)
            if with_panel:
                panel.update(set(), 0.0)
                panel.draw()
            gl.glFinish()
            frames.append(target.read()[..., :3].astype(np.int16))
        target.delete()
        # the mouse on the drawn rows: a click on the gauge's right end sets the maximum, a second click soon
        # after (a double-click) zeroes, the wheel nudges by 5% of the range
        row = panel._owners.index(0)  # the first control: brow_R
        view = panel.view
        y = window.height - 14 - (row + 0.5) * view.row_height
        right_end = view.left() + 8 + (BAR_COLUMNS[1] + 0.5) * view.char_width  # on the ']'
        first = panel.model.controls[0]
        assert panel.press(right_end, y) and contraction(first.name).value == first.high
        panel.release()
        assert panel.press(right_end, y) and contraction(first.name).value == 0.0, "double-click zeroes"
        assert panel.scroll(right_end, y, 2.0)
        assert contraction(first.name).value == pytest.approx(0.1 * (first.high - first.low))
        assert not panel.press(640, 360), "a click on the face is not the panel's"
    finally:
        window.close()
    changed = np.abs(frames[1] - frames[0]).max(axis=2) > 40
    rows, cols = np.nonzero(changed)
    assert changed.sum() > 2000, "the panel's box and text must be drawn"
    assert cols.min() >= 1280 - PANEL_WIDTH - 8, "only at the right edge: the face stays clear"
    assert rows.max() - rows.min() > 400, "its rows run down the window"
