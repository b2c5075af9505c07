"""Plugin systems used by the tests (imported by 'module:Class' references, like a user's plugin)."""

from __future__ import annotations

import math

from engine.deform.registry import ZONES, DeformerType
from engine.ecs.app import App, System
from engine.ecs.world import names, set_contraction


class SineBrows(System):
    """The ~30-line plugin of docs/plugins.md: the first zone follows a sine wave."""

    name = "sine_brows"
    after = ("input",)
    before = ("selection",)

    def start(self, app: App) -> None:
        self.t = 0.0
        self.target = names()[0]

    def update(self, app: App, dt: float) -> None:
        self.t += dt
        set_contraction(self.target, 0.4 * math.sin(2 * math.pi * 0.5 * self.t))


class Crashes(System):
    name = "crashes"

    def update(self, app: App, dt: float) -> None:
        raise RuntimeError("boom")


class CrashesOnStart(System):
    name = "crashes_on_start"

    def start(self, app: App) -> None:
        raise ValueError("bad config")


class BadOrder(System):
    name = "bad_order"
    after = ("no_such_system",)


def not_a_system() -> object:
    return object()


def _rectangle_again(params, ctx):
    raise AssertionError("never built: the kind is refused at registration")


# A deformer plugin whose kind takes a built-in name: refused when loaded, the built-in stays.
TAKEN_NAME = DeformerType("rectangle", ZONES, {}, _rectangle_again, "a second rectangle")
