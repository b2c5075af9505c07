"""Live control: another program (a face tracker, a dialogue system) drives the face in real time.

Send UDP datagrams of JSON to 127.0.0.1:9870 (``MIMIKA_LIVE_PORT`` changes the port)::

    {"values": {"brow_R": 0.3}}                 zone/muscle contractions
    {"expression": {"joy": 0.8}}                 expressions / action units (AU12, AU12L …), resolved by FACS
    {"reset": true, "expression": {"anger": 1}}  start from neutral first
    {"say": "Hello there."}                      speak a line (espeak-ng), with sound, lips in sync

Messages larger than ``max_size`` bytes, non-JSON, or naming unknown things are ignored and counted in
``malformed``; nothing a sender does can raise into the editor.
"""

from __future__ import annotations

import json
import math
import os
import socket

from engine.core.errors import MimikaError
from engine.ecs.app import App, System
from engine.ecs.components import SceneState
from engine.ecs.world import contraction, reset

DEFAULT_PORT = 9870
MAX_PER_FRAME = 256  # bound the work a flood can cause in one frame


class LiveControl(System):
    name = "live_control"
    after = ("input",)
    before = ("selection",)

    def __init__(self, host: str = "127.0.0.1", port: int | None = None, max_size: int = 4096) -> None:
        self.host = host
        self.port = int(os.environ.get("MIMIKA_LIVE_PORT", DEFAULT_PORT)) if port is None else port
        self.max_size = max_size
        self.received = 0
        self.applied = 0
        self.malformed = 0
        self.sock: socket.socket | None = None
        self.speaker = None  # a game.speech.player.SpeechPlayer, made on the first 'say'
        self.app: App | None = None

    def start(self, app: App) -> None:
        self.app = app
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind((self.host, self.port))
        self.sock.setblocking(False)
        self.port = self.sock.getsockname()[1]
        app.report(f"live control listening on udp://{self.host}:{self.port}")

    def update(self, app: App, dt: float) -> None:
        if self.sock is None:
            return
        facs = app.get(SceneState).scene.spec.facs
        for _ in range(MAX_PER_FRAME):
            try:
                data, _ = self.sock.recvfrom(self.max_size + 1)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:
                break
            self.received += 1
            if len(data) > self.max_size or not self._apply(data, facs):
                self.malformed += 1
            else:
                self.applied += 1
        if self.speaker is not None:
            self.speaker.update(app, dt)

    def _apply(self, data: bytes, facs) -> bool:
        try:
            message = json.loads(data.decode("utf-8"))
        except (UnicodeDecodeError, ValueError):
            return False
        if not isinstance(message, dict) or not set(message) <= {"values", "expression", "reset", "say"}:
            return False
        if "say" in message:
            return set(message) == {"say"} and self._say(message["say"])
        values = message.get("values", {})
        terms = message.get("expression", {})
        if not isinstance(values, dict) or not isinstance(terms, dict):
            return False
        if not all(isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
                   for v in [*values.values(), *terms.values()]):
            return False
        try:
            resolved = facs.resolve(terms) if terms else {}
        except MimikaError:
            return False
        targets = {**resolved, **values}
        if any(contraction(name) is None for name in targets):
            return False
        if message.get("reset") is True:
            reset()
        for name, value in targets.items():
            contraction(name).set(value)
        return True

    def _say(self, text: object) -> bool:
        if not isinstance(text, str) or not text.strip() or self.app is None:
            return False
        from game.speech.player import SpeechPlayer

        if self.speaker is None:
            self.speaker = SpeechPlayer()
        try:
            self.speaker.say(self.app, text)
        except MimikaError:  # no espeak-ng, an unknown voice: the sender's problem, not the editor's
            return False
        return True

    def stop(self, app: App) -> None:
        if self.sock is not None:
            self.sock.close()
            self.sock = None
