"""Datasets: reproducible plausible sampling, config errors with file:line, real renders, labels, resume."""

from __future__ import annotations

import importlib.util
import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from engine.core.errors import SceneError
from engine.scene.spec import load_scene_spec
from game.dataset.sampling import load_config, sample
from tests.conftest import DEFAULT_SCENE, ROOT, SCENES, SHARED, needs_shared
from tests.test_cli import assert_user_error, mimika


@pytest.fixture(scope="module")
def spec():
    return load_scene_spec(DEFAULT_SCENE)


def test_sampling_is_reproducible_and_respects_config(spec):
    config = load_config(None, spec)
    first = [sample(config, spec.facs, 5, i) for i in range(300)]
    again = [sample(config, spec.facs, 5, i) for i in (299, 3, 0)]  # any order: a function of (seed, index)
    assert [s.terms for s in again] == [first[i].terms for i in (299, 3, 0)]
    assert sample(config, spec.facs, 6, 3).terms != first[3].terms
    expressions = 0
    for s in first:
        units = {t.rstrip("RL") if t[:-1] in config.units else t for t in s.terms if not t.startswith("expression ")}
        for group in config.exclusions:
            assert len(units & group) <= 1, (s.terms, group)
        expressions += s.expression is not None
        if s.expression is None:
            assert config.active[0] <= len(units) <= config.active[1]
        for term, value in s.terms.items():
            base = term.rstrip("RL") if term[:-1] in config.units else term
            if base in config.units:
                low, high = config.units[base]
                assert low <= value <= high
        assert -30 <= s.view["yaw"] <= 30 and 0.9 <= s.view["distance"] <= 1.15
    assert 50 < expressions < 130  # probability 0.3 of 300
    assert any(t[-1] in "RL" and t[:-1] in config.units for s in first for t in s.terms)  # one-sided units


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("units:\n  AU12: [0.2, 1]\n  AU99: [0, 1]\n", "cfg.yaml:3: 'AU99' is no action unit"),
        ("units:\n  AU12: [1, 0.2]\n", "cfg.yaml:2: 'AU12' is reversed or empty"),
        ("units:\n  AU12: [0, 1]\nexclusions:\n  - [AU12, AU15]\n", "cfg.yaml:4: exclusion names 'AU15'"),
        ("units:\n  AU12: [0, 1]\nview:\n  yaww: [0, 1]\n", "cfg.yaml:4: unknown key 'yaww' in 'view'"),
        ("units:\n  AU12: [0, 1]\nactive: [0.5, 2]\n", "cfg.yaml:3: 'active' must be two whole numbers"),
    ],
)
def test_config_errors_say_file_and_line(tmp_path, spec, text, fragment):
    assert fragment in config_error(tmp_path, spec, text)


def config_error(folder: Path, spec, text: str) -> str:
    """The message of the error a dataset config ``text`` (written as folder/cfg.yaml) must raise."""
    path = folder / "cfg.yaml"
    path.write_text(text)
    with pytest.raises(SceneError) as err:
        load_config(path, spec)
    return str(err.value)


def _labels(folder):
    return [json.loads(line) for line in (folder / "labels.jsonl").read_text().splitlines()]


def test_dataset_renders_labels_and_resumes(tmp_path):
    out = tmp_path / "ds"
    common = ["dataset", "--out", str(out), "--size", "48x48", "--samples", "0", "--seed", "3"]
    result = mimika(*common, "--count", "10", "--workers", "2")
    assert result.returncode == 0, result.stderr
    assert "10 rendered, 0 already there" in result.stdout
    assert "img/s" in result.stderr  # the progress bar
    labels = _labels(out)
    assert [lab["index"] for lab in labels] == list(range(10))
    for lab in labels:
        image = np.asarray(Image.open(out / lab["image"]))
        assert image.shape == (48, 48, 3) and image.std() > 5
        assert set(lab) >= {"au", "expression", "view", "light", "contractions"}
    first = np.asarray(Image.open(out / labels[4]["image"]))
    (out / labels[4]["image"]).unlink()  # a lost image is rendered again, identically
    result = mimika(*common, "--count", "12")
    assert result.returncode == 0, result.stderr
    assert "3 rendered, 9 already there" in result.stdout
    assert [lab["index"] for lab in _labels(out)] == list(range(12))
    assert _labels(out)[:10] == labels
    assert np.abs(np.asarray(Image.open(out / labels[4]["image"])).astype(int) - first).max() <= 2

    assert_user_error(mimika(*common[:-1], "4", "--count", "12"), "other settings (seed 3 → 4)")


