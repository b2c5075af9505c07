"""Text → speech with espeak-ng through ctypes, with each phoneme's start taken from the synthesiser's events.

espeak-ng runs synchronously (``AUDIO_OUTPUT_SYNCHRONOUS``) with phoneme events on
(``espeakINITIALIZE_PHONEME_EVENTS``) and IPA names (``espeakINITIALIZE_PHONEME_IPA``): its callback receives the
audio in blocks and an ``espeakEVENT_PHONEME`` per phoneme with its position in the audio, so the face's timing
is the sound's by construction. The library and its data come from the ``espeakng-loader`` wheel (PyPI), or
else from the system's ``libespeak-ng.so.1`` (Debian ``libespeak-ng1``).
"""

from __future__ import annotations

import ctypes
import ctypes.util
from dataclasses import dataclass

import numpy as np

from engine.core.errors import MimikaError

AUDIO_OUTPUT_SYNCHRONOUS = 2
INITIALIZE_PHONEME_EVENTS = 0x0001
INITIALIZE_PHONEME_IPA = 0x0002
POS_CHARACTER = 1
CHARS_AUTO = 0
EVENT_LIST_TERMINATED, EVENT_WORD, EVENT_END, EVENT_MSG_TERMINATED, EVENT_PHONEME = 0, 1, 5, 6, 7
PARAM_RATE, PARAM_PITCH = 1, 3
STRESS = ("ˈ", "ˌ")
LEAD = 0.2  # seconds of silence around the speech: the face starts at rest, anticipates the first sound, and
# comes back to rest after the last
INSTALL = "pip install 'mimika[speech]' (espeakng-loader), or apt-get install libespeak-ng1"


class _Id(ctypes.Union):
    _fields_ = [("number", ctypes.c_int), ("name", ctypes.c_char_p), ("string", ctypes.c_char * 8)]


class _Event(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("unique_identifier", ctypes.c_uint), ("text_position", ctypes.c_int),
                ("length", ctypes.c_int), ("audio_position", ctypes.c_int), ("sample", ctypes.c_int),
                ("user_data", ctypes.c_void_p), ("id", _Id)]


_CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.POINTER(ctypes.c_short), ctypes.c_int, ctypes.POINTER(_Event))


@dataclass
class PhonemeEvent:
    time: float  # seconds from the start of the audio (the event's sample index / rate)
    position: float  # the event's own audio_position, seconds (rounded to ms by espeak-ng)
    name: str  # IPA, with espeak-ng's stress marks; '' for a pause
    word: int  # index of the word it belongs to


@dataclass
class Speech:
    samples: np.ndarray  # int16 mono
    rate: int  # samples per second
    phonemes: list[PhonemeEvent]
    words: list[float]  # start of each word, seconds

    @property
    def duration(self) -> float:
        return len(self.samples) / self.rate


class _Engine:
    """The loaded library (espeak-ng keeps global state: one per process)."""

    def __init__(self) -> None:
        path, data = _find_library()
        try:
            self.lib = ctypes.CDLL(path)
        except OSError as exc:
            raise MimikaError(f"cannot load espeak-ng ({path}): {exc}; {INSTALL}") from None
        lib = self.lib
        lib.espeak_Initialize.restype = ctypes.c_int
        lib.espeak_Initialize.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_char_p, ctypes.c_int]
        lib.espeak_SetVoiceByName.argtypes = [ctypes.c_char_p]
        lib.espeak_SetParameter.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int]
        lib.espeak_Synth.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_uint, ctypes.c_int, ctypes.c_uint,
                                     ctypes.c_uint, ctypes.c_void_p, ctypes.c_void_p]
        self.rate = lib.espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, data.encode() if data else None,
                                          INITIALIZE_PHONEME_EVENTS | INITIALIZE_PHONEME_IPA)
        if self.rate <= 0:
            raise MimikaError(f"espeak-ng did not start (data folder {data or 'the default'}); {INSTALL}")
        self._blocks: list[np.ndarray] = []
        self._events: list[tuple[int, int, int, str]] = []
        self._callback = _CALLBACK(self._receive)  # kept referenced: the library calls it
        lib.espeak_SetSynthCallback(self._callback)

    def _receive(self, wav, count: int, events) -> int:
        if count > 0:
            self._blocks.append(np.ctypeslib.as_array(wav, (count,)).copy())
        i = 0
        while events[i].type != EVENT_LIST_TERMINATED:
            ev = events[i]
            if ev.type in (EVENT_PHONEME, EVENT_WORD):
                raw = ctypes.string_at(ctypes.addressof(ev) + _Event.id.offset, 8).split(b"\0")[0]
                self._events.append((ev.type, ev.sample, ev.audio_position, raw.decode("utf-8", "replace")))
            i += 1
        return 0

    def synthesize(self, text: str, voice: str, rate: int, pitch: int) -> Speech:
        if self.lib.espeak_SetVoiceByName(voice.encode()) != 0:
            raise MimikaError(f"espeak-ng has no voice '{voice}' (try en-us, en-gb, de, fr, es)")
        self.lib.espeak_SetParameter(PARAM_RATE, rate, 0)
        self.lib.espeak_SetParameter(PARAM_PITCH, pitch, 0)
        self._blocks, self._events = [], []
        data = text.encode("utf-8") + b"\0"
        if self.lib.espeak_Synth(data, len(data), 0, POS_CHARACTER, 0, CHARS_AUTO, None, None) != 0:
            raise MimikaError("espeak-ng could not synthesise the text")
        samples = np.concatenate(self._blocks) if self._blocks else np.zeros(0, np.int16)
        phonemes: list[PhonemeEvent] = []
        words: list[float] = []
        for kind, sample, position, name in self._events:
            t = sample / self.rate  # the sample index: exact, where audio_position is rounded to ms
            if kind == EVENT_WORD:
                words.append(t)
            else:
                phonemes.append(PhonemeEvent(t, position / 1000.0, name, max(len(words) - 1, 0)))
        return Speech(samples.astype(np.int16), self.rate, phonemes, words)


_ENGINE: _Engine | None = None


def _find_library() -> tuple[str, str | None]:
    try:
        import espeakng_loader
    except ImportError:
        path = ctypes.util.find_library("espeak-ng")
        if path is None:
            raise MimikaError(f"speech needs espeak-ng, which is not installed: {INSTALL}") from None
        return path, None
    return espeakng_loader.get_library_path(), espeakng_loader.get_data_path()


def synthesize(text: str, voice: str = "en-us", rate: int = 160, pitch: int = 50, lead: float = LEAD) -> Speech:
    """Speak ``text``: the audio and every phoneme's start (``rate`` in words per minute, ``pitch`` 0-99), after
    ``lead`` seconds of silence (and before as many at the end)."""
    global _ENGINE
    if not text.strip():
        raise MimikaError("there is no text to speak")
    if _ENGINE is None:
        _ENGINE = _Engine()
    speech = _ENGINE.synthesize(text, voice, rate, pitch)
    pad = int(round(lead * speech.rate))
    if pad:
        shift = pad / speech.rate
        speech.samples = np.concatenate([np.zeros(pad, np.int16), speech.samples, np.zeros(pad, np.int16)])
        for ev in speech.phonemes:
            ev.time += shift
            ev.position += shift
        speech.words = [w + shift for w in speech.words]
    return speech
