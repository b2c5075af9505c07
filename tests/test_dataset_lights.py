"""Dataset lights (data/dataset.yaml ``lights``, docs/datasets.md): off by default (the editor's rig, the same
pixels as when the lights were constants of face.frag), drawn last, placed about the face, coloured by their
temperature, and in every label as they were used."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest
from PIL import Image

from engine.gl.lights import DEFAULT_LIGHTS, Light, LightRig
from engine.scene.spec import load_scene_spec
from game.dataset import lights
from game.dataset.backdrop import kelvin_rgb
from game.dataset.sampling import load_config, sample
from tests.conftest import DEFAULT_SCENE
from tests.test_cli import mimika
from tests.test_dataset import config_error

CONFIG = "units:\n  AU12: [0.2, 1.0]\n  AU26: [0.2, 1.0]\nview:\n  yaw: [-20, 20]\n  roll: [-8, 8]\n"
GL_TO_CV = np.array([1.0, -1.0, -1.0])


@pytest.fixture(scope="module")
def spec():
    return load_scene_spec(DEFAULT_SCENE)


def test_kelvin_to_rgb_gives_known_values():
    # Tanner Helland's fit, as its ports publish it (tempergb: 2500 K -> (255, 159, 70))
    assert tuple(np.round(kelvin_rgb(2500.0) * 255).astype(int)) == (255, 159, 70)
    # Mitchell Charity's black-body table (CIE 1964 10°), the data the fit was made from: within 7 levels
    table = {2000: (255, 137, 18), 3000: (255, 180, 107), 4000: (255, 209, 163), 5000: (255, 228, 206),
             6500: (255, 249, 253), 8000: (227, 233, 255), 10000: (204, 219, 255)}
    for kelvin, rgb in table.items():
        assert np.abs(kelvin_rgb(float(kelvin)) * 255 - rgb).max() < 7, kelvin
    # a light's colour is as a camera balanced for 6500 K sees it: white there, warmer below, cooler above
    assert np.allclose(lights.light_colour(6500.0), 1.0)
    warm, cool = lights.light_colour(3000.0), lights.light_colour(9000.0)
    assert warm[0] > warm[1] > warm[2] and cool[2] > cool[1] > cool[0]


def test_lights_are_off_by_default_and_change_no_other_draw(tmp_path, spec):
    plain = load_config(None, spec)
    assert plain.lights is None
    s = sample(plain, spec.facs, 0, 3)
    assert s.lights is None and "lights" not in s.label("x.png")
    path = tmp_path / "cfg.yaml"
    path.write_text(CONFIG + "occluders:\n  probability: 0.5\n")
    without = load_config(path, spec)
    path.write_text(CONFIG + "occluders:\n  probability: 0.5\nlights:\n  count: [1, 3]\n"
                    "  key: {kelvin: [3000, 3500]}\n  ambient: [0.05, 0.2]\n")
    config = load_config(path, spec)
    assert config.class_names() == without.class_names()
    counts = set()
    for i in range(40):
        a, b = sample(without, spec.facs, 5, i), sample(config, spec.facs, 5, i)
        assert (a.terms, a.view, a.light, a.backdrop, a.occluders) == (b.terms, b.view, b.light, b.backdrop,
                                                                       b.occluders)
        assert b.lights == sample(config, spec.facs, 5, i).lights  # a function of (seed, i)
        sources = b.lights["sources"]
        counts.add(len(sources))
        assert [s["role"] for s in sources] == list(lights.ROLES[:len(sources)])
        key = sources[0]
        assert 3000 <= key["kelvin"] <= 3500 and -70 <= key["azimuth"] <= 70 and 0.45 <= key["intensity"] <= 0.8
        assert np.allclose(key["colour"], lights.light_colour(key["kelvin"]), atol=1e-4)
        assert 0.05 <= b.lights["ambient"] <= 0.2
    assert counts == {1, 2, 3}
    # the lights' own stream: occluders on or off leave them as they were
    path.write_text(CONFIG + "lights:\n  count: [1, 3]\n  key: {kelvin: [3000, 3500]}\n  ambient: [0.05, 0.2]\n")
    bare = load_config(path, spec)
    assert all(sample(bare, spec.facs, 5, i).lights == sample(config, spec.facs, 5, i).lights for i in range(10))
    # a wider count leaves each drawn light as it was
    path.write_text(CONFIG + "occluders:\n  probability: 0.5\nlights:\n  count: 3\n"
                    "  key: {kelvin: [3000, 3500]}\n  ambient: [0.05, 0.2]\n")
    three = load_config(path, spec)
    for i in range(10):
        one, all_three = sample(config, spec.facs, 5, i).lights, sample(three, spec.facs, 5, i).lights
        assert all_three["sources"][:len(one["sources"])] == one["sources"]


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("lights:\n  cont: 2\n", "cfg.yaml:8: unknown key 'cont' in 'lights' (did you mean 'count'"),
        ("lights:\n  count: 4\n", "cfg.yaml:8: 'count' must be a whole number 1-3"),
        ("lights:\n  count: [0, 2]\n", "cfg.yaml:8: 'count' must be a whole number 1-3"),
        ("lights:\n  count: [1.5, 2]\n", "cfg.yaml:8: 'count' must be a whole number 1-3"),
        ("lights:\n  key:\n    kelvin: [500, 3000]\n", "cfg.yaml:9: 'key: kelvin' must be within 1000..40000"),
        ("lights:\n  fill:\n    elevation: [0, 120]\n", "cfg.yaml:9: 'fill: elevation' must be within -90..90"),
        ("lights:\n  rim:\n    intensity: [-1, 0.2]\n", "cfg.yaml:9: 'rim: intensity' must be at least 0"),
        ("lights:\n  rim:\n    azimut: [0, 10]\n", "cfg.yaml:9: unknown key 'azimut' in 'lights: rim'"),
        ("lights:\n  key:\n    azimuth: [10, 0]\n", "cfg.yaml:9: 'azimuth' is reversed or empty"),
        ("lights:\n  ambient: [-0.1, 0.2]\n", "cfg.yaml:8: 'ambient' must be at least 0"),
        ("lights: 3\n", "cfg.yaml:7: 'lights' must be a mapping"),
    ],
)
def test_light_config_errors_say_file_and_line(tmp_path, spec, text, fragment):
    assert fragment in config_error(tmp_path, spec, CONFIG + text)


def test_directions_are_about_the_face_and_turn_with_it():
    """Azimuth 0 is in front of the face, +90 its right axis, elevation 90 above it; in view space they turn
    with the view, and the label's camera-space direction is the view-space one in OpenCV axes."""
    frontal = np.eye(4)
    frame = np.eye(3)  # rows right, up, front = the view's x, y, z: the face looks at the camera
    drawn = {"ambient": 0.1, "sources": [
        {"role": r, "azimuth": az, "elevation": el, "intensity": 0.5, "kelvin": 6500.0, "colour": [1.0, 1.0, 1.0]}
        for r, (az, el) in zip(lights.ROLES, [(0.0, 0.0), (90.0, 0.0), (0.0, 90.0)], strict=True)]}
    dirs = lights.view_directions(drawn, frontal, frame)
    assert np.allclose(dirs, [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-12)
    label = lights.label(drawn, dirs)
    assert np.allclose([s["direction"] for s in label["sources"]], [[0, 0, -1], [1, 0, 0], [0, -1, 0]], atol=1e-9)
    turned = np.eye(4)  # the camera turned 30° about the up axis: every light turns with the head
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    turned[:3, :3] = [[c, 0, -s], [0, 1, 0], [s, 0, c]]
    assert np.allclose(lights.view_directions(drawn, turned, frame), [turned[:3, :3] @ d for d in dirs])
    rig = lights.rig({**drawn, "sources": drawn["sources"][:1]}, dirs[:1])
    assert rig.key.intensity == 0.5 and rig.fill.intensity == 0.0 and rig.rim.intensity == 0.0
    assert rig.ambient == (0.1, 0.1, 0.1)


def _constant_rig_source(text: str) -> str:
    """face.frag as it was before its lights became uniforms: the editor's rig as constants."""
    values = {"u_key_dir": "normalize(vec3(-0.45, 0.55, 0.70))", "u_key_colour": "vec3(1.0)",
              "u_key_intensity": "0.62", "u_key_specular": "vec3(0.8)",
              "u_fill_dir": "normalize(vec3(0.65, 0.05, 0.55))", "u_fill_colour": "vec3(0.92, 0.96, 1.0)",
              "u_fill_intensity": "0.22", "u_rim_dir": "normalize(vec3(0.0, 0.4, -1.0))",
              "u_rim_colour": "vec3(0.08)", "u_ambient": "vec3(0.16)"}
    for name, value in values.items():
        kind = "float" if name.endswith("intensity") else "vec3"
        declaration = f"uniform {kind} {name};"
        assert declaration in text, declaration
        text = text.replace(declaration, f"const {kind} {name} = {value};")
    return text


def _render(scene, mode: str, rig: LightRig | None = None, samples: int = 0) -> np.ndarray:
    from game.headless import HeadlessRenderer

    with HeadlessRenderer(scene, 120, 120, samples, mode) as r:
        if rig is not None:
            r.gl.lights = rig
        r.set_face({"zygomatic_major_R": 0.7, "jaw": 0.4})
        r.set_view(25.0, 5.0)
        return r.render()


def test_the_editors_rig_gives_the_pixels_of_the_constants_it_replaced(monkeypatch):
    """`mimika render` and the editor keep their images to the bit: the uniforms with the default rig draw what
    face.frag drew with the rig as constants."""
    from engine.gl import program
    from engine.scene.build import load_scene

    scene = load_scene(DEFAULT_SCENE)
    now = {mode: _render(scene, mode, samples=4 if mode == "textured" else 0) for mode in ("textured", "clay")}
    original = program.shader_source
    monkeypatch.setattr(program, "shader_source",
                        lambda name: _constant_rig_source(original(name)) if name == "face.frag" else original(name))
    for mode, image in now.items():
        before = _render(scene, mode, samples=4 if mode == "textured" else 0)
        assert np.array_equal(image, before), mode


def test_light_colours_and_intensities_reach_the_shader():
    from engine.scene.build import load_scene

    scene = load_scene(DEFAULT_SCENE)
    dark = Light((0.0, 0.0, 1.0), intensity=0.0)
    red = LightRig(key=Light((0.2, 0.3, 1.0), (1.0, 0.0, 0.0), 0.8), fill=dark, rim=dark, ambient=(0.0, 0.0, 0.0))
    image = _render(scene, "clay", red).astype(int)
    head = np.abs(image - _render(scene, "clay", LightRig(dark, dark, dark, (0.0, 0.0, 0.0)))).sum(axis=2) > 0
    assert head.sum() > 1000  # the lit head against the clear colour
    assert image[head, 0].mean() > 60 and image[head, 1].max() == 0 and image[head, 2].max() == 0
    white = _render(scene, "clay", LightRig(key=Light((0.2, 0.3, 1.0), intensity=0.8), fill=dark, rim=dark,
                                            ambient=(0.0, 0.0, 0.0))).astype(int)
    assert np.array_equal(white[head, 0], image[head, 0])  # the red light's red is the white light's
    assert white[head, 1].mean() > 60
    default = _render(scene, "clay", DEFAULT_LIGHTS)
    assert np.array_equal(default, _render(scene, "clay"))


def test_a_dataset_with_lights_labels_what_it_lit(tmp_path):
    """With ``lights`` only the images change (masks, and every other label, are those of the same seed
    without), each image equals a fresh render lit by the rig its label describes, and a config without the
    section renders with the editor's rig."""
    from engine.scene.build import load_scene
    from game.dataset import backdrop
    from game.dataset.worker import composite, expose, exposed, gains
    from game.headless import HeadlessRenderer

    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(CONFIG)
    lit_cfg = tmp_path / "lit.yaml"
    lit_cfg.write_text(CONFIG + "lights:\n  count: [1, 3]\n")
    folders = {}
    for name, path in (("plain", cfg), ("lit", lit_cfg)):
        folders[name] = tmp_path / name
        result = mimika("dataset", "--out", str(folders[name]), "--count", "5", "--size", "96x96", "--workers",
                        "1", "--quiet", "--config", str(path), "--seed", "4")
        assert result.returncode == 0, result.stderr
    labels = {k: [json.loads(line) for line in (f / "labels.jsonl").read_text().splitlines()]
              for k, f in folders.items()}
    scene = load_scene(DEFAULT_SCENE)
    scene.spec.wrinkles = replace(scene.spec.wrinkles, enabled=False)  # as datasets draw by default
    config = load_config(lit_cfg, scene.spec)
    with HeadlessRenderer(scene, 96, 96, 0, "textured") as fresh:
        fresh.gl.blend_mipmaps = False  # as datasets sample their textures
        fresh.settings.shadows = False  # and draw without shadows by default
        fresh.settings.occlusion = False  # nor ambient occlusion
        for plain, lit in zip(labels["plain"], labels["lit"], strict=True):
            assert "lights" not in plain
            assert {k: v for k, v in lit.items() if k != "lights"} == plain
            stem = f"{lit['index']:06d}.png"
            mask = np.asarray(Image.open(folders["lit"] / "masks" / stem))
            assert np.array_equal(mask, np.asarray(Image.open(folders["plain"] / "masks" / stem)))
            picture = np.asarray(Image.open(folders["lit"] / "images" / stem))
            assert not np.array_equal(picture, np.asarray(Image.open(folders["plain"] / "images" / stem)))
            drawn = lit["lights"]
            for s in drawn["sources"]:  # the camera-space direction is the one drawn about the face
                assert abs(np.linalg.norm(s["direction"]) - 1.0) < 1e-4
            s = sample(config, scene.spec.facs, 4, lit["index"])
            assert [{k: v for k, v in src.items() if k != "direction"} for src in drawn["sources"]] == \
                s.lights["sources"]
            # relight a fresh renderer from the label alone: the same picture
            dirs = [GL_TO_CV * np.asarray(src["direction"]) for src in drawn["sources"]]
            back_gain, head_gain = gains(s)
            expose(fresh.gl, lights.rig(drawn, dirs), head_gain)
            fresh.set_face(s.contractions)
            fresh.set_view(s.view["yaw"], s.view["pitch"], s.view["distance"],
                           exposed(backdrop.clear_colour(s.backdrop, (), (96, 96)), back_gain), s.view["roll"])
            expected = composite(fresh.render(), mask, backdrop.pixels(s.backdrop, (), (96, 96)), back_gain)
            assert np.abs(expected.astype(int) - picture).max() <= 1
