"""Parts inside the face (the bundled head's mouth sack, teeth and tongue): welded to the lips where they touch them
(mesh.follow), with an occlusion of their own and drawn from both sides (mesh.materials), with real GL."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import numpy as np
from PIL import Image

from engine.deform.evaluate import evaluate
from engine.export.morph import scene_influence
from engine.geometry.occlusion import with_material_occlusion
from engine.scene.build import load_scene
from tests.conftest import ROOT
from tests.test_gpu_cpu import TOLERANCE, gpu_and_cpu

DEFAULT = ROOT / "data" / "default.yaml"
FOLLOW = "  follow: [mouth]  # the sack's rim lies on the lips' inner margin: it moves with them\n"
MOUTH = "    mouth: {occlusion: 0.4, double_sided: true}\n"


def bundled(tmp_path, name: str, text: str | None = None):
    """The bundled scene (or ``text``, a changed copy of it) in tmp_path, its files named by absolute paths."""
    assert FOLLOW in DEFAULT.read_text() and MOUTH in DEFAULT.read_text(), "the lines these tests change"
    text = DEFAULT.read_text() if text is None else text
    for key, value in (("obj", "head/head.obj"), ("landmarks", "head/landmarks.yaml"),
                       ("action_units", "facs.yaml"), ("expressions", "facs.yaml")):
        text = text.replace(f"{key}: {value}\n", f"{key}: {ROOT / 'data' / value}\n")
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    return path


def fear(scene) -> np.ndarray:
    """The contraction per deformer of the fear preset (a mouth stretched open: AU20, AU25, AU26)."""
    weights = scene.spec.facs.resolve({"expression fear": 1.0})
    return np.array([np.clip(weights.get(d.name, 0.0), *d.range) for d in scene.spec.deformers])


def test_the_sack_rim_moves_with_the_lips_it_lies_on(gl_window, tmp_path):
    scene = load_scene(bundled(tmp_path, "follow"))
    followers, leaders = scene.context.welded
    assert len(followers) > 100, "the sack's whole rim lies on the lips' inner margin"
    assert np.array_equal(scene.mesh.rest[followers], scene.mesh.rest[leaders])
    c = fear(scene)
    moved = evaluate(scene.mesh.rest, scene.mesh.normals, scene_influence(scene), c)[0] - scene.mesh.rest
    assert np.abs(moved[leaders]).max() > 0.3, "fear moves the lips' inner margin"
    assert np.abs(moved[followers] - moved[leaders]).max() < 1e-9
    gpu, cpu, *_ = gpu_and_cpu(scene, c)
    assert np.abs(gpu - cpu).max() <= TOLERANCE * scene.mesh.size
    # without the weld the rim stays with the sack: the lip corners, stretched by fear, leave it behind
    loose = load_scene(bundled(tmp_path, "loose", DEFAULT.read_text().replace(FOLLOW, "")))
    assert len(loose.context.welded[0]) == 0
    apart = evaluate(loose.mesh.rest, loose.mesh.normals, scene_influence(loose), fear(loose))[0] - loose.mesh.rest
    assert np.linalg.norm(apart[followers] - apart[leaders], axis=1).max() > 0.2


def test_follow_names_objects_of_the_mesh(tmp_path):
    path = bundled(tmp_path, "bad", DEFAULT.read_text().replace(FOLLOW, "  follow: [mouht]\n"))
    out = subprocess.run([sys.executable, "-m", "game", "check", str(path)], capture_output=True, text=True,
                         cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    assert out.returncode == 2 and "Traceback" not in out.stderr
    line = 1 + DEFAULT.read_text().split("\n").index(FOLLOW.rstrip("\n"))
    assert f"bad.yaml:{line}" in out.stderr and "'follow' names object 'mouht'" in out.stderr
    assert "did you mean 'mouth'" in out.stderr


def test_a_material_with_its_own_occlusion_takes_it(tmp_path):
    scene = load_scene(bundled(tmp_path, "scene"))
    baked = np.random.default_rng(1).uniform(0.0, 1.0, len(scene.mesh.rest)).astype(np.float32)
    given = with_material_occlusion(baked, scene.mesh)
    mouth, skin = scene.mesh.part_positions["mouth"], scene.mesh.positions_of(["skin"])
    assert np.all(given[mouth] == np.float32(0.4))
    assert np.array_equal(given[skin], baked[skin]), "the skin keeps what was baked"


def _render(path, out, *extra: str, size: int = 256) -> np.ndarray:
    result = subprocess.run([sys.executable, "-m", "game", "render", str(path), "--out", str(out), "--size",
                             f"{size}x{size}", "--no-plugins", *extra], capture_output=True, text=True, cwd=ROOT,
                            env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=300)
    assert result.returncode == 0, result.stderr
    return np.asarray(Image.open(out).convert("RGB")).astype(np.int64)


def test_the_mouth_inside_is_as_dark_as_its_material_says(tmp_path):
    text = DEFAULT.read_text()
    wide = ("--au", "AU26=1", "--au", "AU25=1")
    images = {value: _render(bundled(tmp_path, f"occ{value}", text.replace(MOUTH, f"    mouth: {{occlusion: {value}, "
                                                                        "double_sided: true}\n")),
                             tmp_path / f"occ{value}.png", *wide) for value in (0, 1)}
    darker = (images[0] - images[1]).max(axis=2)
    assert (darker > 15).sum() > 100, "the open mouth's sack, teeth and tongue darken"
    assert (darker < -2).sum() == 0, "and nothing brightens"
    assert (np.abs(darker)[:80] > 2).sum() == 0, "the brows and above are the skin's own"


def test_the_sack_is_seen_from_both_sides_where_the_corners_stretch(tmp_path):
    """Fear stretches the lip corners open past the sack's walls, which are then seen from behind: culled, they
    opened holes onto the background at both corners; drawn from both sides they close."""
    text = DEFAULT.read_text()
    holes = {}
    for sided in ("true", "false"):
        image = _render(bundled(tmp_path, f"sided_{sided}", text.replace(
            MOUTH, f"    mouth: {{occlusion: 0.4, double_sided: {sided}}}\n")), tmp_path / f"{sided}.png",
            "--expression", "fear", size=512)
        background = image[0, 0]
        face = image[350:430, 180:335]  # the open mouth and the skin around it, well inside the outline
        holes[sided] = int((np.abs(face - background).max(axis=2) <= 2).sum())
    assert holes["false"] > 40 and holes["true"] == 0, holes


def test_check_says_what_follow_welds_and_warns_where_nothing_is(tmp_path):
    path = bundled(tmp_path, "warn", DEFAULT.read_text().replace(FOLLOW, "  follow: [mouth, eye_L]\n"))
    out = subprocess.run([sys.executable, "-m", "game", "check", str(path)], capture_output=True, text=True,
                         cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    assert out.returncode == 0, out.stderr
    welded = re.search(r"follow mouth: (\d+) vertices", out.stdout)
    assert welded and int(welded.group(1)) > 100 and "follow eye_L: 0 vertices" in out.stdout
    assert "'follow' names 'eye_L', but none of its vertices lies on a vertex of the selectable" in out.stderr
    assert "'mouth'" not in out.stderr
