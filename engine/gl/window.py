"""What an interactive program needs from pyglet's window layer, so that only engine/gl imports pyglet: key and
mouse names, the event loop, closing safely from a handler, a text panel drawn over the scene."""

from __future__ import annotations

from typing import Any

import pyglet
from pyglet import gl
from pyglet.window import key, mouse

EVENT_HANDLED = pyglet.event.EVENT_HANDLED
ESCAPE = key.ESCAPE
LEFT, MIDDLE, RIGHT = mouse.LEFT, mouse.MIDDLE, mouse.RIGHT


def key_name(symbol: int) -> str:
    """pyglet's symbol name, digits without their underscore ('_1' -> '1'), as scenes write keys."""
    name = key.symbol_string(symbol)
    return name[1:] if name.startswith("_") and name[1:].isdigit() else name


def run(interval: float) -> None:
    """The event loop, drawing every window ``interval`` seconds, until the last window closes."""
    pyglet.app.run(interval)


def close_soon(window: Any) -> None:
    """Close after the current event: closing inside a handler would change pyglet's window set while it
    iterates over it."""
    pyglet.clock.schedule_once(lambda _dt: window.close(), 0)


def target_window(width: int, height: int) -> None:
    """Draw into the window itself (not an offscreen framebuffer), over all of it."""
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    gl.glViewport(0, 0, width, height)


def overlay_pass(width: int, height: int) -> None:
    """2D drawing on top of the rendered scene: the whole window, no depth test."""
    gl.glViewport(0, 0, width, height)
    gl.glDisable(gl.GL_DEPTH_TEST)


class TextPanel:
    """Monospaced lines in a translucent box at the window's top left; relaid out only when the text changes."""

    def __init__(self, window: Any) -> None:
        self.window = window
        self.batch = pyglet.graphics.Batch()
        self.background = pyglet.shapes.Rectangle(8, 8, 10, 10, color=(12, 14, 18, 150), batch=self.batch)
        self.label = pyglet.text.Label("", font_name=("DejaVu Sans Mono", "Monospace", "Courier New"),
                                       font_size=9, multiline=True, width=400, x=16, y=0,
                                       anchor_y="top", color=(235, 235, 235, 255), batch=self.batch)
        self._text = ""

    def update(self, lines: list[str]) -> None:
        text = "\n".join(lines)
        if text != self._text:
            self._text = text
            self.label.text = text
        height = self.window.height
        self.label.y = height - 14
        self.background.x, self.background.y = 8, height - 20 - self.label.content_height
        self.background.width = min(self.label.content_width + 18, self.window.width - 16)
        self.background.height = self.label.content_height + 12

    def draw(self) -> None:
        self.batch.draw()
