"""A face that speaks in a running app: synthesise a line (espeak-ng), play it (pyglet.media, through
engine.gl.sound) and move the face along its viseme timeline on the sound's clock.

``mimika edit --say "TEXT"`` adds one that speaks its line on F12; the presenter and live-control plugins own one
and call ``say`` (a presenter's line, a ``{"say": …}`` message).
"""

from __future__ import annotations

from collections.abc import Mapping

from engine.ecs.app import App, System
from engine.ecs.components import KeyEvents, SceneState
from engine.face.animation import Timeline
from engine.face.visemes import VisemeLibrary
from game.speech import track
from game.speech.audio import wav_bytes
from game.speech.espeak import synthesize

SPEAK_KEY = "F12"


class SpeechPlayer(System):
    name = "speech"
    after = ("input",)
    before = ("selection",)

    def __init__(self, text: str | None = None, voice: str = "en-us", fps: float = 60.0, sound: bool = True) -> None:
        self.text, self.voice, self.fps, self.sound = text, voice, fps, sound
        self.keys = {SPEAK_KEY: "speak the --say line"} if text else {}
        self.lib: VisemeLibrary | None = None
        self.timeline: Timeline | None = None
        self.t = 0.0
        self.playing = False
        self.player: object | None = None  # pyglet's player, kept referenced while it plays

    def prepare(self, app: App, text: str, base: Mapping[str, float] | None = None) -> tuple[Timeline, bytes]:
        """The line's timeline (``base``: contractions mixed in, e.g. a mood) and its sound as WAV bytes."""
        if self.lib is None:
            self.lib = VisemeLibrary.load(track.DEFAULT_VISEMES, app.get(SceneState).scene.spec.facs)
        speech = synthesize(text, self.voice)
        phones = track.phones_from_speech(speech, self.lib)
        return track.timeline(phones, self.lib, self.fps, speech.duration, base), wav_bytes(speech.samples,
                                                                                             speech.rate)

    def play(self, timeline: Timeline, wav: bytes) -> None:
        if self.sound:
            from engine.gl.sound import play_wav

            self.player = play_wav(wav)
        self.timeline, self.t, self.playing = timeline, 0.0, True

    def say(self, app: App, text: str, base: Mapping[str, float] | None = None) -> float:
        """Start speaking ``text`` now; returns its length in seconds."""
        timeline, wav = self.prepare(app, text, base)
        self.play(timeline, wav)
        return timeline.duration

    def update(self, app: App, dt: float) -> None:
        from engine.ecs.world import set_contraction

        if self.text and SPEAK_KEY in app.get(KeyEvents).pressed:
            self.say(app, self.text)
        if not self.playing or self.timeline is None:
            return
        self.t += dt
        for name, value in self.timeline.sample(self.t).items():
            set_contraction(name, value)
        if self.t > self.timeline.duration:
            self.playing = False
