"""Co-articulation: timed phonemes → contractions per frame, blending neighbouring visemes (numpy, no GL).

Each phoneme's viseme has a dominance over time (Cohen & Massaro 1993): flat at its strength during the phoneme,
falling off exponentially before it (anticipation) and after it (carry-over), with time constants per channel
and, for the lips, per viseme (rounding starts early). A channel's value is the dominance-weighted mean of the
targets, D_i T_i / Σ D_i, so a short phoneme between two strong ones is only hinted at, as in speech. The jaw
and the lips are blended apart (JALI's two axes, each with its scale): an open vowel's jaw can carry over while
the lips already round. A closure viseme (p, b, m) is then enforced: around the middle of its phoneme the face
reaches the viseme exactly, for at least one frame whatever the frame rate, so the lips always meet.
Accents: stressed vowels raise the brows a little, and the eyes blink in pauses.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from engine.core.numeric import smoothstep
from engine.face.visemes import CHANNELS, SILENCE, VisemeLibrary

CLOSURE_RAMP = 0.05  # seconds over which the face moves into an enforced closure
PAUSE = 0.12  # a silence at least this long may hold a blink


@dataclass
class Phone:
    start: float  # seconds
    end: float
    viseme: str
    label: str = ""  # the phoneme as its source named it (IPA, ARPAbet)
    stressed: bool = False

    @property
    def centre(self) -> float:
        return 0.5 * (self.start + self.end)


def padded(phones: list[Phone]) -> list[Phone]:
    """The phones with silence before the first and after the last, so the face starts and ends at rest."""
    if not phones:
        return [Phone(-1.0, 1.0, SILENCE)]
    return [Phone(phones[0].start - 1.0, phones[0].start, SILENCE), *phones,
            Phone(phones[-1].end, phones[-1].end + 1.0, SILENCE)]


def dominance(phones: list[Phone], lib: VisemeLibrary, channel: str, times: np.ndarray) -> np.ndarray:
    """(time, phone) dominance of each phone's viseme in one channel."""
    ch = lib.channels[channel]
    out = np.empty((len(times), len(phones)))
    for j, ph in enumerate(phones):
        v = lib.visemes[ph.viseme]
        before = v.anticipation if channel == "lips" and v.anticipation else ch.anticipation
        early = np.clip(ph.start - times, 0.0, None)
        late = np.clip(times - ph.end, 0.0, None)
        out[:, j] = v.dominance * np.exp(-early / before - late / ch.carryover)
    return out


def closure_weight(ph: Phone, times: np.ndarray, frame_period: float) -> np.ndarray:
    """1 on the middle of the phoneme (at least half a frame each side of its centre), ramping to 0 around it."""
    hold = max(0.25 * (ph.end - ph.start), 0.5 * frame_period + 1e-4)
    return smoothstep(np.clip((hold + CLOSURE_RAMP - np.abs(times - ph.centre)) / CLOSURE_RAMP, 0.0, 1.0))


def bump(times: np.ndarray, centre: float, length: float) -> np.ndarray:
    """A raised-cosine pulse of the given length, 1 at ``centre``."""
    x = np.clip(np.abs(times - centre) / (0.5 * length), 0.0, 1.0)
    return 0.5 * (1.0 + np.cos(np.pi * x))


def blink_times(phones: list[Phone], every: float) -> list[float]:
    """Middles of pauses, at least ``every`` seconds apart."""
    out: list[float] = []
    for ph in phones:
        if ph.viseme == SILENCE and ph.end - ph.start >= PAUSE and (not out or ph.centre - out[-1] >= every):
            out.append(ph.centre)
    return out


def articulate(phones: list[Phone], lib: VisemeLibrary, times: np.ndarray, frame_period: float,
               base: Mapping[str, float] | None = None) -> tuple[list[str], np.ndarray]:
    """Deformer names and their (time, deformer) contractions while speaking ``phones``.

    ``base`` (an expression mixed in, resolved to contractions) is added everywhere except where a closure
    needs the mouth: there the deformers of ``lib.closure_takes`` (those that open it) follow the viseme alone."""
    base = dict(base or {})
    names = list(dict.fromkeys([*lib.deformers, *lib.accents.stress, *lib.accents.blink, *base]))
    times = np.asarray(times, dtype=np.float64)
    all_phones = padded(phones)
    order = {name: i for i, name in enumerate(lib.visemes)}
    rows = [order[ph.viseme] for ph in all_phones]
    speech = np.zeros((len(times), len(names)))
    full = np.zeros((len(lib.visemes), len(names)))  # each viseme at full scale, for closures
    for channel in CHANNELS:
        targets = lib.target_matrix(channel, names)
        d = dominance(all_phones, lib, channel, times)
        speech += lib.channels[channel].scale * (d @ targets[rows]) / d.sum(axis=1, keepdims=True)
        full += targets
    mouth = np.zeros(len(names))  # what a closure takes over from the expression
    mouth[[names.index(n) for n in lib.closure_takes if n in names]] = 1.0
    base_vec = np.array([base.get(n, 0.0) for n in names])
    free = np.ones(len(times))  # 1 where the expression may move the mouth
    for ph in phones:
        if lib.visemes[ph.viseme].closure:
            w = closure_weight(ph, times, frame_period)[:, None]
            speech = speech * (1.0 - w) + full[order[ph.viseme]] * w
            free = np.minimum(free, 1.0 - w[:, 0])
    out = speech + base_vec * (1.0 - mouth) + base_vec * mouth * free[:, None]
    acc = lib.accents
    if acc.stress:
        stress = np.array([acc.stress.get(n, 0.0) for n in names])
        pulse = np.zeros(len(times))
        for ph in phones:
            if ph.stressed and ph.viseme != SILENCE:
                pulse = np.maximum(pulse, bump(times, ph.start, acc.stress_length))
        out += pulse[:, None] * stress
    if acc.blink:
        blink = np.array([acc.blink.get(n, 0.0) for n in names])
        pulse = np.zeros(len(times))
        for t in blink_times(phones, acc.blink_every):
            pulse = np.maximum(pulse, bump(times, t, acc.blink_length))
        out += pulse[:, None] * blink
    return names, out


def lip_gap(positions: np.ndarray, upper: np.ndarray, lower: np.ndarray) -> float:
    """How far apart the lips are at the midline (mesh units): the lowest point of the upper lip's vertices
    above the highest of the lower lip's; 0 or less where they touch. ``upper``/``lower``: vertex indices."""
    return float(positions[upper, 1].min() - positions[lower, 1].max())
