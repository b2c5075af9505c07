"""Timed phonemes → a viseme timeline: from espeak-ng's events or an alignment, through the co-articulation
kernel (engine.face.speech), into a key-frame Timeline (one linear key per frame) that render, edit and export
already play."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import yaml

from engine.core.yamlio import atomic_write_bytes
from engine.face.animation import Key, Timeline
from engine.face.speech import Phone, articulate
from engine.face.visemes import SILENCE, VisemeLibrary
from game import ROOT
from game.speech.espeak import STRESS, Speech

DEFAULT_VISEMES = ROOT / "data" / "visemes.yaml"


def phones_from_speech(speech: Speech, lib: VisemeLibrary) -> list[Phone]:
    """One phone per phoneme event, lasting until the next one (the last until the audio ends)."""
    out: list[Phone] = []
    events = speech.phonemes
    for i, ev in enumerate(events):
        end = events[i + 1].time if i + 1 < len(events) else speech.duration
        if end <= ev.time:
            continue
        viseme = lib.phoneme_viseme(ev.name) if ev.name else SILENCE
        out.append(Phone(ev.time, end, viseme, ev.name, ev.name.startswith(STRESS)))
    return out


def timeline(phones: list[Phone], lib: VisemeLibrary, fps: float, duration: float,
             base: Mapping[str, float] | None = None) -> Timeline:
    """Frames 0 … duration at ``fps``, each a linear key of every contraction the speech moves."""
    count = int(np.floor(duration * fps + 1e-9)) + 1
    times = np.arange(count) / fps
    names, values = articulate(phones, lib, times, 1.0 / fps, base)
    keys = [Key(float(t), dict(zip(names, map(float, row), strict=True)), "linear", 0)
            for t, row in zip(times, values, strict=True)]
    return Timeline(keys, fps, float(times[-1]) if count > 1 else 0.0, names)


def timeline_yaml(tl: Timeline) -> str:
    """The timeline as a file ``mimika render --animate`` and ``mimika export --animate`` read (muscle names)."""
    keys = [{"time": k.time, "face": {n: round(v, 4) for n, v in k.values.items() if abs(v) > 1e-4}}
            for k in tl.keys]
    doc = {"fps": tl.fps, "interpolation": "linear", "keys": keys}
    return "# speech timeline written by `mimika say` (one key per frame)\n" + yaml.safe_dump(
        doc, sort_keys=False, allow_unicode=True, default_flow_style=None, width=120)


def write_timeline(path: Path, tl: Timeline) -> None:
    atomic_write_bytes(path, timeline_yaml(tl).encode())