def test_interrupted_dataset_keeps_whole_images_and_resumes(tmp_path):
    out = tmp_path / "ds"
    args = [sys.executable, "-m", "game", "dataset", "--out", str(out), "--size", "48x48", "--samples", "0",
            "--count", "200", "--quiet"]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    # a shell's background job (`pytest … &`) ignores SIGINT, and a child would inherit that: Ctrl-C as at a prompt
    proc = subprocess.Popen(args, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 60
    while time.time() < deadline and len(list((out / "images").glob("*.png"))) < 3:
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "Traceback" not in stderr, stderr
    done = sorted((out / "images").glob("*.png"))
    assert 3 <= len(done) < 200
    assert len(_labels(out)) == len(done)  # labels of what is there, written on the way out
    for path in done:
        Image.open(path).load()  # every image that exists is complete
    # two workers each take chunks of their own, so the images present need not be the first ones
    count = len(done) + 2
    there = sum(1 for p in done if int(p.stem) < count)
    result = mimika("dataset", "--out", str(out), "--size", "48x48", "--samples", "0", "--count", str(count))
    assert result.returncode == 0, result.stderr
    assert f"{count - there} rendered, {there} already there" in result.stdout


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--count", "0"], "--count: must be between 1"),
        (["--count", "5", "--workers", "0"], "--workers: must be between 1 and 256"),
        (["--count", "5", "--config", "nope.yaml"], "--config: file 'nope.yaml' not found"),
        (["--count", "5", "--size", "1x1"], "--size: width and height must be between"),
    ],
)
def test_dataset_option_errors(tmp_path, args, fragment):
    assert_user_error(mimika("dataset", "--out", str(tmp_path / "ds"), *args), fragment)


@pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="Ray is an optional extra: pip install '.[ray]'")
def test_ray_backend_renders_the_same_dataset(tmp_path):
    """A local Ray with 2 CPUs runs the same render task as the process pool: the same images come out."""
    common = ["dataset", "--size", "48x48", "--samples", "0", "--count", "8", "--quiet"]
    local = mimika(*common, "--out", str(tmp_path / "local"))
    assert local.returncode == 0, local.stderr
    ray = mimika(*common, "--out", str(tmp_path / "ray"), "--backend", "ray", "--workers", "2")
    assert ray.returncode == 0, ray.stderr
    assert "8 rendered" in ray.stdout and "ray worker" in ray.stdout
    assert _labels(tmp_path / "ray") == _labels(tmp_path / "local")
    a = np.asarray(Image.open(tmp_path / "ray" / "images" / "000005.png")).astype(int)
    b = np.asarray(Image.open(tmp_path / "local" / "images" / "000005.png")).astype(int)
    assert np.abs(a - b).max() <= 2


# -- labels: landmarks, masks, pose, passes, COCO (issue 17) ----------------------------------------------------


@pytest.fixture(scope="module")
def labelled(tmp_path_factory):
    """A small dataset of the bundled head with every label and pass, rendered once for the tests below."""
    out = tmp_path_factory.mktemp("labelled") / "ds"
    result = mimika("dataset", "--out", str(out), "--count", "6", "--size", "160x160", "--workers", "1",
                    "--seed", "1", "--passes", "depth,normals", "--format", "coco", "--quiet")
    assert result.returncode == 0, result.stderr
    return out, _labels(out), json.loads((out / "dataset.json").read_text())


