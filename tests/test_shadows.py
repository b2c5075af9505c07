"""The key light's shadows (engine/gl/shadow.py, face.frag): the map the GPU draws from the light agrees with its
numpy twin (engine/geometry/shadow.py), and what the twin says is in shadow is drawn darker than what it says is
lit, facing the light alike."""

from __future__ import annotations

import numpy as np
import pytest

from engine.geometry import shadow as twin
from engine.geometry.shadow import light_matrix, to_map
from engine.scene.build import load_scene
from tests.conftest import DEFAULT_SCENE, SCENES


def test_light_matrix_holds_the_box_and_looks_from_the_light():
    lo, hi = np.array([-1.0, -2.0, -3.0]), np.array([3.0, 2.0, 1.0])
    direction = np.array([0.3, 0.5, 0.8])
    m = light_matrix(direction, lo, hi)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    w = to_map(corners, m)
    assert w.min() >= 0.0 and w.max() <= 1.0
    centre = 0.5 * (lo + hi)
    d = direction / np.linalg.norm(direction)
    near, far = to_map(np.array([centre + d, centre - d]), m)[:, 2]
    assert near < 0.5 < far  # nearer the light, smaller depth
    np.testing.assert_allclose(to_map(centre[None], m)[0], [0.5, 0.5, 0.5])


def test_depth_map_and_lit_on_two_squares():
    """A small square above a large one, lit from straight above: the large one is shadowed under the small one."""
    big = np.array([[-2.0, 0, -2], [2, 0, -2], [2, 0, 2], [-2, 0, 2]])
    small = np.array([[-0.5, 1, -0.5], [0.5, 1, -0.5], [0.5, 1, 0.5], [-0.5, 1, 0.5]])
    points = np.vstack([big, small])
    tris = np.array([[0, 2, 1], [0, 3, 2], [4, 6, 5], [4, 7, 6]])  # wound to face up, toward the light
    m = light_matrix(np.array([0.0, 1.0, 0.0]), points.min(axis=0), points.max(axis=0))
    depth = twin.depth_map(points, tris, m, 64)
    assert depth.min() < 1.0 and (depth == 1.0).any()
    assert (twin.depth_map(points, tris[:, ::-1], m, 64) == 1.0).all(), "turned away from the light: culled"
    np.testing.assert_allclose(twin.depth_map(points, tris[:, ::-1], m, 64, cull=False), depth, atol=1e-9)
    probe = np.array([[0.0, 0.0, 0.0], [1.5, 0.0, 1.5], [0.0, 1.0, 0.0]])
    assert twin.lit(probe, depth, m, 1e-3).tolist() == [False, True, True]


def _render(scene, terms: dict[str, float], size: int = 256):
    from game.commands.export import face_values
    from game.headless import HeadlessRenderer

    r = HeadlessRenderer(scene, size, size, 0, "clay")
    r.set_face(face_values(scene, [], [f"{k}={v}" for k, v in terms.items()], []) or {})
    image = r.render()[..., :3].astype(np.float64)
    return r, image


@pytest.mark.parametrize("scene_path, terms", [(DEFAULT_SCENE, {"AU4": 1.0, "AU26": 1.0}),
                                                (SCENES / "ict.yaml", {})])
def test_gpu_shadow_map_equals_the_twin(gl_window, scene_path, terms):
    scene = load_scene(scene_path)
    r, _ = _render(scene, terms, 64)
    try:
        renderer = r.gl
        gpu = renderer.shadows.read().astype(np.float64)
        positions = renderer.deformed()[0][:, :3].astype(np.float64)
        cpu = twin.depth_map(positions, renderer.shadow_casters, renderer.shadows.matrix, gpu.shape[0])
        # the casters: the opaque parts' triangles, clustered (a third to a half of them), no collapsed one
        opaque = sum(b.count for b in renderer.batches if not (b.blend_textured or b.blend_flat)) // 3
        assert 0.2 * opaque < len(renderer.shadow_casters) < 0.8 * opaque
        c = renderer.shadow_casters
        assert np.all((c[:, 0] != c[:, 1]) & (c[:, 1] != c[:, 2]) & (c[:, 0] != c[:, 2]))
    finally:
        r.close()
    covered = (gpu < 1.0) & (cpu < 1.0)
    assert covered.sum() > 0.1 * gpu.size, "the head fills the map"
    assert ((gpu < 1.0) != (cpu < 1.0)).mean() < 1e-3  # the same texels covered (edges apart)
    diff = np.abs(gpu - cpu)[covered]  # the polygon offset included (measured: 3e-8 median, 4e-7 at the 99th)
    assert np.median(diff) < 1e-6 and np.percentile(diff, 99) < 1e-5


