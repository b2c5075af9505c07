"""The dataset's cheaper steps give the numbers of the steps they replace: the PNG writer's pixels, the 68
points deformed alone, the depth converted only where visibility looks."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

from game.dataset.png import encode_png
from game.dataset.projection import linear_depth, linear_depth_near, visible
from tests.conftest import DEFAULT_SCENE


@pytest.mark.parametrize("shape", [(37, 53, 3), (64, 48, 4), (29, 31), (1, 1, 3), (512, 512, 3)])
def test_png_decodes_to_the_pixels_given(shape):
    rng = np.random.default_rng(len(shape) * 1000 + shape[0])
    smooth = np.cumsum(rng.integers(0, 3, shape), axis=0).astype(np.uint8)  # wraps: every byte value occurs
    for pixels in (rng.integers(0, 256, shape, dtype=np.uint8), smooth):
        blob = encode_png(pixels)
        with Image.open(io.BytesIO(blob)) as image:
            assert image.mode == ("L" if pixels.ndim == 2 else {3: "RGB", 4: "RGBA"}[shape[2]])
            assert np.array_equal(np.asarray(image), pixels)
    # about as small as Pillow's at the same zlib level on a smooth picture
    buf = io.BytesIO()
    Image.fromarray(smooth).save(buf, format="PNG", compress_level=1)
    assert len(encode_png(smooth)) < 1.25 * len(buf.getvalue()) + 200


def test_png_rejects_what_it_cannot_write():
    with pytest.raises(ValueError, match="uint8"):
        encode_png(np.zeros((4, 4), np.uint16))
    with pytest.raises(ValueError, match="channels"):
        encode_png(np.zeros((4, 4, 2), np.uint8))


def test_depth_near_the_points_is_the_whole_buffers():
    rng = np.random.default_rng(5)
    depth = rng.uniform(0.5, 1.0, (40, 60)).astype(np.float32)
    depth[:, :10] = 1.0  # nothing drawn there
    projection = np.eye(4)
    projection[2, 2], projection[2, 3] = -1.02, -2.0
    full = linear_depth(depth, projection)
    pixels = np.vstack([rng.uniform(-3, 63, (50, 2)), [[0.2, 0.3], [59.9, 39.9], [np.nan, 4.0], [np.inf, -np.inf]]])
    near = linear_depth_near(depth, projection, pixels)
    seen_here = np.isfinite(near)
    assert np.array_equal(near[seen_here], full[seen_here]) and seen_here.sum() > 100
    finite = pixels[:-2]  # (visible itself wants finite pixels)
    z = np.c_[np.zeros((len(finite), 2)), rng.uniform(1.0, 4.0, len(finite))]
    assert np.array_equal(visible(finite, z, near, 0.3), visible(finite, z, full, 0.3))


def test_positions_at_some_vertices_equal_the_whole_evaluation():
    """evaluate_positions_at (a dataset's 68 points) gives evaluate_positions' numbers to the bit, through the
    linear, blended and rotating (jaw, lids) parts, repeated vertices included."""
    from engine.deform.evaluate import evaluate_positions, evaluate_positions_at
    from engine.ecs.components import DeformState
    from engine.ecs.runtime import make_app
    from engine.scene.build import load_scene

    scene = load_scene(DEFAULT_SCENE)
    app = make_app(scene)
    app.step(0.0)
    influence = app.get(DeformState).influence
    assert {0, 1, 2} <= set(np.unique(influence.kind))  # ADD, BLEND and ROTATE entries all occur
    rng = np.random.default_rng(0)
    rotating = np.unique(influence.position[influence.kind == 2])
    at = np.concatenate([rng.integers(0, len(scene.mesh.rest), 60), rotating[:: max(len(rotating) // 20, 1)],
                         [3, 3]])
    for _ in range(4):
        c = rng.uniform(-1.0, 1.0, influence.deformers)
        full = evaluate_positions(scene.mesh.rest, influence, c)
        assert np.array_equal(evaluate_positions_at(scene.mesh.rest, influence, c, at), full[at])


def test_shading_with_mask_and_backdrop_equals_the_per_pixel_gains():
    """shade's table lookups give, per pixel, what multiplying by the gains gives: the head's pixels (mask > 0)
    with the light's colour, the backdrop's (an image or a gradient column) with exposure and white balance."""
    from engine.scene.spec import load_scene_spec
    from game.dataset import backdrop
    from game.dataset.sampling import load_config, sample
    from game.dataset.worker import shade

    spec = load_scene_spec(DEFAULT_SCENE)
    config = load_config(None, spec)
    rng = np.random.default_rng(1)
    pixels = rng.integers(0, 256, (24, 32, 4), dtype=np.uint8)
    mask = (rng.random((24, 32)) < 0.5).astype(np.uint8) * 3
    for i in range(6):
        s = sample(config, spec.facs, 0, i)
        gain = s.light["exposure"] * np.asarray(s.light["white_balance"], dtype=np.float32)
        lit = gain * backdrop.kelvin_gain(s.light["colour_temperature"]).astype(np.float32)
        for behind in (rng.integers(0, 256, (24, 32, 3), dtype=np.uint8), rng.integers(0, 256, (24, 1, 3),
                                                                                        dtype=np.uint8), None):
            source = pixels[..., :3] if behind is None else np.broadcast_to(behind, (24, 32, 3))
            back = np.clip(source.astype(np.float32) * gain + 0.5, 0, 255).astype(np.uint8)
            head = np.clip(pixels[..., :3].astype(np.float32) * lit + 0.5, 0, 255).astype(np.uint8)
            expected = np.where((mask > 0)[..., None], head, back)
            assert np.array_equal(shade(pixels, s, mask, behind), expected), (i, None if behind is None else
                                                                              behind.shape)


def test_nearest_vertex_equals_a_kd_tree_query():
    """engine.geometry.mesh.nearest (numpy, no scipy.spatial import in every dataset process) picks the vertex scipy's
    KD-tree picks: on the bundled head's 68 targets (the same 68 indices) and on random and near-vertex ones."""
    from scipy.spatial import cKDTree

    from engine.geometry.mesh import nearest
    from engine.scene.build import load_scene
    from game.dataset.headpoints import HeadFrame
    from game.dataset.landmarks68 import _along, load_curves

    scene = load_scene(DEFAULT_SCENE)
    mesh, spec = scene.mesh, scene.spec
    frame = HeadFrame.of(mesh, spec.landmarks, spec.path.name)
    objects = spec.select if spec.select is not None else [g.part for g in mesh.groups]
    points = mesh.rest[mesh.positions_of(objects)]
    targets = np.vstack([_along(np.array([frame.resolve(p) for p in c.through]), c.count, c.ends)
                         for c in load_curves()])
    rng = np.random.default_rng(3)
    near = points[rng.integers(0, len(points), 300)] + rng.normal(0.0, 1e-3, (300, 3))
    spread = rng.uniform(points.min(axis=0), points.max(axis=0), (300, 3))
    for queries in (targets, near, spread):
        assert np.array_equal(nearest(points, queries), cKDTree(points).query(queries)[1])
