"""The heads-up display: each zone's value with its keys, the editor keys, frame rate and messages."""

from __future__ import annotations

import textwrap

import pyglet

from engine.components import RenderSettings
from engine.scene import DeformerSpec
from game.keymap import BUILTIN_KEYS


def bar(value: float, low: float, high: float, width: int = 10) -> str:
    """A text gauge, centred on zero when the range spans it."""
    span = high - low
    filled = round((value - low) / span * width) if span > 0 else 0
    return "[" + "#" * filled + "." * (width - filled) + "]"


def wrap(text: str, width: int = 86) -> list[str]:
    return textwrap.wrap(text, width, subsequent_indent="  ") or [""]


class Hud:
    def __init__(self, window: pyglet.window.Window) -> None:
        self.window = window
        self.visible = True
        self.batch = pyglet.graphics.Batch()
        self.background = pyglet.shapes.Rectangle(8, 8, 10, 10, color=(12, 14, 18, 170), batch=self.batch)
        self.label = pyglet.text.Label("", font_name=("DejaVu Sans Mono", "Monospace", "Courier New"),
                                       font_size=10, multiline=True, width=520, x=16, y=0,
                                       anchor_y="top", color=(235, 235, 235, 255), batch=self.batch)
        self._text = ""

    def update(self, deformers: list[tuple[DeformerSpec, float]], fps: float, settings: RenderSettings,
               messages: list[str], error: str | None = None, plugin_keys: dict[str, str] | None = None) -> None:
        lines = [f"mimika  {fps:5.1f} fps  mode {settings.mode}  zones {'on' if settings.show_zones else 'off'}"]
        if error:
            lines += ["", "SCENE ERROR (the running scene is kept until the file is fixed):", *wrap(error)]
        lines.append("")
        for spec, value in deformers:
            keys = f"{spec.increase or '-'}/{spec.decrease or '-'}"
            mark = "*" if spec.name == settings.highlight else " "
            lines.append(f"{keys:<5}{mark}{spec.name:<18} {value:+.2f} {bar(value, *spec.range)}")
        lines.append("")
        lines += [f"{key:<5} {action}" for key, action in BUILTIN_KEYS.items()]
        lines += [f"{key:<5} {action}" for key, action in (plugin_keys or {}).items()]
        lines.append("Esc   quit   mouse: left rotate, right/wheel zoom, middle pan")
        if messages:
            lines.append("")
        for message in messages[-4:]:
            lines += wrap(f"! {message}")
        text = "\n".join(lines)
        if text != self._text:
            self._text = text
            self.label.text = text
        height = self.window.height
        self.label.y = height - 16
        self.background.x, self.background.y = 8, height - 24 - self.label.content_height
        self.background.width = min(self.label.content_width + 20, self.window.width - 16)
        self.background.height = self.label.content_height + 16

    def draw(self) -> None:
        if self.visible:
            self.batch.draw()
