"""Action units and expressions as data: resolution, validation with file:line, and saving a face."""

from __future__ import annotations

from pathlib import Path

import pytest

from engine.core.errors import MimikaError, SceneError, UsageError
from engine.core.yamlio import load_yaml, parse_yaml
from engine.face.library import load_facs
from engine.face.save import save_expression
from engine.scene.spec import load_scene_spec

ROOT = Path(__file__).resolve().parents[1]
DEFORMERS = ["zyg_R", "zyg_L", "jaw", "brow_R", "brow_L", "procerus"]
LIBRARY = """\
action_units:
  AU12: {name: lip corner puller, R: {zyg_R: 1.0}, L: {zyg_L: 1.0}}
  AU4: {muscles: {procerus: 0.6}, R: {brow_R: -1}, L: {brow_L: -1}}
  AU26: {name: jaw drop, muscles: {jaw: 0.5}}
expressions:
  joy: {AU12: 1.0, AU26: 0.2}
  grin: {joy: 1.0, AU12L: 0.5}
  smirk: {expression joy: 0.5, jaw: 0.1}
"""


def facs_from(tmp_path: Path, text: str = LIBRARY):
    path = tmp_path / "facs.yaml"
    path.write_text(text)
    lines = {"action_units": 3, "expressions": 4}
    return load_facs("facs.yaml", "facs.yaml", tmp_path, str(tmp_path / "scene.yaml"), lines, DEFORMERS)


def test_resolve_sums_terms_and_sides(tmp_path):
    facs = facs_from(tmp_path)
    assert facs.resolve({"AU12": 0.8}) == {"zyg_R": 0.8, "zyg_L": 0.8}
    assert facs.resolve({"AU12L": 0.5}) == {"zyg_L": 0.5}
    # one side fires shared muscles at half weight, so both halves add up to the whole
    assert facs.resolve({"AU4R": 1.0}) == {"procerus": 0.3, "brow_R": -1.0}
    assert facs.resolve({"AU4R": 1, "AU4L": 1}) == pytest.approx(facs.resolve({"AU4": 1}))
    assert facs.resolve({"expression joy": 1.0, "AU12R": 0.2}) == pytest.approx(
        {"zyg_R": 1.2, "zyg_L": 1.0, "jaw": 0.1})
    assert facs.resolve({"grin": 1.0}) == pytest.approx({"zyg_R": 1.0, "zyg_L": 1.5, "jaw": 0.1})
    assert facs.resolve({"smirk": 2.0}) == pytest.approx({"zyg_R": 1.0, "zyg_L": 1.0, "jaw": 0.3})
    assert facs.resolve({"jaw": 0.3}) == {"jaw": 0.3}


def test_unknown_terms_suggest(tmp_path):
    facs = facs_from(tmp_path)
    with pytest.raises(MimikaError, match="did you mean 'AU12'"):
        facs.resolve({"AU12X": 1})
    with pytest.raises(MimikaError, match="has no sides"):
        facs.resolve({"AU26L": 1})
    with pytest.raises(MimikaError, match="unknown expression 'jy'.*did you mean 'joy'"):
        facs.resolve({"expression jy": 1})


@pytest.mark.parametrize("text, line, message", [
    ("action_units:\n  AU1: {R: {frontalis_R: 1}}\n", 2, "no zone or muscle of the scene"),
    ("action_units:\n  AU1: {R: {zyg_R: 1}, sides: 2}\n", 2, "unknown key 'sides'"),
    ("action_units:\n  AU1: {name: x}\n", 2, "needs 'muscles', 'R' or 'L'"),
    ("action_units:\n  AU1:\n    R: {zyg_R: high}\n", 3, "must be a number"),
    ("expressions:\n  joy: {AU12: 1}\n", 2, "unknown action unit, expression or muscle 'AU12'"),
    ("expressions:\n  a: {b: 1}\n  b: {a: 1}\n", 3, "includes itself"),
    ("expressions:\n  zyg_R: {jaw: 1}\n", 2, "has the name of a muscle"),
    ("expressions:\n  joy: {jaw: yes}\n", 2, "must be a number"),
])
def test_library_errors_have_file_and_line(tmp_path, text, line, message):
    with pytest.raises(SceneError) as err:
        facs_from(tmp_path, text)
    assert message in str(err.value)
    assert str(err.value).startswith(f"{tmp_path / 'facs.yaml'}:{line}:")


