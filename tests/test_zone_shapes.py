"""The free-form zone shapes, ellipse, polygon and painted: their selection and falloff against hand-made cases, the GPU
against the numpy twin, and every command on a scene that uses them."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from engine.deform.evaluate import evaluate
from engine.deform.kinds.ellipse import elliptic_radius
from engine.deform.kinds.polygon import edge_distance, in_polygon
from engine.scene.build import load_scene
from tests.conftest import ROOT
from tests.test_gpu_cpu import TOLERANCE, gpu_and_cpu

# The bundled head, read from the repository whatever the scene file's folder ({root}: the checkout).
HEAD_MESH = """\
mesh:
  obj: {root}/data/head/head.obj
  draw: [skin, eye_L, eye_R, mouth, ear_L, ear_R]
  select: [skin]
"""

SHAPES = HEAD_MESH + """\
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
    painted = painted_scene(tmp_path)[0]
    check = mimika("check", str(painted))
    assert check.returncode == 0 and " painted " in check.stdout, check.stderr
    assert mimika("render", str(painted), "--out", str(tmp_path / "p.png"), "--size", "64x64", "--no-plugins",
                  "--zones", "--set", "cheek_paint=1").returncode == 0
    assert mimika("export", str(painted), "--out", str(tmp_path / "p.glb")).returncode == 0


# --- painted zones: weights from a greyscale image in UV space or one weight per OBJ vertex ---

PAINTED = HEAD_MESH + """\
zones:
  - name: cheek_paint
    shape: painted
    weights: cheek.png
    direction: [0, 1, 0]
    amount: 0.6
    keys: {{increase: Y, decrease: U}}
  - name: chin_paint
    shape: painted
    weights: weights/chin.txt
    direction: [0, 0, 1]
    amount: 0.5
"""


@functools.cache
def bundled(path: str = "data/default.yaml"):
    """A scene of the repository, loaded once for the tests that only read it."""
    return load_scene(ROOT / path)


def _near(scene, point, radius):
    index = scene.mesh.positions_of(["skin"])
    return index[np.linalg.norm(scene.mesh.rest[index] - np.asarray(point), axis=1) < radius]


def painted_scene(tmp_path):
    """A cheek painted in the skin texture's UV space (a white disc per vertex near cheek_R, on black) and a
    chin weight file (1 near the chin, 0.5 a little further, 0 elsewhere)."""
    from PIL import Image, ImageDraw

    from engine.core.yamlio import load_yaml

    base = bundled()
    marks = load_yaml(ROOT / "data" / "head" / "landmarks.yaml")
    cheek = _near(base, marks["cheek_R"], 1.5)
    size = 512
    image = Image.new("L", (size, size), 0)
    draw = ImageDraw.Draw(image)
    mesh = base.mesh
    for uv in mesh.vertex_uv[np.isin(mesh.vertex_pos, cheek)]:
        x, y = uv[0] * size, (1.0 - uv[1]) * size
        draw.ellipse([x - 3, y - 3, x + 3, y + 3], fill=255)
    image.save(tmp_path / "cheek.png")
    weights = np.zeros(len(mesh.rest))
    weights[_near(base, marks["chin"], 2.5)] = 0.5
    weights[_near(base, marks["chin"], 1.5)] = 1.0
    (tmp_path / "weights").mkdir()
    (tmp_path / "weights" / "chin.txt").write_text("# chin weights, one per OBJ vertex\n"
                                                   + "\n".join(f"{w:g}" for w in weights) + "\n")
    path = tmp_path / "painted.yaml"
    path.write_text(PAINTED.format(root=ROOT))
    return path, cheek, weights


def test_painted_zones_select_what_was_painted(tmp_path):
    path, cheek, weights = painted_scene(tmp_path)
    scene = load_scene(path)
    cheek_basis, chin_basis = scene.bases
    assert set(cheek) <= set(cheek_basis.index), "every painted cheek vertex moves"
    full = np.linalg.norm(cheek_basis.delta, axis=1) > 0.5 * 0.6
    assert set(cheek_basis.index[full]) <= set(_near(scene, scene.mesh.rest[cheek].mean(axis=0), 3.0)), \
        "only skin near the painted disc moves much"
    moved = dict(zip(chin_basis.index.tolist(), np.linalg.norm(chin_basis.delta, axis=1), strict=True))
    assert set(moved) == set(np.nonzero(weights)[0].tolist())
    half = [moved[i] for i in np.nonzero(weights == 0.5)[0]]
    ones = [moved[i] for i in np.nonzero(weights == 1.0)[0]]
    assert np.median(half) < 0.75 * np.median(ones), "grey moves less than white"


