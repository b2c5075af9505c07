"""Auto-blink: blinks at natural, random intervals (gamma-distributed, mean ~4 s, sometimes twice).

It drives AU45 when the scene's FACS library has it, else the scene's eyelid muscles, else the first zone —
so it works on any head. K toggles it. Between blinks it leaves the face alone, so the user keeps control.
"""

from __future__ import annotations

import random

import esper

from engine.ecs.app import App, System
from engine.ecs.components import Contraction, KeyEvents, Muscle, SceneState
from engine.ecs.world import contraction, deformers

CLOSE, HOLD, OPEN = 0.09, 0.04, 0.16  # seconds: lids fall fast and rise slower, as in real blinks


def envelope(t: float) -> float:
    """Lid closure 0..1 at time t since the blink started (smooth ease in and out)."""
    if t < 0 or t > CLOSE + HOLD + OPEN:
        return 0.0
    if t < CLOSE:
        x = t / CLOSE
    elif t < CLOSE + HOLD:
        return 1.0
    else:
        x = 1.0 - (t - CLOSE - HOLD) / OPEN
    return x * x * (3 - 2 * x)


class AutoBlink(System):
    name = "autoblink"
    after = ("input",)
    before = ("selection",)
    keys = {"K": "toggle auto-blink"}

    def __init__(self, seed: int | None = None, mean_interval: float = 4.0, double_chance: float = 0.1) -> None:
        self.rng = random.Random(seed)
        self.mean_interval = mean_interval
        self.double_chance = double_chance
        self.enabled = True

    def start(self, app: App) -> None:
        self.t = 0.0
        self.blink_at = self._interval()
        self.saved: dict[str, float] | None = None
        facs = app.get(SceneState).scene.spec.facs
        self.targets = self._targets(facs)

    def _targets(self, facs) -> dict[str, float]:
        """Deformer -> contraction at full closure."""
        if "AU45" in getattr(facs, "action_units", {}):
            return facs.resolve({"AU45": 1.0})
        lids = {m.spec.name: m.spec.range[1] for _, m in esper.get_component(Muscle) if m.spec.type == "eyelid"}
        if lids:
            return lids
        first = deformers()[0].spec if deformers() else None
        return {first.name: 0.5 * first.range[1]} if first else {}

    def _interval(self) -> float:
        return max(0.8, self.rng.gammavariate(2.0, self.mean_interval / 2.0))

    def update(self, app: App, dt: float) -> None:
        events = app.try_get(KeyEvents)
        if events and "K" in events.pressed:
            self.enabled = not self.enabled
            app.report(f"auto-blink {'on' if self.enabled else 'off'}")
        self.t += dt
        if not self.enabled or not self.targets:
            return
        since = self.t - self.blink_at
        amount = envelope(since)
        if since > CLOSE + HOLD + OPEN:
            self._restore()
            self.blink_at = self.t + (0.25 if self.rng.random() < self.double_chance else self._interval())
            return
        if amount <= 0.0:
            return
        if self.saved is None:
            self.saved = {name: c.value for name in self.targets if (c := contraction(name)) is not None}
        for name, full in self.targets.items():
            con: Contraction | None = contraction(name)
            if con is not None:
                base = self.saved.get(name, 0.0)
                con.set(base + (full - base) * amount)

    def _restore(self) -> None:
        if self.saved is None:
            return
        for name, value in self.saved.items():
            con = contraction(name)
            if con is not None:
                con.set(value)
        self.saved = None