def test_what_the_twin_shadows_is_drawn_darker(gl_window):
    """On the bundled head in clay (one albedo), skin points that face the key light alike are drawn darker where
    the twin finds the light blocked (under the brows, the nose, the open jaw) than where it reaches them."""
    scene = load_scene(DEFAULT_SCENE)
    r, image = _render(scene, {"AU4": 1.0, "AU26": 1.0})
    try:
        from engine.ecs.world import camera

        renderer = r.gl
        cam = camera()
        view, projection = cam.view(), cam.projection(1.0)
        positions, normals = (a.astype(np.float64) for a in renderer.deformed())
        positions = positions[:, :3]
        direction = renderer.key_direction(view)
        depth = renderer.shadows.read().astype(np.float64)
        matrix = renderer.shadows.matrix
    finally:
        r.close()
    skin = np.isin(scene.mesh.vertex_pos, scene.mesh.part_positions["skin"])
    facing = (normals @ direction > 0.5) & skin
    eye = np.linalg.inv(view)[:3, 3]
    toward = eye - positions
    facing &= (normals * toward).sum(1) / np.linalg.norm(toward, axis=1) > 0.5  # seen face on by the camera
    lit = twin.lit(positions + renderer.shadow_offset * normals, depth, matrix, 0.002)
    clip = np.c_[positions, np.ones(len(positions))] @ (projection @ view).T
    ndc = clip[:, :2] / clip[:, 3:4]
    size = image.shape[0]
    col = np.clip(((ndc[:, 0] + 1) * 0.5 * size).astype(int), 0, size - 1)
    row = np.clip(((1 - ndc[:, 1]) * 0.5 * size).astype(int), 0, size - 1)
    grey = image.mean(axis=2)[row, col]
    shadowed, bright = grey[facing & ~lit], grey[facing & lit]
    assert len(shadowed) > 30 and len(bright) > 300, (len(shadowed), len(bright))
    # measured 65 against 136; without the shadows both medians come from the same key light
    assert np.median(shadowed) < 0.7 * np.median(bright), (np.median(shadowed), np.median(bright))


def test_no_shadows_leaves_the_key_unblocked(tmp_path):
    """`mimika render --no-shadows`: the same face, lit where the key faces it, whatever stands in the way."""
    import subprocess
    import sys

    from PIL import Image

    from tests.conftest import ROOT

    out = {}
    for name, extra in (("on", []), ("off", ["--no-shadows"])):
        image = tmp_path / f"{name}.png"
        subprocess.run([sys.executable, "-m", "game", "render", str(DEFAULT_SCENE), "--out", str(image), "--size",
                        "160x160", "--no-plugins", "--mode", "clay", *extra], check=True, cwd=ROOT, capture_output=True)
        out[name] = np.asarray(Image.open(image).convert("L")).astype(int)
    brighter = (out["off"] - out["on"]) > 8
    assert brighter.sum() > 100, "the nose's and brows' shadows are gone"
    assert ((out["on"] - out["off"]) > 8).sum() == 0, "and nothing gets darker"


def test_datasets_draw_shadows_when_asked(tmp_path):
    """`mimika dataset --shadows`: the same samples, shadowed where the key is blocked; off by default (their
    cost, docs/datasets.md), and a resumed run cannot mix the two."""
    import json
    import subprocess
    import sys

    from PIL import Image

    from tests.conftest import ROOT

    out = {}
    for name, extra in (("plain", []), ("shadowed", ["--shadows"])):
        folder = tmp_path / name
        subprocess.run([sys.executable, "-m", "game", "dataset", str(DEFAULT_SCENE), "--out", str(folder), "--count",
                        "2", "--size", "128x128", "--workers", "1", "--quiet", *extra], check=True, cwd=ROOT,
                       capture_output=True)
        out[name] = [np.asarray(Image.open(folder / "images" / f"{i:06d}.png").convert("L")).astype(int)
                     for i in range(2)]
        manifest = json.loads((folder / "dataset.json").read_text())
        assert bool(json.dumps(manifest).count('"shadows": true')) == bool(extra)
    for plain, shadowed in zip(out["plain"], out["shadowed"], strict=True):
        assert ((plain - shadowed) > 8).sum() > 30, "shadows darken some of the face"
        assert ((shadowed - plain) > 8).sum() == 0, "and brighten nothing"