def test_visible_landmarks_fall_on_the_head_and_project_from_3d(labelled):
    out, labels, manifest = labelled
    names = [c["name"] for c in manifest["classes"]]
    assert names[0] == "background" and {"skin", "brows", "upper_lip", "iris", "teeth", "ears", "neck"} <= set(names)
    hidden = 0
    for lab in labels:
        mask = np.asarray(Image.open(out / lab["mask"]))
        assert mask.shape == (160, 160) and mask.dtype == np.uint8
        k = lab["intrinsics"]
        p3 = np.asarray(lab["landmarks_3d"])
        p2 = np.asarray([p[:2] for p in lab["landmarks_2d"]])
        seen = np.asarray([p[2] for p in lab["landmarks_2d"]], dtype=bool)
        assert p3.shape == (68, 3) and np.all(p3[:, 2] > 0)  # in front of the camera (OpenCV axes: z forward)
        projected = np.column_stack([k["fx"] * p3[:, 0] / p3[:, 2] + k["cx"], k["fy"] * p3[:, 1] / p3[:, 2] + k["cy"]])
        assert np.abs(projected - p2).max() < 0.01
        rows, cols = np.floor(p2[seen, 1]).astype(int), np.floor(p2[seen, 0]).astype(int)
        assert np.all(mask[rows, cols] > 0), lab["index"]  # every visible landmark is on the head
        shifted = np.clip(cols + 60, 0, 159)  # the check can fail: moved sideways, points land on the backdrop
        assert np.any(mask[rows, shifted] == 0)
        x, y, w, h = lab["bbox"]
        assert np.all((p2[seen] >= [x, y]) & (p2[seen] <= [x + w, y + h]))
        hidden += int((~seen).sum())
        # pose: a rotation whose columns are the head's axes in camera space; it carries the scene to camera
        r = np.asarray(lab["pose"]["rotation"])
        assert np.allclose(r @ r.T, np.eye(3), atol=1e-4) and np.linalg.det(r) > 0
        assert r[2, 2] < -0.8  # the face (its front axis) looks back toward the camera
        depth = np.asarray(Image.open(out / lab["depth"]["path"]), dtype=np.float64) * lab["depth"]["scale"]
        # the depth map agrees with the points it shows: each lies within the depths of its 3×3 pixels (where
        # skin is seen edge-on one pixel spans centimetres of depth), and mostly right at its own pixel's
        near = np.stack([depth[np.clip(rows + a, 0, 159), np.clip(cols + b, 0, 159)]
                         for a in (-1, 0, 1) for b in (-1, 0, 1)])
        near = np.where(near > 0, near, np.nan)
        z = p3[seen, 2]
        assert np.all((z > np.nanmin(near, axis=0) - 0.5) & (z < np.nanmax(near, axis=0) + 0.5))
        assert np.median(np.abs(depth[rows, cols] - z)) < 0.3
        assert np.all((depth > 0) == (mask > 0))
        normals = np.asarray(Image.open(out / lab["normals"]))
        assert normals.shape == (160, 160, 3) and normals[mask > 0, 2].mean() > 150  # facing the camera
    assert hidden > 0  # turned heads hide some points behind the nose or the cheek: visibility is tested


def test_coco_keypoints_file(labelled):
    out, labels, _ = labelled
    coco = json.loads((out / "coco.json").read_text())
    assert len(coco["images"]) == len(coco["annotations"]) == len(labels)
    category = coco["categories"][0]
    assert len(category["keypoints"]) == 68 and category["skeleton"]
    ann = coco["annotations"][2]
    assert len(ann["keypoints"]) == 3 * 68 and set(ann["keypoints"][2::3]) <= {1, 2}
    assert ann["num_keypoints"] == sum(p[2] for p in labels[2]["landmarks_2d"])
    assert coco["images"][2]["file_name"] == labels[2]["image"] and ann["bbox"] == labels[2]["bbox"]


