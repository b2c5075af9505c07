"""Text presenter (thesis ch. 4.3): reads a text whose lines carry a mood tag and plays the matching
expressions over time, blending from one line's mood to the next.

    [joy] Good evening, and welcome.
    [sadness 0.6] Sadly, the weather will not improve.
    Untagged lines are read with a neutral face.

The file comes from the constructor or ``MIMIKA_PRESENTER_TEXT``; without one the plugin stays idle. With
``speak=True`` (or ``MIMIKA_PRESENTER_SPEAK=1``) the presenter says each line (espeak-ng, with sound in the
editor, lips in sync: game.speech), in its mood, and each line lasts as long as it takes to say.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

from engine.ecs.app import App, System
from engine.ecs.components import SceneState
from engine.ecs.world import apply_face

TAG = re.compile(r"^\s*\[(?P<mood>[A-Za-z_][\w]*)(?:\s+(?P<intensity>[0-9.]+))?\]\s*(?P<text>.*)$")


@dataclass
class Line:
    mood: str | None
    intensity: float
    text: str
    start: float
    duration: float


def parse(text: str, words_per_second: float = 2.5, minimum: float = 1.5) -> list[Line]:
    lines: list[Line] = []
    t = 0.0
    for raw in text.splitlines():
        if not raw.strip():
            continue
        match = TAG.match(raw)
        mood, intensity, words = None, 1.0, raw.strip()
        if match:
            mood, words = match["mood"], match["text"]
            intensity = float(match["intensity"]) if match["intensity"] else 1.0
        duration = max(minimum, len(words.split()) / words_per_second)
        lines.append(Line(mood, intensity, words, t, duration))
        t += duration
    return lines


def ease(x: float) -> float:
    x = min(max(x, 0.0), 1.0)
    return x * x * (3 - 2 * x)


class TextPresenter(System):
    name = "presenter"
    after = ("input",)
    before = ("selection",)

    def __init__(self, path: str | Path | None = None, blend: float = 0.5, speak: bool | None = None,
                 pause: float = 0.3) -> None:
        source = path or os.environ.get("MIMIKA_PRESENTER_TEXT")
        self.path = Path(source) if source else None
        self.blend = blend
        self.speak = os.environ.get("MIMIKA_PRESENTER_SPEAK") == "1" if speak is None else speak
        self.pause = pause  # seconds between spoken lines
        self.lines: list[Line] = []
        self.spoken: list = []  # per line: (viseme timeline, WAV bytes) when speaking
        self.speaker = None
        self.current = -1

    def start(self, app: App) -> None:
        self.t = 0.0
        if self.path is not None:
            self.lines = parse(self.path.read_text(encoding="utf-8"))
            facs = app.get(SceneState).scene.spec.facs
            unknown = {ln.mood for ln in self.lines if ln.mood and ln.mood not in facs.expressions}
            if unknown:
                app.report(f"presenter: no expression named {', '.join(sorted(unknown))}; read neutral")
                self.lines = [Line(None if ln.mood in unknown else ln.mood, ln.intensity, ln.text, ln.start,
                                   ln.duration) for ln in self.lines]
            if self.speak:
                self._prepare_speech(app, facs)

    def _prepare_speech(self, app: App, facs) -> None:
        """Synthesise every line in its mood; the timing follows the speech."""
        from game.speech.player import SpeechPlayer

        self.speaker = SpeechPlayer()
        t = 0.0
        for line in self.lines:
            mood = facs.resolve({line.mood: line.intensity}) if line.mood else {}
            timeline, wav = self.speaker.prepare(app, line.text, mood)
            self.spoken.append((timeline, wav))
            line.start, line.duration = t, timeline.duration + self.pause
            t += line.duration

    def terms_at(self, t: float) -> dict[str, float]:
        """The face at time t: this line's mood, blending in from the previous line's over ``blend`` s."""
        index = next((i for i, ln in enumerate(self.lines) if ln.start <= t < ln.start + ln.duration), None)
        if index is None:
            return {}
        line = self.lines[index]
        now = {line.mood: line.intensity} if line.mood else {}
        if index == 0 or t - line.start >= self.blend:
            return now
        prev = self.lines[index - 1]
        before = {prev.mood: prev.intensity} if prev.mood else {}
        f = ease((t - line.start) / self.blend)
        out = {k: v * (1 - f) for k, v in before.items()}
        for k, v in now.items():
            out[k] = out.get(k, 0.0) + v * f
        return out

    def update(self, app: App, dt: float) -> None:
        if not self.lines:
            return
        self.t += dt
        index = next((i for i, ln in enumerate(self.lines) if ln.start <= self.t < ln.start + ln.duration), None)
        if index is not None and index != self.current:
            self.current = index
            app.report(f"presenter: {self.lines[index].text}")
            if self.speaker is not None:
                self.speaker.play(*self.spoken[index])
        if index is None and self.current == len(self.lines):
            return
        if index is None:
            self.current = len(self.lines)  # finished: back to neutral once
        apply_face(app.get(SceneState).scene.spec.facs, self.terms_at(self.t))
        if self.speaker is not None:
            self.speaker.update(app, dt)  # the mouth (and brows, blinks) of the line on top of the mood
