"""The control panel in the window: game.panel's model drawn by engine.gl.window.ListPanel at the right edge, and
the keys and mouse that drive it. Handlers return True when the event was the panel's (nothing else sees it)."""

from __future__ import annotations

import time
from typing import Any

from engine.ecs.app import App
from engine.ecs.components import RenderSettings, SceneState
from engine.face.facs import Facs
from game.panel import BAR_COLUMNS, ControlPanel, row_text

DOUBLE_CLICK = 0.35  # seconds between two clicks on one row that zero it
PANEL_WIDTH = 312  # pixels: at 1280×720 the bundled head spans x 452-828, the panel starts at 960
FACE_HALF_WIDTH = 0.3  # of the window height: the head's half width at the default view, with a margin


def panel_fits(width: int, height: int) -> bool:
    """Whether the panel at the right edge leaves the face (in the middle) clear: at 1280×720 it does, at
    640×480 it would cover the right cheek, so there the panel is not drawn (its keys still work and the HUD
    shows the selected control)."""
    return width - PANEL_WIDTH - 16 >= width / 2 + FACE_HALF_WIDTH * height


class PanelView:
    def __init__(self, window: Any, app: App) -> None:
        from engine.gl.window import ListPanel

        self.app = app
        self.model = ControlPanel()
        self.view = ListPanel(window, PANEL_WIDTH)
        self.visible = True  # with the HUD (H)
        self.window = window
        self._last_click: tuple[float, int | None] = (0.0, None)
        self._dragging = False
        self._owners: list[int | None] = []

    @property
    def facs(self) -> Facs:
        return self.app.get(SceneState).scene.spec.facs

    @property
    def typing(self) -> bool:
        """While the filter is open every key types into it."""
        return self.model.filter is not None

    def _selected(self) -> None:
        """The control chosen: a zone or muscle becomes the one in use (L shows its vertices, . frames it)."""
        control = self.model.current()
        if control is not None and control.term is None:
            self.app.get(RenderSettings).highlight = control.name

    # -- keyboard -------------------------------------------------------------------------------------------
    def key(self, name: str, shift: bool) -> bool:
        model = self.model
        if self.typing:
            if name in ("RETURN", "ENTER"):
                found = model.accept()
                self.app.report(f"selected {found.name}" if found else "no control matches the filter")
                self._selected()
            elif name == "ESCAPE":
                model.close_filter()
            elif name == "BACKSPACE":
                model.erase()
            return True  # text arrives through text()
        if name == "SLASH":
            model.open_filter()
        elif name in ("TAB", "DOWN", "UP"):
            model.move(-1 if name == "UP" or (name == "TAB" and shift) else 1)
            self._selected()
        elif name == "BACKSPACE":
            model.zero()
        elif name in ("PAGEUP", "PAGEDOWN"):
            model.wheel(1.0 if name == "PAGEUP" else -1.0)  # a tap always moves it, however slow the frames;
        else:  # held, update() keeps it moving at its rate
            return False
        return True

    def text(self, text: str) -> None:
        if self.typing and not (text == "/" and not self.model.filter):  # the '/' that opened the filter
            self.model.type(text)

    def update(self, held: set[str], dt: float) -> None:
        self.model.sync(self.facs)
        if not self.typing:
            self.model.hold("PAGEUP" in held, "PAGEDOWN" in held, dt)

    def forget_terms(self) -> None:
        self.model.forget_terms()

    # -- mouse ----------------------------------------------------------------------------------------------
    @property
    def shown(self) -> bool:
        return self.visible and panel_fits(self.window.width, self.window.height)

    def summary(self) -> list[str]:
        """For the HUD while the panel is not drawn (a narrow window): the filter and the selected control."""
        if not self.visible or self.shown:
            return []
        control = self.model.current()
        lines = [self.model.filter_line()] if self.typing else []
        return lines + ([row_text(control, self.model.value(control), True)] if control is not None else [])

    def press(self, x: float, y: float) -> bool:
        if not self.shown or not self.view.contains(x, y):
            return False
        index = self._control_at(y)
        if index is None:
            return True
        now = time.perf_counter()
        then, last = self._last_click
        self._last_click = (now, index)
        self.model.selected = index
        self._selected()
        if last == index and now - then < DOUBLE_CLICK:
            self.model.zero()
        else:
            self._dragging = self._set_from_x(x)
        return True

    def drag(self, x: float, y: float) -> bool:
        if self._dragging:
            self._set_from_x(x, clamp=True)
            return True
        return self.shown and self.view.contains(x, y)

    def release(self) -> None:
        self._dragging = False

    def scroll(self, x: float, y: float, notches: float) -> bool:
        if not self.shown or not self.view.contains(x, y):
            return False
        index = self._control_at(y)
        if index is not None:
            self.model.selected = index
            self._selected()
        self.model.wheel(notches)
        return True

    def _control_at(self, y: float) -> int | None:
        row = self.view.row_at(y)
        return self._owners[row] if row is not None and row < len(self._owners) else None

    def _set_from_x(self, x: float, clamp: bool = False) -> bool:
        """A click or drag on the gauge sets the value where it points; True when it was on the gauge."""
        left, right = BAR_COLUMNS
        column = self.view.column_at(x)
        if not clamp and not left <= column <= right + 1:
            return False
        # the gauge's characters stand for the centres of their steps: '[' is the low end, ']' the high end
        fraction = min(1.0, max(0.0, (column - left - 0.5) / (right - left - 1)))
        control = self.model.current()
        if control is not None:
            self.model.set(control, control.low + fraction * (control.high - control.low))
        return True

    # -- drawing --------------------------------------------------------------------------------------------
    def draw(self) -> None:
        if not self.shown:
            return
        lines, selected, self._owners = self.model.rows(self.view.rows_that_fit())
        self.view.update(lines, selected)
        self.view.draw()
