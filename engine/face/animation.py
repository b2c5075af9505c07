"""Key-frame animation: a YAML timeline of faces (AU / expression / muscle sets) at times, interpolated.

    fps: 30                      # frames per second when rendering (default 30)
    interpolation: ease-in-out   # default for every segment: linear, ease-in, ease-out, ease-in-out, step
    keys:
      - {time: 0, face: {}}                        # the neutral face
      - {time: 1.0, face: {joy: 1.0}}
      - time: 2.5
        face: {expression surprise: 1, AU26: 0.3}
        interpolation: ease-in                     # how the segment *arriving* at this key moves

Each key's face is resolved to contractions once (engine.face.facs), so sampling is a blend of two vectors:
P = A·(1 − g(f)) + B·g(f), with f the fraction of the segment and g the easing — for ease-in the thesis'
quadratic P = A(1 − f²) + B f² (1.3.1). Before the first key the face holds the first key, after the last the last.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

from engine.core.errors import SceneError
from engine.core.schema import Ctx, Field, check_mapping
from engine.core.yamlio import LineDict, LineList, load_yaml
from engine.face.facs import Facs

EASINGS: dict[str, Callable[[float], float]] = {
    "linear": lambda f: f,
    "ease-in": lambda f: f * f,  # thesis 1.3.1: P = A(1 - f²) + B f²
    "ease-out": lambda f: 1.0 - (1.0 - f) ** 2,
    "ease-in-out": lambda f: 2.0 * f * f if f < 0.5 else 1.0 - 2.0 * (1.0 - f) ** 2,
    "step": lambda f: 1.0 if f >= 1.0 else 0.0,
}

TIMELINE_FIELDS = {
    "fps": Field("float", "frames per second when rendering", default=30.0, extra={"positive": True}),
    "interpolation": Field("str", "default easing of every segment", default="ease-in-out",
                           extra={"choices": tuple(EASINGS)}),
    "duration": Field("float", "length in seconds (default: the last key's time)", extra={"positive": True}),
    "keys": Field("list", "key frames, in increasing time", required=True),
}
KEY_FIELDS = {
    "time": Field("float", "seconds from the start", required=True, extra={"min": 0.0}),
    "face": Field("mapping", "action units, expressions or muscles -> intensity ({} is neutral)", default=None),
    "interpolation": Field("str", "easing of the segment that arrives at this key",
                           extra={"choices": tuple(EASINGS)}),
}


@dataclass
class Key:
    time: float
    values: dict[str, float]  # contraction per deformer name
    easing: str
    line: int


@dataclass
class Timeline:
    keys: list[Key]
    fps: float
    duration: float
    names: list[str]  # every deformer any key sets (the others stay at 0)
    path: Path | None = None

    @staticmethod
    def load(path: Path | str, facs: Facs) -> Timeline:
        path = Path(path)
        doc = load_yaml(path)
        return Timeline.from_yaml(doc, facs, str(path), path)

    @staticmethod
    def from_yaml(doc: object, facs: Facs, file: str, path: Path | None = None) -> Timeline:
        ctx = Ctx(file)
        if doc is None:
            raise SceneError("the timeline is empty; it needs 'keys'", file, 1)
        top = check_mapping(ctx, doc, TIMELINE_FIELDS, "the timeline")
        items = top["keys"]
        assert isinstance(items, LineList)
        if not items:
            raise ctx.fail("'keys' needs at least one key frame", doc.line_of("keys"))  # type: ignore[attr-defined]
        keys: list[Key] = []
        for i, item in enumerate(items):
            values = check_mapping(ctx, item, KEY_FIELDS, f"key frame {i + 1}")
            line = items.line_of(i)
            if keys and values["time"] <= keys[-1].time:
                raise ctx.fail(f"key frame times must increase: {values['time']:g} comes after "
                               f"{keys[-1].time:g} (line {keys[-1].line})", item.line_of("time"))
            face = values["face"] or LineDict()
            terms: dict[str, float] = {}
            for term, value in face.items():
                if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
                    raise ctx.fail(f"the intensity of '{term}' must be a number, got {value!r}",
                                   face.line_of(term))
                terms[term] = float(value)
            resolved = facs.resolve(terms, lambda term, msg, face=face, line=line:
                                    SceneError(msg, file, face.line_of(term) if face else line))
            keys.append(Key(values["time"], resolved, values["interpolation"] or top["interpolation"], line))
        names = list(dict.fromkeys(n for k in keys for n in k.values))
        duration = top["duration"] if top["duration"] is not None else keys[-1].time
        return Timeline(keys, top["fps"], duration, names, path)

    def sample(self, t: float) -> dict[str, float]:
        """Contraction of every animated deformer at time ``t`` seconds."""
        keys = self.keys
        if t <= keys[0].time:
            return {n: keys[0].values.get(n, 0.0) for n in self.names}
        if t >= keys[-1].time:
            return {n: keys[-1].values.get(n, 0.0) for n in self.names}
        hi = next(i for i, k in enumerate(keys) if k.time > t)
        a, b = keys[hi - 1], keys[hi]
        g = EASINGS[b.easing]((t - a.time) / (b.time - a.time))
        return {n: a.values.get(n, 0.0) * (1.0 - g) + b.values.get(n, 0.0) * g for n in self.names}

    @property
    def frame_count(self) -> int:
        return int(math.floor(self.duration * self.fps + 1e-9)) + 1

    def frames(self) -> Iterator[tuple[int, float, dict[str, float]]]:
        """(frame number, time, contractions) for every frame from 0 to the duration."""
        for i in range(self.frame_count):
            t = i / self.fps
            yield i, t, self.sample(t)
