"""The free-form zone shapes, ellipse and polygon: their selection and falloff against hand-made cases, the GPU
against the numpy twin, and every command on a scene that uses them."""

from __future__ import annotations

import numpy as np

from engine.deform.evaluate import evaluate
from engine.deform.kinds.ellipse import elliptic_radius
from engine.deform.kinds.polygon import edge_distance, in_polygon
from engine.scene.build import load_scene
from tests.conftest import ROOT
from tests.test_gpu_cpu import TOLERANCE, gpu_and_cpu

SHAPES = """\
mesh:
  obj: {root}/data/head/head.obj
  draw: [skin, eye_L, eye_R, mouth, ear_L, ear_R]
  select: [skin]
landmarks: {root}/data/head/landmarks.yaml
zones:
  - name: cheek_R
    shape: ellipse
    center: {{at: cheek_R, offset: [0, 0.5, 0]}}
    radii: [1.8, 1.4]
    keys: {{increase: Y, decrease: U}}
  - name: chin_zone
    shape: polygon
    corners: [{{at: chin, offset: [-2, 1.5, 0]}}, {{at: chin, offset: [2, 1.5, 0]}}, {{at: chin, offset: [0, 0.4, 0]}},
              {{at: chin, offset: [2.5, -0.5, 0]}}, {{at: chin, offset: [-2.5, -0.5, 0]}}]
    depth_pad: 2
    direction: [0, 0, 1]
    amount: 0.8
"""


def shapes_scene(tmp_path):
    path = tmp_path / "shapes.yaml"
    path.write_text(SHAPES.format(root=ROOT))
    return path


def test_polygon_inside_test_handles_a_concave_outline():
    corners = np.array([[0, 0, 0], [4, 0, 0], [4, 4, 0], [2, 1, 0], [0, 4, 0]], float)  # a notch at the top
    pts = np.array([[1, 1, 0], [2, 3, 0], [3, 2, 0], [5, 1, 0], [2, 0.5, 0]], float)
    assert in_polygon(pts, corners).tolist() == [True, False, True, False, True]
    assert np.allclose(edge_distance(np.array([[2.0, 0.5, 0.0]]), corners), 0.5)


def test_ellipse_radius_is_one_on_the_rim():
    u, v = np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    pts = np.array([[2.0, 0, 0], [0, 1.0, 0], [1.0, 0.5, 5.0], [0, 0, 0]])
    assert np.allclose(elliptic_radius(pts, np.zeros(3), u, v, (2.0, 1.0)), [1.0, 1.0, np.sqrt(0.5), 0.0])


def test_free_form_zones_fade_to_zero_at_their_rim(tmp_path):
    scene = load_scene(shapes_scene(tmp_path))
    for basis in scene.bases:
        moved = np.linalg.norm(basis.delta, axis=1)
        assert moved.max() > 0.2, "the middle moves"
        assert np.sort(moved)[: max(len(moved) // 20, 1)].max() < 0.1 * moved.max(), "the rim barely does"


def test_gpu_equals_cpu_for_the_new_shapes(gl_window, tmp_path):
    scene = load_scene(shapes_scene(tmp_path))
    gpu, cpu, gpu_n, cpu_n, rest = gpu_and_cpu(scene, np.array([0.8, -0.6]))
    assert np.linalg.norm(cpu - rest, axis=1).max() > 0.2
    assert np.abs(gpu - cpu).max() <= TOLERANCE * scene.mesh.size
    assert np.abs(gpu_n - cpu_n).max() <= 1e-3
    positions, _ = evaluate(scene.mesh.rest, scene.mesh.normals, scene_influence(scene), np.array([0.8, -0.6]))
    assert np.allclose(positions[scene.mesh.vertex_pos], cpu)


def scene_influence(scene):
    from engine.export.morph import scene_influence as influence

    return influence(scene)


def test_the_new_shapes_check_render_and_export(tmp_path):
    import os
    import subprocess
    import sys

    path = shapes_scene(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}

    def mimika(*args):
        return subprocess.run([sys.executable, "-m", "game", *args], capture_output=True, text=True, env=env,
                              cwd=tmp_path, timeout=300)

    check = mimika("check", str(path))
    assert check.returncode == 0 and " ellipse " in check.stdout and " polygon " in check.stdout, check.stderr
    for extra in (["--zones"], ["--set", "cheek_R=1", "--set", "chin_zone=-1"]):
        assert mimika("render", str(path), "--out", str(tmp_path / "a.png"), "--size", "64x64", "--no-plugins",
                      *extra).returncode == 0
    assert mimika("export", str(path), "--out", str(tmp_path / "a.glb")).returncode == 0
