"""The HUD's text says what is really bound."""

from __future__ import annotations

from engine.ecs.components import RenderSettings
from game.hud import hud_lines


def test_preset_keys_are_counted_not_assumed():
    seven = hud_lines([], 60.0, RenderSettings(), [], presets=["a", "b", "c", "d", "e", "f", "g"])
    assert any(line.startswith("1-7 presets") for line in seven)
    assert not any("1-9" in line for line in seven)
    none = hud_lines([], 60.0, RenderSettings(), [], presets=[])
    assert any(line.startswith("no presets") for line in none)


def test_period_frames_what_is_in_use():
    import numpy as np

    from engine.geometry.camera import OrbitCamera
    from game.editor import frame_on

    cam = OrbitCamera(np.eye(3), np.zeros(3), 30.0, 0.0, 0.0, 1.6, 30.0)
    points = np.array([[2.0, 5.0, 9.0], [4.0, 6.0, 10.0]])
    frame_on(cam, points)
    assert np.allclose(cam.target, [3.0, 5.5, 9.5])
    assert cam.distance < 0.5, "a brow-sized zone is seen from close up"
    half_view = cam.distance * cam.size * np.tan(np.radians(cam.fov) / 2)
    assert half_view > 0.5 * np.linalg.norm(points[1] - points[0]), "and it fits"