def test_overlay_example_draws_the_labels(labelled, tmp_path):
    """examples/overlay_labels.py (docs/datasets.md) draws the points where the labels say, from the files alone."""
    out, labels, _ = labelled
    sheet = tmp_path / "sheet.png"
    result = subprocess.run([sys.executable, str(ROOT / "examples" / "overlay_labels.py"), str(out), "--out",
                             str(sheet), "--count", "4", "--columns", "2"], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    image = np.asarray(Image.open(sheet).convert("RGB"), dtype=int)
    assert image.shape == (320, 320, 3)
    x, y, seen = labels[0]["landmarks_2d"][30]  # the nose tip, visible in every view
    assert seen and tuple(image[int(y), int(x)]) == (40, 255, 80)


def test_dataset_pixels_equal_a_fresh_render(tmp_path):
    """The persistent framebuffer, the label pass between images and the writer thread change no pixel: each
    image equals a fresh renderer's picture of the same sample, rendered in another order, through the same
    gains (multisampled, so the head's edges blend with the exposed backdrop)."""
    from engine.gl.lights import DEFAULT_LIGHTS
    from engine.scene.build import load_scene
    from game.dataset import backdrop
    from game.dataset.worker import DatasetWorker, Job, composite, expose, exposed, gains
    from game.headless import HeadlessRenderer

    job = Job(scenes=(str(DEFAULT_SCENE),), identities=("{}",), config=None, seed=2, width=96, height=96,
              samples=4, mode="textured", out=str(tmp_path), suffix=".png")
    worker = DatasetWorker(job)
    worker.render([0, 1, 2])
    worker.close()
    scene = load_scene(DEFAULT_SCENE)
    scene.spec.wrinkles = replace(scene.spec.wrinkles, enabled=False)  # as datasets draw by default
    config = load_config(None, scene.spec)
    kinds = set()
    with HeadlessRenderer(scene, 96, 96, 4, "textured") as fresh:
        fresh.gl.blend_mipmaps = False  # as datasets sample their textures
        fresh.settings.shadows = False  # and draw without shadows by default
        fresh.settings.occlusion = False  # nor ambient occlusion
        for i in (2, 0, 1):
            s = sample(config, scene.spec.facs, 2, i)
            kinds.add(s.backdrop["kind"])
            back_gain, head_gain = gains(s)
            expose(fresh.gl, DEFAULT_LIGHTS, head_gain)
            fresh.set_face(s.contractions)
            fresh.set_view(s.view["yaw"], s.view["pitch"], s.view["distance"],
                           exposed(backdrop.clear_colour(s.backdrop, (), (96, 96)), back_gain), s.view["roll"])
            mask = np.asarray(Image.open(tmp_path / "masks" / f"{i:06d}.png"))
            expected = composite(fresh.render(), mask, backdrop.pixels(s.backdrop, (), (96, 96)), back_gain)
            assert np.array_equal(np.asarray(Image.open(tmp_path / "images" / f"{i:06d}.png")), expected), i
    assert kinds == {"flat", "gradient"}  # both ways a backdrop goes in


def test_the_gains_in_the_draw_equal_their_numpy_twin(tmp_path):
    """Exposure, white balance and the light's colour, applied in the draw (the lights, the clear colour and
    the occluders scaled), give what the numpy twin gives over a picture drawn without them (worker.shade): the
    draw rounds to 8 bits once, the twin twice, so they differ by a level at most."""
    from engine.scene.build import load_scene
    from game.dataset import backdrop
    from game.dataset.worker import DatasetWorker, Job, shade
    from game.headless import HeadlessRenderer

    job = Job(scenes=(str(DEFAULT_SCENE),), identities=("{}",), config=None, seed=5, width=128, height=128,
              samples=0, mode="textured", out=str(tmp_path), suffix=".png")
    worker = DatasetWorker(job)
    worker.render(list(range(6)))
    worker.close()
    scene = load_scene(DEFAULT_SCENE)
    scene.spec.wrinkles = replace(scene.spec.wrinkles, enabled=False)
    config = load_config(None, scene.spec)
    changed = 0
    with HeadlessRenderer(scene, 128, 128, 0, "textured") as plain:
        plain.gl.blend_mipmaps = False
        plain.settings.shadows = False  # as datasets draw by default
        plain.settings.occlusion = False  # nor ambient occlusion
        for i in range(6):
            s = sample(config, scene.spec.facs, 5, i)
            plain.set_face(s.contractions)
            plain.set_view(s.view["yaw"], s.view["pitch"], s.view["distance"],
                           backdrop.clear_colour(s.backdrop, (), (128, 128)), s.view["roll"])
            drawn = plain.render()
            mask = np.asarray(Image.open(tmp_path / "masks" / f"{i:06d}.png"))
            twin = shade(drawn, s, mask, backdrop.pixels(s.backdrop, (), (128, 128))).astype(int)
            image = np.asarray(Image.open(tmp_path / "images" / f"{i:06d}.png")).astype(int)
            assert np.abs(image - twin).max() <= 1, i
            changed += int(np.abs(image - drawn[..., :3]).max() > 2)  # the gains did something
    assert changed >= 5


def test_sampling_within_one_mipmap_level_changes_the_face_only_a_little():
    """Datasets sample textures bilinearly within the nearest mipmap level (cheaper on llvmpipe); the editor
    blends two levels. The option is used (pixels differ) and the picture is the same to a few levels."""
    from engine.scene.build import load_scene
    from game.headless import HeadlessRenderer

    with HeadlessRenderer(load_scene(DEFAULT_SCENE), 256, 256, 0, "textured") as r:
        r.set_face({})
        assert r.gl.blend_mipmaps  # the default everywhere else
        blended = r.render()[..., :3].astype(int)
        r.gl.blend_mipmaps = False
        nearest = r.render()[..., :3].astype(int)
    diff = np.abs(blended - nearest).max(axis=2)
    assert diff.any() and diff.max() <= 24 and diff[diff > 0].mean() < 3.0


def test_shading_tables_equal_the_per_pixel_gains(spec):
    """The 256-entry tables give what multiplying every pixel gave before them (the same images as before)."""
    from game.dataset.worker import shade

    config = load_config(None, spec)
    rng = np.random.default_rng(0)
    pixels = rng.integers(0, 256, (32, 32, 4), dtype=np.uint8)
    for i in range(5):
        s = sample(config, spec.facs, 0, i)
        gain = s.light["exposure"] * np.asarray(s.light["white_balance"], dtype=np.float32)
        before = np.clip(pixels[..., :3].astype(np.float32) * gain + 0.5, 0, 255).astype(np.uint8)
        assert np.array_equal(shade(pixels, s), before)


def test_identities_are_drawn_cached_and_labelled(tmp_path):
    from game.dataset.identity import draw
    from game.head.params import SPECS

    cfg = tmp_path / "cfg.yaml"
    cfg.write_text("units:\n  AU12: [0.2, 1.0]\n  AU26: [0.2, 1.0]\n"
                   "identities:\n  texture_size: 64\n  skin_tones: [[0.9, 0.7, 0.6], [0.4, 0.25, 0.2]]\n"
                   "  eye_colours: [[0.3, 0.4, 0.6]]\n")
    first = mimika("dataset", "--count", "4", "--size", "64x64", "--identities", "2", "--cache",
                   str(tmp_path / "cache"), "--config", str(cfg), "--workers", "2", "--quiet",
                   "--out", str(tmp_path / "a"))
    assert first.returncode == 0, first.stderr
    assert "generated 2 heads" in first.stdout
    labels = _labels(tmp_path / "a")
    assert [lab["identity"]["id"] for lab in labels] == [0, 1, 0, 1]
    a, b = labels[0]["identity"], labels[1]["identity"]
    assert a["params"] != b["params"] and a["skin_tone"] != b["skin_tone"]
    for spec_ in SPECS:  # spread 0.8 of each range around the default
        assert spec_.low <= a["params"][spec_.name] <= spec_.high
    assert a == draw(load_config(cfg, load_scene_spec(DEFAULT_SCENE)).identities, 0, 0)  # a function of (seed, k)
    heads = list((tmp_path / "cache" / "heads").iterdir())
    assert len(heads) == 2

    def faces(obj: Path) -> int:
        return sum(line.startswith("f ") for line in obj.read_text().splitlines())

    # mesh_detail 0.5 and surface_detail 0.5 (the defaults): skin and ears at about half the bundled head's
    # triangles, and the skin between the rings at half that again
    assert a["mesh_detail"] == 0.5 and a["surface_detail"] == 0.5
    assert faces(heads[0] / "head" / "head.obj") < 0.45 * faces(ROOT / "data" / "head" / "head.obj")
    from game.dataset.run import generate_heads

    scenes, generated = generate_heads([a, b], tmp_path / "cache", 1, progress=False)  # cached: none made again
    assert generated == 0 and all(Path(p).is_file() for p in scenes)
    one = np.asarray(Image.open(tmp_path / "a" / labels[0]["image"]), dtype=int)
    two = np.asarray(Image.open(tmp_path / "a" / labels[1]["image"]), dtype=int)
    assert np.abs(one - two).mean() > 3


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--heads", "nope.yaml"], "--heads: scene 'nope.yaml' not found"),
        (["--format", "tiff"], "--format: expected png, jpg and/or coco"),
        (["--format", "png,jpg"], "--format: choose one image format"),
        (["--passes", "albedo"], "--passes: expected depth and/or normals"),
        (["--backgrounds", "nowhere"], "--backgrounds: folder 'nowhere' not found"),
        (["--identities", "-1"], "--identities: must be between 0"),
    ],
)
def test_identity_and_label_option_errors(tmp_path, args, fragment):
    assert_user_error(mimika("dataset", "--out", str(tmp_path / "ds"), "--count", "2", *args), fragment)