def test_shared_library_loads_with_every_scene_that_uses_it():
    for scene in ("tests/scenes/makehuman.yaml", "tests/scenes/ict.yaml"):
        spec = load_scene_spec(ROOT / scene)
        facs = spec.facs
        for au in ("AU1", "AU2", "AU4", "AU5", "AU6", "AU7", "AU9", "AU10", "AU12", "AU14", "AU15", "AU16",
                   "AU17", "AU20", "AU23", "AU26", "AU43", "AU45", "AU25", "AU27", "AU18", "AU22"):
            assert au in facs.action_units, (scene, au)
        assert set(facs.expressions) >= {"surprise", "fear", "anger", "joy", "sadness", "disgust", "contempt"}
        for name in facs.expressions:
            assert facs.resolve({name: 1.0})


def test_inline_and_list_sources(tmp_path):
    (tmp_path / "a.yaml").write_text("AU26: {muscles: {jaw: 0.5}}\n")
    doc = parse_yaml("action_units: [a.yaml, {AU27: {muscles: {jaw: 1}}}]\nexpressions: {open: {AU27: 1}}\n",
                     tmp_path / "s.yaml")
    facs = load_facs(doc["action_units"], doc["expressions"], tmp_path, str(tmp_path / "s.yaml"),
                     doc.key_lines, DEFORMERS)
    assert facs.resolve({"open": 1, "AU26": 1}) == {"jaw": 1.5}


def test_scene_level_errors(tmp_path):
    scene = tmp_path / "scene.yaml"
    scene.write_text("mesh: {obj: x.obj}\naction_units: missing.yaml\n")
    with pytest.raises(SceneError, match=r"scene.yaml:2: 'action_units' file 'missing.yaml' not found"):
        load_scene_spec(scene)
    scene.write_text("mesh: {obj: x.obj}\nexpressions: 3\n")
    with pytest.raises(SceneError, match=r"scene.yaml:2: 'expressions' must be a file path"):
        load_scene_spec(scene)


USER = """\
# my faces — keep this comment
expressions:
  # a wide one
  wide:
    jaw: 0.5   # half open

  calm: {zyg_R: 0.1}
other: 1   # a later section stays
"""


def test_save_expression_keeps_comments_and_entries(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text(USER)
    save_expression(path, "smile", {"zyg_R": 0.8, "zyg_L": 0.75})
    save_expression(path, "wide", {"jaw": 0.9})
    text = path.read_text()
    assert "# my faces — keep this comment" in text and "# a wide one" in text and "other: 1" in text
    doc = load_yaml(path)
    assert doc["expressions"] == {"wide": {"jaw": 0.9}, "calm": {"zyg_R": 0.1},
                                  "smile": {"zyg_R": 0.8, "zyg_L": 0.75}}
    assert doc["other"] == 1
    assert "half open" not in text  # the replaced block is gone, its neighbours are not
    assert list(tmp_path.iterdir()) == [path]  # no temporary file left behind


def test_save_expression_creates_a_file_and_rejects_bad_names(tmp_path):
    path = tmp_path / "new.yaml"
    save_expression(path, "first", {"jaw": 0.2})
    save_expression(path, "second", {})
    assert load_yaml(path)["expressions"] == {"first": {"jaw": 0.2}, "second": {}}
    with pytest.raises(UsageError):
        save_expression(path, "no spaces", {"jaw": 1})
    bare = tmp_path / "bare.yaml"
    bare.write_text("expressions: {}\n")
    save_expression(bare, "x", {"jaw": 1})
    assert load_yaml(bare)["expressions"] == {"x": {"jaw": 1.0}}
