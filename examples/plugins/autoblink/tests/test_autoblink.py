from __future__ import annotations

from pathlib import Path

import pytest
from mimika_autoblink import CLOSE, HOLD, OPEN, AutoBlink, envelope

from engine.ecs.runtime import make_app
from engine.ecs.world import contraction
from engine.scene.build import load_scene

ROOT = Path(__file__).resolve().parents[4]


def test_envelope_closes_and_reopens():
    assert envelope(0.0) == 0.0 and envelope(CLOSE + HOLD / 2) == 1.0
    assert envelope(CLOSE + HOLD + OPEN) == pytest.approx(0.0)
    assert 0.0 < envelope(CLOSE / 2) < 1.0


@pytest.fixture(scope="module")
def scene():
    return load_scene(ROOT / "data" / "default.yaml")


def test_blinks_with_the_eyelids_and_gives_the_face_back(scene):
    app = make_app(scene)
    blink = AutoBlink(seed=3, mean_interval=1.0)
    blink.plugin = True
    app.add_system(blink)
    app.step(1 / 60)
    assert blink.targets, "the default head has eyelids or AU45"
    name = next(iter(blink.targets))
    peak, seen_closed = 0.0, 0
    for _ in range(60 * 6):
        app.step(1 / 60)
        value = contraction(name).value
        peak = max(peak, value)
        seen_closed += value > 0.9 * blink.targets[name]
    assert peak >= 0.9 * blink.targets[name]
    assert seen_closed >= 2  # at least one full blink, held a couple of frames
    for _ in range(60):
        app.step(1 / 60)
        if blink.saved is None:
            break
    assert app.disabled == {}
    app.stop()