def test_a_scene_without_landmarks_still_makes_a_dataset(tmp_path):
    """Any scene works as before (images, masks, AUs); without mimika's landmark names it has no 68 points."""
    from tests.helpers import grid_scene

    scene = grid_scene(tmp_path)
    out = tmp_path / "ds"
    result = mimika("dataset", str(scene), "--out", str(out), "--count", "2", "--size", "48x48", "--workers", "1",
                    "--quiet", "--format", "png,coco")
    assert result.returncode == 0, result.stderr
    assert "lacks the landmarks the 68 points are placed by" in result.stdout
    lab = _labels(out)[0]
    assert lab["landmarks_2d"] is None and lab["contractions"]
    assert (np.asarray(Image.open(out / lab["mask"])) > 0).any()
    coco = json.loads((out / "coco.json").read_text())
    assert set(coco["annotations"][0]["keypoints"][2::3]) == {0}


def test_class_rule_errors_say_file_and_line(tmp_path, spec):
    path = tmp_path / "cfg.yaml"
    path.write_text("units:\n  AU12: [0.2, 1]\nclasses:\n  - {name: skin}\n  - {name: lips, objcts: [skin]}\n")
    with pytest.raises(SceneError) as err:
        load_config(path, spec)
    assert "cfg.yaml:5: unknown key 'objcts' in class rule 2" in str(err.value)


