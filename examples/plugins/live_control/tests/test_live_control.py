from __future__ import annotations

import json
import socket
from pathlib import Path

import pytest
from mimika_live_control import LiveControl

from engine.ecs.components import SceneState
from engine.ecs.runtime import make_app
from engine.ecs.world import contraction
from engine.scene.build import load_scene

ROOT = Path(__file__).resolve().parents[4]


@pytest.fixture(scope="module")
def scene():
    return load_scene(ROOT / "data" / "default.yaml")


@pytest.fixture
def live(scene):
    app = make_app(scene)
    plugin = LiveControl(port=0)
    plugin.plugin = True
    app.add_system(plugin)
    app.step(1 / 60)
    sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    yield app, plugin, lambda payload: sender.sendto(payload, ("127.0.0.1", plugin.port))
    sender.close()
    app.stop()


def test_values_and_expressions_drive_the_face(live):
    app, plugin, send = live
    send(json.dumps({"values": {"brow_R": 0.3}}).encode())
    app.step(1 / 60)
    assert contraction("brow_R").value == pytest.approx(0.3)
    send(json.dumps({"reset": True, "expression": {"joy": 1.0}}).encode())
    app.step(1 / 60)
    assert contraction("brow_R").value == 0.0
    joy = app.get(SceneState).scene.spec.facs.resolve({"joy": 1.0})
    name, value = next(iter(joy.items()))
    assert contraction(name).value == pytest.approx(min(value, contraction(name).high))
    assert plugin.applied == 2 and plugin.malformed == 0


@pytest.mark.parametrize("payload", [
    b"not json", b"\xff\xfe", b"[1, 2]", b'{"values": {"nose": 1}}', b'{"values": {"brow_R": "high"}}',
    b'{"values": {"brow_R": NaN}}', b'{"expression": {"glee": 1}}', b'{"launch": 1}', b"{" * 5000,
])
def test_malformed_messages_are_counted_and_ignored(live, payload):
    app, plugin, send = live
    send(payload)
    app.step(1 / 60)
    assert plugin.malformed == 1 and plugin.applied == 0
    assert contraction("brow_R").value == 0.0
    assert app.disabled == {}


def test_a_flood_is_bounded_per_frame(live):
    app, plugin, send = live
    for i in range(600):
        send(json.dumps({"values": {"brow_R": (i % 10) / 20}}).encode())
    app.step(1 / 60)
    assert plugin.received <= 256
    app.step(1 / 60)
    app.step(1 / 60)
    assert plugin.malformed == 0


def test_say_speaks_a_line(live):
    app, plugin, send = live
    send(json.dumps({"say": "Papa."}).encode())
    jaw = []
    for _ in range(40):
        app.step(1 / 60)
        jaw.append(contraction("jaw").value)
    assert plugin.applied == 1 and max(jaw) > 0.3  # the 'a' opens the jaw
    send(json.dumps({"say": 3}).encode())
    send(json.dumps({"say": "hi", "values": {}}).encode())
    app.step(1 / 60)
    assert plugin.malformed == 2
