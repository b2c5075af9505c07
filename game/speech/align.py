"""Phonemes of a recording with PocketSphinx (its English model ships in the wheel): forced alignment to a
transcript, or, without one, recognition first and then alignment of what it heard.

Alignment is two passes (word level, then phone level: PocketSphinx's ``set_alignment``), 10 ms frames, on 16 kHz
audio. ``bestpath`` stays off: the lattice rescoring may cut an alignment short at a long pause. When the search
still ends before the transcript does, it is tried again without optional silences between words, then with
wider beams (``ATTEMPTS``).
"""

from __future__ import annotations

import re

import numpy as np

from engine.core.errors import UsageError
from engine.face.speech import Phone
from engine.face.visemes import SILENCE, VisemeLibrary
from game.speech.audio import resample

RATE = 16000
FRAME = 0.01  # seconds per PocketSphinx frame
INSTALL = "pip install 'mimika[speech]' (pocketsphinx)"


ATTEMPTS = ({}, {"fsgusefiller": False}, {"beam": 1e-60, "wbeam": 1e-40, "pbeam": 1e-60})


def _decoder(**config):
    try:
        from pocketsphinx import Decoder
    except ImportError:
        raise UsageError(f"--audio needs PocketSphinx, which is not installed: {INSTALL}", "--audio") from None
    return Decoder(samprate=RATE, bestpath=False, loglevel="FATAL", **config)


def _aligned(raw: bytes, words: list[str], phones: bool):
    """A decoder that aligned all of ``words`` (phone level too when ``phones``), trying ``ATTEMPTS`` in turn."""
    for config in ATTEMPTS:
        decoder = _decoder(**config)
        try:
            decoder.set_align_text(" ".join(words))
            _run(decoder, raw)
            if decoder.hyp() is None or len(decoder.hyp().hypstr.split()) < len(words):
                continue
            if phones:
                decoder.set_alignment()
                _run(decoder, raw)
            return decoder
        except RuntimeError:
            continue
    raise UsageError("the recording could not be aligned to the transcript (is it the text that is spoken?)",
                     "--audio")


def _words(decoder, text: str) -> list[str]:
    """The transcript in the dictionary's spelling; a word it lacks is an error naming it."""
    words = [w for w in re.sub(r"[^a-z0-9' ]+", " ", text.lower().replace("-", " ")).split() if w.strip("'")]
    if not words:
        raise UsageError(f"the transcript '{text}' has no words", "--text")
    missing = [w for w in words if decoder.lookup_word(w) is None]
    if missing:
        raise UsageError(f"PocketSphinx's dictionary lacks {', '.join(repr(w) for w in missing)}; spell it as it "
                         "sounds (e.g. numbers as words)", "--text")
    return words


def _run(decoder, raw: bytes) -> None:
    decoder.start_utt()
    decoder.process_raw(raw, full_utt=True)
    decoder.end_utt()


def align(samples: np.ndarray, rate: int, lib: VisemeLibrary, text: str | None = None) -> list[Phone]:
    """Timed phones of the recording (ARPAbet labels), aligned to ``text`` or to what was recognised."""
    raw = resample(samples, rate, RATE).tobytes()
    decoder = _decoder()
    if text is None:
        _run(decoder, raw)
        hyp = decoder.hyp()
        if hyp is None or not hyp.hypstr.strip():
            raise UsageError("no speech was recognised in the recording; give the transcript with --text", "--audio")
        text = hyp.hypstr
    words = _words(decoder, text)
    out = []
    for phone in _aligned(raw, words, True).get_alignment().phones():
        start, end = phone.start * FRAME, (phone.start + phone.duration) * FRAME
        viseme = lib.phoneme_viseme(phone.name, "arpabet") if phone.name != "SIL" else SILENCE
        out.append(Phone(start, end, viseme, phone.name))
    return out


def word_starts(samples: np.ndarray, rate: int, text: str) -> list[float]:
    """Start of each transcript word in the recording (seconds), for measuring alignment."""
    raw = resample(samples, rate, RATE).tobytes()
    decoder = _aligned(raw, _words(_decoder(), text), False)
    return [s.start_frame * FRAME for s in decoder.seg() if not s.word.startswith(("<", "["))]
