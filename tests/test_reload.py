"""Live editing: a saved scene re-validates, re-selects only what changed, and keeps contractions."""

from __future__ import annotations

import os
import time

import numpy as np
import pytest

from engine.ecs.components import DeformState
from engine.ecs.reload import ReloadStatus, SceneWatcher
from engine.ecs.runtime import make_app
from engine.ecs.world import contraction, names, set_contraction
from engine.scene.build import load_scene
from tests.helpers import GRID_SCENE, grid_scene

NEW_ZONE = """\
  - name: added
    shape: triangle
    corners: [[-0.2, -0.3, 0.6], [-0.9, 0.1, -0.2], [-0.9, -0.7, -0.2]]
    keys: {increase: T, decrease: G}
"""


def save(path, text: str) -> None:
    path.write_text(text)
    stamp = time.time() + 1  # a new mtime even within the file system's timestamp resolution
    os.utime(path, (stamp, stamp))


@pytest.fixture
def live(tmp_path):
    path = grid_scene(tmp_path)
    app = make_app(load_scene(path))
    watcher = SceneWatcher(interval=0.0)
    app.add_system(watcher)
    app.step(1 / 60)
    yield app, path
    app.stop()


def test_adding_a_zone_keeps_values_and_rebuilds_only_it(live):
    app, path = live
    set_contraction("rect", 0.5)
    save(path, GRID_SCENE.replace("  - name: overlap", NEW_ZONE + "  - name: overlap"))
    app.step(1 / 60)
    status = app.get(ReloadStatus)
    assert status.error is None and status.last_changed == ["added"]
    assert names() == ["rect", "tri", "added", "overlap"]
    assert contraction("rect").value == 0.5
    assert app.get(DeformState).influence.deformers == 4


def test_changing_a_zone_rebuilds_it_and_moving_lines_does_not(live):
    app, path = live
    save(path, "# a comment that shifts every line\n" + GRID_SCENE)
    app.step(1 / 60)
    assert app.get(ReloadStatus).last_changed == []
    save(path, GRID_SCENE.replace("[0.8, -0.7, -0.2]]", "[0.9, -0.8, -0.2]]"))
    app.step(1 / 60)
    assert app.get(ReloadStatus).last_changed == ["tri"]


def test_a_broken_edit_keeps_the_running_scene(live):
    app, path = live
    before = app.get(DeformState).influence
    save(path, GRID_SCENE.replace("    shape: triangle", "    shape: trangle"))
    app.step(1 / 60)
    status = app.get(ReloadStatus)
    assert status.error and "scene.yaml:10:" in status.error and "did you mean 'triangle'" in status.error
    assert names() == ["rect", "tri", "overlap"]
    assert app.get(DeformState).influence is before
    save(path, GRID_SCENE.replace("[5, 5", "[5, 5").replace("- name: overlap", "- name: overlap2"))
    app.step(1 / 60)
    assert status.error is None and "overlap2" in names()


def test_a_zone_that_selects_nothing_is_refused_whole(live):
    app, path = live
    bad = GRID_SCENE.replace("[[-0.5, 0.2, -0.2], [0.5, 0.2, -0.2], [0.5, 0.8, 0.6], [-0.5, 0.8, 0.6]]",
                             "[[5, 5, -0.2], [6, 5, -0.2], [6, 6, 0.6], [5, 6, 0.6]]")
    save(path, bad.replace("- name: overlap", "- name: renamed"))
    app.step(1 / 60)
    assert "selects no vertex" in app.get(ReloadStatus).error
    assert names() == ["rect", "tri", "overlap"]


def test_removed_zone_disappears_and_deformation_stays_consistent(live):
    app, path = live
    save(path, GRID_SCENE[:GRID_SCENE.index("  - name: overlap")])
    app.step(1 / 60)
    assert names() == ["rect", "tri"]
    state = app.get(DeformState)
    assert state.influence.deformers == 2 and np.all(state.influence.deformer < 2)
