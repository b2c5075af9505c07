from __future__ import annotations

from pathlib import Path

import pytest
from mimika_presenter import TextPresenter, parse

from engine.ecs.components import SceneState
from engine.ecs.runtime import make_app
from engine.ecs.world import contraction
from engine.scene.build import load_scene

ROOT = Path(__file__).resolve().parents[4]
TEXT = "[joy] Good evening and welcome to the news.\n\n[sadness 0.6] Sadly it will rain.\nThat is all.\n"


def test_parse_tags_intensities_and_timing():
    lines = parse(TEXT)
    assert [(ln.mood, ln.intensity) for ln in lines] == [("joy", 1.0), ("sadness", 0.6), (None, 1.0)]
    assert lines[0].duration == pytest.approx(7 / 2.5)
    assert lines[1].start == pytest.approx(lines[0].duration)
    assert lines[2].duration == 1.5  # short lines last a minimum time


def test_plays_the_moods_over_time(tmp_path):
    (tmp_path / "news.txt").write_text(TEXT)
    scene = load_scene(ROOT / "data" / "default.yaml")
    app = make_app(scene)
    presenter = TextPresenter(tmp_path / "news.txt")
    presenter.plugin = True
    app.add_system(presenter)
    facs = app.get(SceneState).scene.spec.facs
    joy = facs.resolve({"joy": 1.0})
    sad = facs.resolve({"sadness": 0.6})
    key = next(n for n in joy if n not in sad and joy[n] > 0.2)
    for _ in range(60):  # 1 s: inside the joy line
        app.step(1 / 60)
    assert contraction(key).value == pytest.approx(min(joy[key], contraction(key).high), abs=1e-6)
    for _ in range(int(60 * 3.5)):  # into the sad line, past the blend
        app.step(1 / 60)
    assert contraction(key).value == pytest.approx(0.0, abs=1e-6)
    assert any("Sadly it will rain." in m for m in app.messages)
    for _ in range(60 * 4):  # past the end: neutral
        app.step(1 / 60)
    assert all(contraction(n).value == 0.0 for n in sad)
    assert app.disabled == {}
    app.stop()


def test_speaks_its_lines_in_their_moods(tmp_path):
    (tmp_path / "news.txt").write_text("[joy] Papa.\nBob.\n")
    app = make_app(load_scene(ROOT / "data" / "default.yaml"))
    presenter = TextPresenter(tmp_path / "news.txt", speak=True)
    presenter.plugin = True
    app.add_system(presenter)
    app.step(1 / 60)
    first, second = presenter.lines
    assert second.start == pytest.approx(first.duration) and 0.5 < first.duration < 2.0  # as long as the speech
    jaw, smile = [], []
    for _ in range(int(first.duration * 60)):
        app.step(1 / 60)
        jaw.append(contraction("jaw").value)
        smile.append(contraction("zygomatic_major_R").value)
    assert max(jaw) > 0.3 and min(smile[20:-5]) > 0.3  # it speaks ("a" opens the jaw) while it smiles
    assert app.disabled == {}
    app.stop()