def test_backdrops_and_heads_scene(tmp_path):
    """Photo backdrops replace the background pixels only; --heads takes any scene with the landmark names."""
    photos = tmp_path / "photos"
    photos.mkdir()
    Image.fromarray(np.full((40, 60, 3), (250, 10, 10), np.uint8)).save(photos / "red.png")
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text("units:\n  AU12: [0.2, 1.0]\nbackdrop:\n  images: 1.0\n")
    out = tmp_path / "ds"
    result = mimika("dataset", "--out", str(out), "--count", "2", "--size", "64x64", "--workers", "1", "--quiet",
                    "--heads", str(DEFAULT_SCENE), "--backgrounds", str(photos), "--config", str(cfg))
    assert result.returncode == 0, result.stderr
    lab = _labels(out)[0]
    assert lab["backdrop"]["kind"] == "image" and lab["identity"]["id"] == "scene:default"
    image = np.asarray(Image.open(out / lab["image"]), dtype=int)
    mask = np.asarray(Image.open(out / lab["mask"]))
    assert (image[mask == 0][:, 0] - image[mask == 0][:, 1]).min() > 150  # red where nothing is drawn
    assert np.abs(image[mask > 0][:, 0] - image[mask > 0][:, 1]).mean() < 120  # the head is not



def test_mask_covers_what_the_colour_image_shows(tmp_path):
    """The label pass (CPU-deformed mesh) and the colour pass (GPU-deformed) cover the same pixels: on a flat
    backdrop without multisampling, the head's pixels are the mask's, up to a few silhouette pixels."""
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text("units:\n  AU12: [0.5, 1.0]\n  AU26: [0.5, 1.0]\nactive: [1, 2]\n"
                   "lighting:\n  background: [0.0, 0.001]\n")
    out = tmp_path / "ds"
    result = mimika("dataset", "--out", str(out), "--count", "3", "--size", "128x128", "--workers", "1", "--quiet",
                    "--config", str(cfg))
    assert result.returncode == 0, result.stderr
    for lab in _labels(out):
        image = np.asarray(Image.open(out / lab["image"]), dtype=int)
        mask = np.asarray(Image.open(out / lab["mask"])) > 0
        drawn = image.max(axis=2) > 0  # the backdrop is black
        assert mask.sum() > 2000 and (mask != drawn).sum() < 0.01 * mask.sum(), lab["index"]


