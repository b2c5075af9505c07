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


def test_the_message_list_shows_recent_messages_and_scrolls():
    from game.hud import MESSAGE_LINES, message_lines

    messages = [f"message {i}" for i in range(1, 21)]
    latest = message_lines(messages)
    assert f"messages {21 - MESSAGE_LINES}-20 of 20" in latest[1] and latest[-1] == "! message 20"
    assert sum(line.startswith("! ") for line in latest) == MESSAGE_LINES
    older = message_lines(messages, scroll=10)
    assert older[-1] == "! message 10" and "messages 5-10 of 20" in older[1]
    assert message_lines(messages, scroll=99)[-1] == "! message 1", "scrolling stops at the oldest"
    assert message_lines([]) == []


def test_the_key_help_names_every_key_the_editor_binds():
    """Every reserved key appears in the HUD's help under its label, and the help names no key that is not bound."""
    from game.hud import help_lines
    from game.keymap import BUILTIN_KEYS, HELP, KEY_GROUPS, PRESETS, reserved

    text = " ".join(help_lines(7))
    spoken = {"HOME": "Home", "PERIOD": ".", "BACKSPACE": "Bksp", "TAB": "Tab", "PGUP/PGDN": "PgUp/PgDn",
              "1-9": "1-7 presets", "C": "C/V/B", "V": "C/V/B", "B": "C/V/B", "N": "N/M", "M": "N/M"}
    for label in BUILTIN_KEYS:
        assert spoken.get(label, label) in text, f"the help does not mention {label}"
    keys = set(reserved()) | {"ESCAPE"}
    words = {"C/V/B": ["C", "V", "B"], "N/M": ["N", "M"], ".": ["PERIOD"], "Home": ["HOME"], "Esc": ["ESCAPE"],
             "Tab/Up/Down": KEY_GROUPS["TAB"], "PgUp/PgDn": KEY_GROUPS["PGUP/PGDN"], "Bksp": ["BACKSPACE"],
             "/": ["SLASH"], "[/]": KEY_GROUPS["[/]"], "-/=": KEY_GROUPS["-/="], PRESETS: KEY_GROUPS["1-9"]}
    for group in HELP:
        for label, _ in group:
            if label.endswith(":"):  # mouse: / panel: describe buttons, not keys
                continue
            assert set(words.get(label, [label])) <= keys, f"the help names {label}, which nothing binds"