def test_painted_weights_sample_the_image_bilinearly():
    from engine.deform.kinds.painted import sample

    image = np.array([[0.0, 1.0], [0.0, 1.0]])  # left column black, right white; row 0 is the top (v = 1)
    uv = np.array([[0.25, 0.5], [0.75, 0.5], [0.5, 0.5], [1.25, 0.5]])
    assert np.allclose(sample(image, uv), [0.0, 1.0, 0.5, 0.0])


def test_painted_zone_errors_name_the_file_and_line(tmp_path):
    from engine.core.errors import SceneError

    path, _, weights = painted_scene(tmp_path)
    text = path.read_text()
    (tmp_path / "weights" / "chin.txt").write_text("0\n0.5\nhigh\n")
    try:
        load_scene(path)
        raise AssertionError("a bad weight file must fail")
    except SceneError as exc:
        assert str(exc).endswith("chin.txt:3: expected one weight (a number from 0 to 1) per line, got 'high'")
    (tmp_path / "weights" / "chin.txt").write_text("0.5\n" * 3)
    try:
        load_scene(path)
        raise AssertionError("a short weight file must fail")
    except SceneError as exc:
        assert f"has 3 weights, but the OBJ has {len(weights)} vertices" in str(exc)
    path.write_text(text.replace("cheek.png", "missing.png"))
    try:
        load_scene(path)
        raise AssertionError("a missing image must fail")
    except SceneError as exc:
        assert exc.line == 8 and "'weights' file 'missing.png' not found" in str(exc)


def test_gpu_equals_cpu_for_painted_zones(gl_window, tmp_path):
    scene = load_scene(painted_scene(tmp_path)[0])
    gpu, cpu, gpu_n, cpu_n, rest = gpu_and_cpu(scene, np.array([0.9, -0.7]))
    assert np.linalg.norm(cpu - rest, axis=1).max() > 0.3
    assert np.abs(gpu - cpu).max() <= TOLERANCE * scene.mesh.size
    assert np.abs(gpu_n - cpu_n).max() <= 1e-3


def test_painted_zone_outline_lies_around_the_paint(tmp_path):
    from engine.deform.kinds.painted import PAINTED as KIND

    scene = load_scene(painted_scene(tmp_path)[0])
    spec = scene.spec.deformers[0]
    outline = KIND.outline(spec.params, scene.context)
    centre = scene.mesh.rest[scene.bases[0].index].mean(axis=0)
    assert len(outline) >= 3 and np.linalg.norm(outline - centre, axis=1).max() < 3.0


def test_repainting_the_weights_reloads_only_that_zone(tmp_path):
    from engine.ecs.components import SceneState
    from engine.ecs.reload import ReloadStatus, SceneWatcher
    from engine.ecs.runtime import make_app
    from engine.ecs.world import deformers
    from tests.test_reload import save

    path, _, weights = painted_scene(tmp_path)
    app = make_app(load_scene(path))
    app.add_system(SceneWatcher(interval=0.0))
    app.step(1 / 60)
    try:
        assert (tmp_path / "weights" / "chin.txt").resolve() in app.get(SceneState).scene.spec.files
        weights[weights == 0.5] = 0.0
        save(tmp_path / "weights" / "chin.txt", "\n".join(f"{w:g}" for w in weights))
        app.step(1 / 60)
        assert app.get(ReloadStatus).last_changed == ["chin_paint"]
        chin = next(d for d in deformers() if d.spec.name == "chin_paint")
        assert set(chin.basis.index.tolist()) == set(np.nonzero(weights)[0].tolist())
    finally:
        app.stop()


# --- the depth test: a flat zone whose corners lie on the skin takes the front-most surface inside it ---

FLAT_CHIN = HEAD_MESH + """\
landmarks: {root}/data/head/landmarks.yaml
zones:
  - name: chin_flat
    shape: rectangle
    corners: [{{at: chin, offset: [-2, -1, 0]}}, {{at: chin, offset: [2, -1, 0]}}, {{at: chin, offset: [2, 1.5, 0]}},
              {{at: chin, offset: [-2, 1.5, 0]}}]
{extra}"""


def test_a_flat_zone_selects_the_front_most_skin_inside_it(tmp_path):
    from engine.core.errors import SceneError

    path = tmp_path / "flat.yaml"
    path.write_text(FLAT_CHIN.format(root=ROOT, extra=""))
    scene = load_scene(path)
    index = scene.bases[0].index
    coords = scene.context.to_frame(scene.mesh.rest[index])
    chin = scene.context.to_frame(np.array([scene.spec.landmarks["chin"]]))[0]
    assert len(index) > 100, "the chin's skin is selected"
    assert coords[:, 2].min() > 0.0, "the front surface (chin, and the neck seen below it), never the back"
    on_chin = coords[:, 1] > chin[1] - 0.3
    assert on_chin.sum() > 50 and coords[on_chin, 2].min() > chin[2] - 2.0
    path.write_text(FLAT_CHIN.format(root=ROOT, extra="    depth_test: range\n"))
    try:
        load_scene(path)
        raise AssertionError("the thesis' depth range of a flat zone is empty")
    except SceneError as exc:
        assert "selects no vertex" in str(exc) and exc.line == 7
    path.write_text(FLAT_CHIN.format(root=ROOT, extra="    depth_pad: 40\n"))  # the expert's override: all depths
    assert load_scene(path).bases[0].count > len(index)