def test_one_draw_gives_the_mask_and_depth_of_a_separate_label_pass(tmp_path):
    """The colour draw writes class ids as a second attachment (Renderer.write_classes): its colour is the plain
    renderer's to the byte, and its mask and depth are those of the label pass that used to draw the head again
    from the CPU-deformed mesh. The editor's build of the shader has no such output."""
    from pyglet import gl

    from engine.deform.evaluate import evaluate_positions
    from engine.gl.passes import LabelPass
    from game.dataset import backdrop
    from game.dataset.classes import vertex_classes
    from game.dataset.worker import DatasetWorker, Job
    from game.headless import HeadlessRenderer

    size = 96
    job = Job(scenes=(str(DEFAULT_SCENE),), identities=("{}",), config=None, seed=3, width=size, height=size,
              samples=0, mode="textured", out=str(tmp_path), suffix=".png")
    worker = DatasetWorker(job)
    head = worker._head(0)
    plain = HeadlessRenderer(head.scene, size, size, 0, "textured")
    plain.gl.blend_mipmaps = False  # as datasets sample their textures
    plain.settings.shadows = False  # and draw without shadows by default
    plain.settings.occlusion = False  # nor ambient occlusion
    try:
        assert gl.glGetFragDataLocation(plain.gl.face.id, b"class_id") == -1  # the editor's shader
        head.renderer.window.switch_to()
        assert gl.glGetFragDataLocation(head.renderer.gl.face.id, b"class_id") == 1
        plain.window.switch_to()
        labels = LabelPass(plain.gl, vertex_classes(head.config.classes, head.scene.mesh, head.frame), size, size)
        for i in range(3):
            s = sample(head.config, head.scene.spec.facs, 3, i)
            got = {}
            for r in (head.renderer, plain):
                r.window.switch_to()
                r.set_face(s.contractions)
                r.set_view(s.view["yaw"], s.view["pitch"], s.view["distance"],
                           backdrop.clear_colour(s.backdrop, (), (size, size)), s.view["roll"])
                got[r is plain] = r.render()
                if r is head.renderer:  # each context reads its own framebuffers
                    ids, depth = head.target.read_classes(), head.target.read_depth()
            cam = plain.camera
            deformed = evaluate_positions(head.scene.mesh.rest, head.state.influence, head.state.contractions)
            labels.draw(cam.view(), cam.projection(1.0), deformed)
            assert np.array_equal(got[False], got[True]), i
            assert (ids > 0).sum() > 1000 and len(np.unique(ids)) > 5
            assert np.array_equal(ids, labels.read_classes()), i
            assert np.abs(depth - labels.read_depth()).max() < 1e-4, i
        labels.delete()
    finally:
        plain.close()
        head.renderer.window.switch_to()
        worker.close()


def test_a_renderer_switched_to_another_scene_draws_what_a_fresh_one_draws():
    """HeadlessRenderer.switch keeps the context, framebuffer and compiled programs (a dataset's next identity):
    the next scene's pictures are a fresh renderer's to the bit, through a different mesh and back."""
    from engine.scene.build import load_scene
    from game.headless import HeadlessRenderer

    needs_shared(SHARED / "makehuman_head")
    default, other = load_scene(DEFAULT_SCENE), load_scene(SCENES / "makehuman.yaml")
    faces = [{"zygomatic_major_R": 0.8, "jaw": 0.5}, {"frontalis_inner_L": 1.0}, {}]

    def pictures(r: HeadlessRenderer) -> list[np.ndarray]:
        out = []
        for face in faces:
            r.set_face({k: v for k, v in face.items() if k in {d.name for d in r.scene.spec.deformers}})
            r.set_view(15.0, 5.0)
            out.append(r.render())
        return out

    with HeadlessRenderer(default, 96, 96, 0, "textured") as r:
        first = pictures(r)
        programs = dict(r.programs._programs)
        r.switch(other)
        switched = pictures(r)
        # kept: only a build for another material count is new (MakeHuman has fewer materials)
        assert all(r.programs._programs[k] is p for k, p in programs.items())
        programs = dict(r.programs._programs)
        r.switch(load_scene(DEFAULT_SCENE))
        back = pictures(r)
        assert r.programs._programs == programs  # nothing compiled again
    with HeadlessRenderer(other, 96, 96, 0, "textured") as fresh:
        expected = pictures(fresh)
    assert all(np.array_equal(a, b) for a, b in zip(switched, expected, strict=True))
    assert all(np.array_equal(a, b) for a, b in zip(back, first, strict=True))
    assert not np.array_equal(first[0], switched[0])
