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
