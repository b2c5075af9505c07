"""Key-frame timelines: easing curves (thesis 1.3.1), sampling, validation with file:line."""

from __future__ import annotations

import pytest

from engine.core.errors import SceneError
from engine.core.yamlio import parse_yaml
from engine.face.animation import EASINGS, Timeline
from engine.face.facs import Facs
from engine.face.library import load_facs


@pytest.fixture
def facs(tmp_path) -> Facs:
    doc = parse_yaml("action_units: {AU26: {muscles: {jaw: 0.5}}}\nexpressions: {open: {AU26: 2}}\n",
                     tmp_path / "s.yaml")
    return load_facs(doc["action_units"], doc["expressions"], tmp_path, "s.yaml", doc.key_lines,
                     ["jaw", "brow"])


def timeline(text: str, facs: Facs) -> Timeline:
    return Timeline.from_yaml(parse_yaml(text, "t.yaml"), facs, "t.yaml")


def test_easings():
    for f in (0.0, 0.25, 0.5, 0.8, 1.0):
        assert EASINGS["linear"](f) == f
        assert EASINGS["ease-in"](f) == pytest.approx(f * f)  # P = A(1 - f²) + B f²
    assert EASINGS["ease-in-out"](0.25) == pytest.approx(0.125)
    assert EASINGS["ease-in-out"](0.75) == pytest.approx(0.875)
    assert EASINGS["ease-in-out"](0.5) == pytest.approx(0.5)
    assert EASINGS["ease-out"](0.5) == pytest.approx(0.75)


def test_sample_interpolates_resolved_faces(facs):
    tl = timeline("""
fps: 10
interpolation: linear
keys:
  - {time: 0, face: {}}
  - {time: 1, face: {open: 1}}
  - {time: 3, face: {brow: 0.5}, interpolation: ease-in}
""", facs)
    assert tl.sample(-1) == {"jaw": 0.0, "brow": 0.0}
    assert tl.sample(0.5) == pytest.approx({"jaw": 0.5, "brow": 0.0})
    assert tl.sample(1.0) == pytest.approx({"jaw": 1.0, "brow": 0.0})
    # ease-in from key 2 to key 3 at f = 0.5: A(1 - 0.25) + B·0.25
    assert tl.sample(2.0) == pytest.approx({"jaw": 0.75, "brow": 0.125})
    assert tl.sample(9) == pytest.approx({"jaw": 0.0, "brow": 0.5})
    assert tl.frame_count == 31
    frames = list(tl.frames())
    assert frames[10][1] == pytest.approx(1.0) and frames[-1][1] == pytest.approx(3.0)


@pytest.mark.parametrize("text, line, message", [
    ("keys: []\n", 1, "at least one key"),
    ("keys:\n  - {time: 1}\n  - {time: 1}\n", 3, "must increase"),
    ("keys:\n  - {time: 0, face: {opn: 1}}\n", 2, "did you mean 'open'"),
    ("keys:\n  - {time: 0, face: {open: lots}}\n", 2, "must be a number"),
    ("keys:\n  - {time: 0, interpolation: bouncy}\n", 2, "must be one of"),
    ("fps: 0\nkeys:\n  - {time: 0}\n", 1, "greater than 0"),
    ("keys:\n  - {tme: 0}\n", 2, "did you mean 'time'"),
])
def test_errors(facs, text, line, message):
    with pytest.raises(SceneError) as err:
        timeline(text, facs)
    assert message in str(err.value)
    assert str(err.value).startswith(f"t.yaml:{line}:")
