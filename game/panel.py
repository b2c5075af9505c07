"""The control panel's model: every zone, muscle, action unit (with its R/L halves) and expression of the scene as
one list of controls with a value and a range, a selection, a typed filter, and the text the window shows.

Zones and muscles are set directly. Action units and expressions are FACS terms: the panel keeps a value per
term and moves the muscles by what ``Facs.resolve`` of all term values changed, so a held brow key and AU12 add
up. No GL here: the window draws ``rows()`` (engine.gl.window.ListPanel)."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from engine.ecs.world import contraction, deformers
from engine.face.facs import EXPRESSION_PREFIX, SIDES, Facs
from game.hud import bar

TERM_RATE = 1.0  # contraction per second for a held PageUp/PageDown on an AU or expression
TERM_RANGE = (0.0, 1.0)
WHEEL_STEP = 0.05  # fraction of a control's range per mouse-wheel notch or PageUp/PageDown press
WIDTH = 40  # characters per row
NAME_WIDTH = 20


@dataclass(frozen=True)
class Control:
    name: str  # what the filter matches and the row shows: a deformer name, AU12, AU12L, or an expression
    group: str  # heading it is listed under
    low: float
    high: float
    rate: float
    term: str | None = None  # the FACS term it drives (None: a zone/muscle set directly)
    title: str = ""


def scene_controls(facs: Facs) -> list[Control]:
    """Zones, muscles (in scene order, grouped by section), then action units with their sides, then expressions."""
    groups: dict[str, list[Control]] = {}
    for d in deformers():
        spec = d.spec
        groups.setdefault(spec.kind.section.name, []).append(Control(spec.name, spec.kind.section.name,
                                                                     *spec.range, spec.rate))
    out = [c for items in groups.values() for c in items]
    for name, au in facs.action_units.items():
        out.append(Control(name, "action units", *TERM_RANGE, TERM_RATE, name, au.title))
        out += [Control(name + s, "action units", *TERM_RANGE, TERM_RATE, name + s, f"{au.title} ({s})")
                for s in SIDES if s in au.sides]
    out += [Control(name, "expressions", *TERM_RANGE, TERM_RATE, EXPRESSION_PREFIX + name)
            for name in facs.expressions]
    return out


class ControlPanel:
    def __init__(self) -> None:
        self.controls: list[Control] = []
        self.selected = 0
        self.filter: str | None = None  # typed text while the filter is open
        self.terms: dict[str, float] = {}  # FACS term -> value
        self.applied: dict[str, float] = {}  # what the terms added to each deformer
        self.facs: Facs | None = None
        self._key: tuple = ()

    # -- the scene's controls -------------------------------------------------------------------------------
    def sync(self, facs: Facs) -> None:
        """Rebuild the list when the scene changed (a reload); the selection stays on the same name."""
        key = (id(facs), tuple(d.spec.name for d in deformers()))
        if key == self._key:
            return
        self._key = key
        current = self.current()
        self.facs = facs
        self.controls = scene_controls(facs)
        self.terms = {t: v for t, v in self.terms.items() if any(c.term == t for c in self.controls)}
        # what the terms added stays on the muscles a reload kept (their values are kept too)
        self.applied = {n: v for n, v in self.applied.items() if contraction(n) is not None}
        self.selected = 0
        if current is not None:
            self.select(current.name)

    def current(self) -> Control | None:
        return self.controls[self.selected] if self.controls else None

    def select(self, name: str) -> bool:
        index = next((i for i, c in enumerate(self.controls) if c.name == name), None)
        if index is not None:
            self.selected = index
        return index is not None

    def move(self, step: int) -> None:
        if self.controls:
            self.selected = (self.selected + step) % len(self.controls)

    # -- values ---------------------------------------------------------------------------------------------
    def value(self, control: Control) -> float:
        if control.term is not None:
            return self.terms.get(control.term, 0.0)
        con = contraction(control.name)
        return con.value if con is not None else 0.0

    def set(self, control: Control, value: float) -> None:
        value = min(control.high, max(control.low, float(value)))
        if control.term is None:
            con = contraction(control.name)
            if con is not None:
                con.set(value)
            return
        self.terms[control.term] = value
        self._apply_terms()

    def nudge(self, amount: float) -> None:
        """Move the selected control by ``amount`` (in its units)."""
        control = self.current()
        if control is not None:
            self.set(control, self.value(control) + amount)

    def hold(self, raise_held: bool, lower_held: bool, dt: float) -> None:
        """PageUp/PageDown held: the selected control moves at its rate."""
        control = self.current()
        direction = int(raise_held) - int(lower_held)
        if control is not None and direction:
            self.set(control, self.value(control) + direction * control.rate * dt)

    def wheel(self, notches: float) -> None:
        control = self.current()
        if control is not None:
            self.nudge(notches * WHEEL_STEP * (control.high - control.low))

    def zero(self) -> None:
        control = self.current()
        if control is not None:
            self.set(control, 0.0)

    def forget_terms(self) -> None:
        """After the face was reset or replaced (X, 0, a preset): the terms no longer hold the muscles."""
        self.terms, self.applied = {}, {}

    def _apply_terms(self) -> None:
        assert self.facs is not None
        wanted = self.facs.resolve({t: v for t, v in self.terms.items() if v})
        for name in set(wanted) | set(self.applied):
            con = contraction(name)
            if con is not None:
                con.set(con.value + wanted.get(name, 0.0) - self.applied.get(name, 0.0))
        self.applied = wanted

    # -- the filter -----------------------------------------------------------------------------------------
    def open_filter(self) -> None:
        self.filter = ""

    def type(self, text: str) -> None:
        if self.filter is not None:
            self.filter += "".join(ch for ch in text if ch.isprintable())

    def erase(self) -> None:
        if self.filter:
            self.filter = self.filter[:-1]

    def accept(self) -> Control | None:
        """Enter: select the best match (the exact name, else the first starting with it, else containing it)."""
        match = first_match(self.controls, self.filter or "")
        self.filter = None
        if match is not None:
            self.selected = self.controls.index(match)
        return match

    def close_filter(self) -> None:
        self.filter = None

    def filter_line(self) -> str:
        match = first_match(self.controls, self.filter or "")
        return f"/{self.filter}_" + (f"  -> {match.name}" if match else "  (no match)")

    # -- what the window shows ------------------------------------------------------------------------------
    def rows(self, max_rows: int) -> tuple[list[str], int | None, list[int | None]]:
        """The lines to draw (headings, the rows around the selection, the filter line), the line of the
        selection, and for each line the control it shows (None: a heading or the filter)."""
        lines: list[str] = []
        owners: list[int | None] = []
        if self.filter is not None:
            lines.append(self.filter_line())
            owners.append(None)
        body = max(max_rows - len(lines) - 1, 3)
        start = max(0, min(self.selected - body // 2, len(self.controls) - body))
        shown = range(start, min(len(self.controls), start + body))
        lines.append(f"controls {self.selected + 1}/{len(self.controls)}  (/ filter)")
        owners.append(None)
        selected_line = None
        group = None
        for i in shown:
            control = self.controls[i]
            if control.group != group:
                group = control.group
                if len(lines) >= max_rows - 1:
                    break
                lines.append(f"— {group}")
                owners.append(None)
            if len(lines) >= max_rows:
                break
            if i == self.selected:
                selected_line = len(lines)
            lines.append(row_text(control, self.value(control), i == self.selected))
            owners.append(i)
        return [line[:WIDTH] for line in lines], selected_line, owners


def row_text(control: Control, value: float, selected: bool) -> str:
    mark = ">" if selected else " "
    return f"{mark}{control.name[:NAME_WIDTH]:<{NAME_WIDTH}} {value:+.2f} {bar(value, control.low, control.high)}"


BAR_COLUMNS = (NAME_WIDTH + 8, NAME_WIDTH + 8 + 11)  # where the gauge's brackets sit in a row (characters)


def first_match(controls: Iterable[Control], text: str) -> Control | None:
    text = text.strip().lower()
    if not text:
        return None
    items = list(controls)
    for test in (lambda c: c.name.lower() == text, lambda c: c.name.lower().startswith(text),
                 lambda c: text in c.name.lower() or text in c.title.lower()):
        found = next((c for c in items if test(c)), None)
        if found is not None:
            return found
    return None
