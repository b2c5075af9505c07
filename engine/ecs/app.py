"""The app: an esper world for entities and components, plus a schedule of systems ordered by before/after.

esper stores components and answers queries; this module adds what esper has no notion of: named systems
with start/update/stop hooks, ordering constraints (Bevy-style), resources, and fault isolation — a plugin
system that raises is disabled and reported, and the frame goes on.
"""

from __future__ import annotations

import itertools
import traceback
from collections.abc import Iterable
from typing import Any, TypeVar

import esper

from engine.core.log import log

T = TypeVar("T")
_world_ids = itertools.count()


class System:
    """Subclass and override what you need. ``before``/``after`` name other systems or phases."""

    name: str = ""
    before: tuple[str, ...] = ()
    after: tuple[str, ...] = ()
    plugin: bool = False  # plugins are isolated: an exception disables them instead of stopping the app
    keys: dict[str, str] = {}  # key name -> what it does, for the HUD and clash checks; read KeyEvents

    def start(self, app: App) -> None:
        """Called once, before the first update."""

    def update(self, app: App, dt: float) -> None:
        """Called every frame with the seconds since the last one."""

    def stop(self, app: App) -> None:
        """Called once when the app shuts down."""


BUILTIN_ORDER = ("input", "selection", "deformation", "render")  # the built-in systems' names, in frame order


class App:
    def __init__(self) -> None:
        self.world = f"mimika-{next(_world_ids)}"
        esper.switch_world(self.world)
        self.resources: dict[type, Any] = {}
        self.systems: list[System] = []
        self._order: list[System] | None = None
        self.disabled: dict[str, str] = {}  # system name -> why
        self.messages: list[str] = []  # for the HUD: newest last
        self.started = False

    # -- resources ------------------------------------------------------------------------------------------
    def insert(self, resource: Any) -> None:
        self.resources[type(resource)] = resource

    def get(self, kind: type[T]) -> T:
        return self.resources[kind]

    def try_get(self, kind: type[T]) -> T | None:
        return self.resources.get(kind)

    # -- systems --------------------------------------------------------------------------------------------
    def add_system(self, system: System) -> None:
        if not system.name:
            system.name = type(system).__name__
        if any(s.name == system.name for s in self.systems):
            raise ValueError(f"a system named '{system.name}' is already added")
        try:
            self._order = schedule([*self.systems, system])
        except ValueError:
            self._order = None
            raise
        self.systems.append(system)
        if self.started:
            self._guard(system, "start", lambda: system.start(self))

    def order(self) -> list[System]:
        if self._order is None:
            self._order = schedule(self.systems)
        return self._order

    def activate(self) -> None:
        esper.switch_world(self.world)

    def start(self) -> None:
        self.activate()
        for system in self.order():
            self._guard(system, "start", lambda s=system: s.start(self))
        self.started = True

    def step(self, dt: float) -> None:
        self.activate()
        if not self.started:
            self.start()
        for system in self.order():
            if system.name not in self.disabled:
                self._guard(system, "update", lambda s=system: s.update(self, dt))

    def stop(self) -> None:
        self.activate()
        for system in reversed(self.order()):
            if system.name not in self.disabled:
                self._guard(system, "stop", lambda s=system: s.stop(self))
        esper.delete_world(self.world) if self.world != esper.current_world else esper.clear_database()

    def report(self, message: str) -> None:
        log.warning(message)
        self.messages.append(message)

    def _guard(self, system: System, hook: str, call) -> None:
        if not system.plugin:
            call()
            return
        try:
            call()
        except Exception as exc:  # a plugin's bug must not take the editor down
            self.disabled[system.name] = f"{type(exc).__name__}: {exc}"
            log.debug("".join(traceback.format_exception(exc)))
            self.report(f"plugin system '{system.name}' disabled: {hook} raised {type(exc).__name__}: {exc}")


def schedule(systems: Iterable[System]) -> list[System]:
    """Topological order honouring before/after; ties keep the order systems were added.

    A plugin that names no constraint runs after input and before selection, like Bevy's default set.
    """
    systems = list(systems)
    nodes = [s.name for s in systems]
    edges: dict[str, set[str]] = {n: set() for n in nodes}
    present = [n for n in BUILTIN_ORDER if n in edges]
    for a, b in itertools.pairwise(present):
        edges[a].add(b)
    for s in systems:
        if s.plugin and not s.before and not s.after:
            if "input" in edges:
                edges["input"].add(s.name)
            if "selection" in edges:
                edges[s.name].add("selection")
        for other in s.before:
            if other not in edges:
                raise ValueError(f"system '{s.name}' wants to run before unknown system '{other}'")
            edges[s.name].add(other)
        for other in s.after:
            if other not in edges:
                raise ValueError(f"system '{s.name}' wants to run after unknown system '{other}'")
            edges[other].add(s.name)
    indegree = {n: 0 for n in nodes}
    for a in nodes:
        for b in edges[a]:
            indegree[b] += 1
    rank = {n: i for i, n in enumerate(nodes)}
    ready = sorted((n for n in nodes if indegree[n] == 0), key=rank.get)
    out: list[str] = []
    while ready:
        n = ready.pop(0)
        out.append(n)
        for b in sorted(edges[n], key=rank.get):
            indegree[b] -= 1
            if indegree[b] == 0:
                ready.append(b)
                ready.sort(key=rank.get)
    if len(out) != len(nodes):
        stuck = [n for n in nodes if n not in out]
        raise ValueError(f"systems have circular before/after constraints: {', '.join(stuck)}")
    by_name = {s.name: s for s in systems}
    return [by_name[n] for n in out]
