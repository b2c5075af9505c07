"""Visemes as data: mouth shapes in action units with separate jaw and lip channels, and the phoneme tables.

A viseme library (``data/visemes.yaml``) holds the 15 visemes of Meta's OVRLipSync set, each as two face terms
(JALI's two axes, Edwards et al. 2016): ``jaw`` (how far the jaw opens) and ``lips`` (what the lips do: press,
round, stretch), resolved through the scene's FACS library like a timeline key; the co-articulation settings
of each channel (``engine.face.speech``); and two phoneme tables, espeak-ng's IPA phoneme names and the ARPAbet
of the CMU dictionary (PocketSphinx) → viseme. Stress marks and length marks are not part of a name here:
``phoneme_viseme`` strips them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from engine.core.errors import SceneError, did_you_mean
from engine.core.schema import Ctx, Field, check_mapping
from engine.core.yamlio import LineDict, load_yaml
from engine.face.facs import Facs

CHANNELS = ("jaw", "lips")
SILENCE = "sil"
MARKS = "ˈˌːˑ'\",%=_:"  # stress, length and syllable marks that espeak-ng puts on a phoneme name

CHANNEL_FIELDS = {
    "anticipation": Field("float", "seconds over which a viseme's dominance rises before its phoneme (Cohen & "
                                   "Massaro's anticipatory time constant)", default=0.06, extra={"positive": True}),
    "carryover": Field("float", "seconds over which it fades after the phoneme", default=0.06,
                       extra={"positive": True}),
    "scale": Field("float", "how much of the channel shows (JALI's slider: 1 articulated, 0.5 mumbled)",
                   default=1.0, extra={"min": 0.0, "max": 2.0}),
}
VISEME_FIELDS = {
    "name": Field("str", "what the viseme looks like"),
    "jaw": Field("mapping", "face terms of the jaw channel (AUs, expressions, muscles -> intensity)"),
    "lips": Field("mapping", "face terms of the lip channel"),
    "dominance": Field("float", "how strongly the viseme holds against its neighbours", default=1.0,
                       extra={"positive": True}),
    "anticipation": Field("float", "this viseme's own anticipation of the lip channel, in seconds (rounding "
                                   "starts early)", extra={"positive": True}),
    "closure": Field("bool", "the lips must meet: at the middle of the phoneme the face reaches this viseme "
                             "whatever its neighbours", default=False),
}
ACCENT_FIELDS = {
    "stress": Field("mapping", "face terms added on a stressed vowel (a brow accent)"),
    "stress_length": Field("float", "seconds of the accent's rise and fall", default=0.25, extra={"positive": True}),
    "blink": Field("mapping", "face terms of a blink"),
    "blink_length": Field("float", "seconds a blink takes", default=0.18, extra={"positive": True}),
    "blink_every": Field("float", "at least this many seconds between blinks (a blink falls in a pause)",
                         default=2.5, extra={"positive": True}),
}
LIBRARY_FIELDS = {
    "channels": Field("mapping", "co-articulation settings per channel: jaw, lips"),
    "visemes": Field("mapping", "viseme name -> its jaw and lip terms", required=True),
    "phonemes": Field("mapping", "espeak-ng IPA phoneme -> viseme", required=True),
    "arpabet": Field("mapping", "ARPAbet phone (CMU dictionary, PocketSphinx) -> viseme", required=True),
    "accents": Field("mapping", "brow accents on stressed syllables and blinks in pauses"),
    "closure_takes": Field("str_list", "terms (AUs, muscles) whose deformers a closure takes over from a mixed-in "
                                       "expression, so the lips meet in a smile too (default: the jaw channel's)"),
}


@dataclass
class Channel:
    anticipation: float
    carryover: float
    scale: float


@dataclass
class Viseme:
    name: str
    title: str
    targets: dict[str, dict[str, float]]  # channel -> deformer -> contraction
    dominance: float
    anticipation: float | None
    closure: bool


@dataclass
class Accents:
    stress: dict[str, float] = field(default_factory=dict)
    stress_length: float = 0.25
    blink: dict[str, float] = field(default_factory=dict)
    blink_length: float = 0.18
    blink_every: float = 2.5


@dataclass
class VisemeLibrary:
    visemes: dict[str, Viseme]
    channels: dict[str, Channel]
    phonemes: dict[str, str]  # IPA -> viseme
    arpabet: dict[str, str]
    accents: Accents
    closure_takes: list[str] = field(default_factory=list)  # deformer names
    file: str = ""

    @property
    def deformers(self) -> list[str]:
        """Every deformer a viseme moves, in a fixed order."""
        return list(dict.fromkeys(n for v in self.visemes.values() for t in v.targets.values() for n in t))

    def phoneme_viseme(self, phoneme: str, table: str = "phonemes") -> str:
        """The viseme of an espeak-ng IPA name (``ˈaɪ``) or an ARPAbet phone (``AY1``); unknown ones are silent."""
        if table == "arpabet":
            key = phoneme.rstrip("012").split("(")[0].upper()
            return self.arpabet.get(key, SILENCE)
        key = "".join(c for c in phoneme if c not in MARKS)
        if not key:
            return SILENCE
        if key in self.phonemes:
            return self.phonemes[key]
        # a name the table lacks (a rare diphthong, a syllabic mark): its first known letter decides
        for i in range(len(key), 0, -1):
            if key[:i] in self.phonemes:
                return self.phonemes[key[:i]]
        return SILENCE

    def target_matrix(self, channel: str, names: list[str]) -> np.ndarray:
        """(viseme, deformer) contractions of one channel, in ``self.visemes`` order."""
        out = np.zeros((len(self.visemes), len(names)))
        col = {n: i for i, n in enumerate(names)}
        for row, v in enumerate(self.visemes.values()):
            for name, value in v.targets[channel].items():
                out[row, col[name]] = value
        return out

    @staticmethod
    def load(path: Path | str, facs: Facs) -> VisemeLibrary:
        path = Path(path)
        if not path.is_file():
            raise SceneError(f"viseme library '{path}' not found", path, None)
        doc = load_yaml(path)
        return VisemeLibrary.from_yaml(doc, facs, str(path))

    @staticmethod
    def from_yaml(doc: object, facs: Facs, file: str) -> VisemeLibrary:
        ctx = Ctx(file)
        if doc is None:
            raise SceneError("the viseme library is empty; it needs 'visemes', 'phonemes' and 'arpabet'", file, 1)
        top = check_mapping(ctx, doc, LIBRARY_FIELDS, "the viseme library")
        channels = {}
        given = top["channels"] or LineDict()
        for key in given:
            if key not in CHANNELS:
                raise ctx.fail(f"unknown channel '{key}'{did_you_mean(key, CHANNELS)}; channels: jaw, lips",
                               given.line_of(key))
        for name in CHANNELS:
            values = check_mapping(ctx, given.get(name, _empty()), CHANNEL_FIELDS, f"channel '{name}'")
            channels[name] = Channel(values["anticipation"], values["carryover"], values["scale"])
        visemes: dict[str, Viseme] = {}
        items = top["visemes"]
        for name, item in items.items():
            values = check_mapping(ctx, item, VISEME_FIELDS, f"viseme '{name}'")
            targets = {ch: _resolve(ctx, facs, item, ch, values[ch]) for ch in CHANNELS}
            visemes[name] = Viseme(name, values["name"] or name, targets, values["dominance"],
                                   values["anticipation"], values["closure"])
        if SILENCE not in visemes:
            raise ctx.fail(f"the viseme library needs a '{SILENCE}' viseme (the mouth at rest)", items.line)
        tables = {}
        for table in ("phonemes", "arpabet"):
            mapping = top[table]
            for phoneme, viseme in mapping.items():
                if viseme not in visemes:
                    raise ctx.fail(f"{table} '{phoneme}': unknown viseme '{viseme}'{did_you_mean(str(viseme), visemes)}"
                                   f"; visemes: {', '.join(visemes)}", mapping.line_of(phoneme))
            tables[table] = {str(k): str(v) for k, v in mapping.items()}
        accents = Accents()
        if top["accents"] is not None:
            values = check_mapping(ctx, top["accents"], ACCENT_FIELDS, "accents")
            accents = Accents(_resolve(ctx, facs, top["accents"], "stress", values["stress"]), values["stress_length"],
                              _resolve(ctx, facs, top["accents"], "blink", values["blink"]), values["blink_length"],
                              values["blink_every"])
        if top["closure_takes"] is not None:
            terms = top["closure_takes"]
            takes = list(_resolve(ctx, facs, doc, "closure_takes", _terms_of(terms, doc.line_of("closure_takes"))))
        else:
            takes = list(dict.fromkeys(n for v in visemes.values() for n in v.targets["jaw"]))
        return VisemeLibrary(visemes, channels, tables["phonemes"], tables["arpabet"], accents, takes, file)


def _empty() -> LineDict:
    out = LineDict()
    out.line, out.key_lines = 1, {}
    return out


def _terms_of(names: list[str], line: int) -> LineDict:
    out = LineDict({n: 1.0 for n in names})
    out.line, out.key_lines = line, {}
    return out


def _resolve(ctx: Ctx, facs: Facs, parent: LineDict, key: str, terms: LineDict | None) -> dict[str, float]:
    if not terms:
        return {}
    clean: dict[str, float] = {}
    for term, value in terms.items():
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise ctx.fail(f"the intensity of '{term}' must be a number, got {value!r}", terms.line_of(term))
        clean[term] = float(value)
    hint = "" if facs.action_units else " (the scene has no action units: visemes need a rigged head, see `mimika rig`)"
    return facs.resolve(clean, lambda term, msg: ctx.fail(msg + hint, terms.line_of(term) if term in terms
                                                          else parent.line_of(key)))
