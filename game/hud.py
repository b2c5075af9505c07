"""The heads-up display: the keyed zones/muscles with their values, whatever else is moving, the presets, the
editor keys, frame rate and messages — short enough not to cover the face."""

from __future__ import annotations

import textwrap

from engine.ecs.components import RenderSettings
from engine.scene.spec import DeformerSpec
from game.keymap import HELP, PRESETS

MAX_UNKEYED = 8  # muscles without keys are listed only while they move, at most this many
MESSAGE_LINES = 6  # the message list shows this many recent messages; [ and ] scroll through older ones
HELP_WIDTH = 52


def bar(value: float, low: float, high: float, width: int = 10) -> str:
    """A text gauge of where the value sits in its range."""
    span = high - low
    filled = round((value - low) / span * width) if span > 0 else 0
    return "[" + "#" * filled + "." * (width - filled) + "]"


def wrap(text: str, width: int = 52) -> list[str]:
    return textwrap.wrap(text, width, subsequent_indent="  ") or [""]


def help_lines(presets: int) -> list[str]:
    """The key help from game.keymap.HELP, the preset keys counted (1-7 for seven presets)."""
    out = []
    for group in HELP:
        parts = []
        for key, action in group:
            if key == PRESETS:
                parts.append(f"1-{presets} presets" if presets > 1 else "1 preset" if presets else "no presets")
            else:
                parts.append(f"{key} {action}")
        out += wrap("  ".join(parts), HELP_WIDTH)
    return out


def message_lines(messages: list[str], scroll: int = 0) -> list[str]:
    """The most recent MESSAGE_LINES messages, or older ones ``scroll`` messages back, with where it is."""
    if not messages:
        return []
    scroll = max(0, min(scroll, len(messages) - 1))
    end = len(messages) - scroll
    shown = messages[max(0, end - MESSAGE_LINES):end]
    first = end - len(shown) + 1
    head = f"messages {first}-{end} of {len(messages)}" + ("  ([ older, ] newer)" if len(messages) > len(shown)
                                                           else "")
    out = ["", head]
    for message in shown:
        out += wrap(f"! {message}")
    return out


def hud_lines(deformers: list[tuple[DeformerSpec, float]], fps: float, settings: RenderSettings,
              messages: list[str], error: str | None = None, plugin_keys: dict[str, str] | None = None,
              presets: list[str] | None = None, intensity: float = 1.0, scroll: int = 0,
              control: list[str] | None = None) -> list[str]:
    """``control``: the panel's selected control (and filter), shown here when the window is too narrow for it."""
    lines = [f"mimika  {fps:5.1f} fps  {settings.mode}  zones {'on' if settings.show_zones else 'off'}"]
    if error:
        lines += ["", "SCENE ERROR (running scene kept):", *wrap(error)]
    lines.append("")
    unkeyed = []
    for spec, value in deformers:
        if not (spec.increase or spec.decrease):
            if abs(value) > 1e-6:
                unkeyed.append((spec, value))
            continue
        keys = f"{spec.increase or '-'}/{spec.decrease or '-'}"
        mark = "*" if spec.name == settings.highlight else " "
        lines.append(f"{keys:<4}{mark}{spec.name[:20]:<20} {value:+.2f} {bar(value, *spec.range)}")
    for spec, value in unkeyed[:MAX_UNKEYED]:
        lines.append(f"     {spec.name[:20]:<20} {value:+.2f} {bar(value, *spec.range)}")
    if len(unkeyed) > MAX_UNKEYED:
        lines.append(f"     … {len(unkeyed) - MAX_UNKEYED} more moving")
    if presets:
        lines.append("")
        listed = "  ".join(f"{i + 1} {name}" for i, name in enumerate(presets))
        lines += wrap(f"presets ({intensity:.2f}): {listed}")
    if control:
        lines += ["", "control panel (needs a wider window):", *control]
    lines.append("")
    lines += help_lines(len(presets or []))
    lines += [f"{key:<4} {action}"[:HELP_WIDTH] for key, action in (plugin_keys or {}).items()]
    lines += message_lines(messages, scroll)
    return lines


class Hud:
    """The HUD's lines in a text panel over the window; hidden with H."""

    def __init__(self, window) -> None:
        from engine.gl.window import TextPanel

        self.panel = TextPanel(window)
        self.visible = True

    def update(self, lines: list[str]) -> None:
        self.panel.update(lines)

    def draw(self) -> None:
        if self.visible:
            self.panel.draw()