def test_the_front_surface_test_keeps_what_a_depth_buffer_sees():
    """Two parallel sheets, one 1 unit behind the other: only the front one is on the front surface."""
    from engine.deform.registry import BuildContext
    from engine.deform.zone import front_mask
    from engine.geometry.mesh import MeshData

    g = np.linspace(0.0, 4.0, 9)
    x, y = np.meshgrid(g, g)
    sheet = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    rest = np.concatenate([sheet + [0, 0, 1.0], sheet])
    quads = [(r * 9 + c, r * 9 + c + 1, (r + 1) * 9 + c) for r in range(8) for c in range(8)]
    quads += [(r * 9 + c + 1, (r + 1) * 9 + c + 1, (r + 1) * 9 + c) for r in range(8) for c in range(8)]
    tris = np.array(quads + [tuple(v + 81 for v in t) for t in quads], dtype=np.int64)
    mesh = MeshData(rest, np.tile([0, 0, 1.0], (162, 1)), tris, np.zeros(0, np.int64), np.zeros((0, 2)),
                    np.zeros((0, 4)), np.zeros(0, np.uint32), [], {"a": np.arange(162)}, np.eye(3), 10.0)
    ctx = BuildContext(mesh, {}, "test", ["a"])
    keep = front_mask(rest, np.arange(162), ctx, np.array([0.0, 0.0]), np.array([4.0, 4.0]))
    assert keep[:81].all() and not keep[81:].any()


# --- defaults that never crease or tear: every zone of the four heads at both ends of its range ---

@pytest.mark.parametrize("scene_path", ["data/default.yaml", "tests/scenes/makehuman.yaml", "tests/scenes/ict.yaml",
                                        "tests/scenes/lee_perry_smith.yaml"])
def test_default_zones_never_flip_a_triangle_at_their_full_range(scene_path):
    from benchmarks.zone_quality import quality
    from engine.deform.registry import ZONES

    scene = bundled(scene_path)
    for spec, basis in zip(scene.spec.deformers, scene.bases, strict=True):
        if spec.kind.section is not ZONES:
            continue
        for c in spec.range:
            flipped, fold, stretch = quality(scene, basis, c)
            assert flipped == 0 and stretch < 2.5, f"{spec.name} at {c:+g}: {flipped} flipped, stretch {stretch:.2f}"


def test_the_old_fixed_feather_did_crease_the_brows():
    """The measurement can fail: the former default (feather 0.3) folds the bundled head's brows at -0.5."""
    from dataclasses import replace

    from benchmarks.zone_quality import quality
    from engine.scene.build import build_deformer

    scene = bundled()
    spec = scene.spec.deformer("brow_R")
    basis = build_deformer(replace(spec, params={**spec.params, "feather": 0.3}), scene.context)
    assert quality(scene, basis, -0.5)[0] > 50


def test_auto_feather_widens_with_the_range():
    from engine.deform.zone import MIN_FEATHER, feather_of

    narrow = feather_of({"feather": "auto", "range": (-0.1, 0.1)}, 4.0, 4.0)
    wide = feather_of({"feather": "auto", "range": (-0.5, 0.5)}, 4.0, 4.0)
    assert narrow == MIN_FEATHER < wide <= 1.0
    assert feather_of({"feather": 0.25, "range": (-1.0, 1.0)}, 1.0, 4.0) == 0.25, "a number is used as written"


def test_the_painted_example_of_the_docs_works(tmp_path, monkeypatch):
    """docs/scene-format.md: the script writes the weight files, and the painted zones load with them."""
    import re
    import shutil

    doc = (ROOT / "docs" / "scene-format.md").read_text()
    script = next(b for b in re.findall(r"```python\n(.*?)```", doc, flags=re.DOTALL) if "paint/chin.txt" in b)
    zones = next(b for b in re.findall(r"```yaml\n(.*?)```", doc, flags=re.DOTALL) if "shape: painted" in b)
    shutil.copytree(ROOT / "data" / "head", tmp_path / "head",
                    ignore=lambda folder, names: [n for n in names if n.endswith(".png")])
    monkeypatch.chdir(tmp_path)
    exec(compile(script, "scene-format.md", "exec"), {})
    (tmp_path / "scene.yaml").write_text("mesh:\n  obj: head/head.obj\n  select: [skin]\nzones:\n" + zones)
    scene = load_scene(tmp_path / "scene.yaml")
    assert [b.count > 20 for b in scene.bases] == [True, True]
