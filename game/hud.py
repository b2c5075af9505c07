"""The heads-up display: the keyed zones/muscles with their values, whatever else is moving, the presets, the
editor keys, frame rate and messages — short enough not to cover the face."""

from __future__ import annotations

import textwrap

from engine.ecs.components import RenderSettings
from engine.scene.spec import DeformerSpec

MAX_UNKEYED = 8  # muscles without keys are listed only while they move, at most this many
HELP = [
    "X reset  P screenshot  C/V/B wire/textured/clay",
    "N/M zones on/off  L vertices of the zone in use",
    "{presets} (0 neutral, -/= intensity)  F5 save face",
    "H hide help  Home camera  . frame zone  Esc quit",
    "mouse: left rotate, right/wheel zoom, middle pan",
]


def bar(value: float, low: float, high: float, width: int = 10) -> str:
    """A text gauge of where the value sits in its range."""
    span = high - low
    filled = round((value - low) / span * width) if span > 0 else 0
    return "[" + "#" * filled + "." * (width - filled) + "]"


def wrap(text: str, width: int = 52) -> list[str]:
    return textwrap.wrap(text, width, subsequent_indent="  ") or [""]


def hud_lines(deformers: list[tuple[DeformerSpec, float]], fps: float, settings: RenderSettings,
              messages: list[str], error: str | None = None, plugin_keys: dict[str, str] | None = None,
              presets: list[str] | None = None, intensity: float = 1.0) -> list[str]:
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
        lines.append(f"{keys:<4}{mark}{spec.name[:16]:<16} {value:+.2f} {bar(value, *spec.range)}")
    for spec, value in unkeyed[:MAX_UNKEYED]:
        lines.append(f"     {spec.name[:16]:<16} {value:+.2f} {bar(value, *spec.range)}")
    if len(unkeyed) > MAX_UNKEYED:
        lines.append(f"     … {len(unkeyed) - MAX_UNKEYED} more moving")
    if presets:
        lines.append("")
        listed = "  ".join(f"{i + 1} {name}" for i, name in enumerate(presets))
        lines += wrap(f"presets ({intensity:.2f}): {listed}")
    lines.append("")
    keys = f"1-{len(presets)} presets" if presets and len(presets) > 1 else "1 preset" if presets else "no presets"
    lines += [line.format(presets=keys) for line in HELP]
    lines += [f"{key:<4} {action}"[:52] for key, action in (plugin_keys or {}).items()]
    if messages:
        lines.append("")
    for message in messages[-3:]:
        lines += wrap(f"! {message}")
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
