"""Skin lines from the skin's own compression (engine/deform/strain.py, shaders' WRINKLES builds): the strain the
GPU sums agrees with the numpy twin, the lines appear where the skin is compressed and nowhere at rest, and the
still-frame path draws the same pixels."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from engine.deform import strain as st
from engine.scene.build import load_scene
from tests.conftest import DEFAULT_SCENE, SCENES
from tests.helpers import GRID_SCENE, grid_scene

# zones draw no lines unless asked (their hard-edged selections compress the skin only where they end)
WRINKLED_GRID = GRID_SCENE.replace("    shape: ", "    wrinkles: 1\n    shape: ")


def test_triangle_strain_of_a_uniform_gradient_is_exact():
    xs, ys = np.meshgrid(np.linspace(0.0, 1.0, 4), np.linspace(0.0, 1.0, 4))
    rest = np.c_[xs.ravel(), ys.ravel(), np.zeros(16)]
    tris = np.array([[i * 4 + j, i * 4 + j + 1, i * 4 + j + 5] for i in range(3) for j in range(3)]
                    + [[i * 4 + j, i * 4 + j + 5, i * 4 + j + 4] for i in range(3) for j in range(3)])
    # u = (-0.1 x + 0.04 y, 0.02 x + 0.05 y, 0.3 x): strain xx -0.1, yy 0.05, xy (0.04 + 0.02) / 2; the out-of-plane
    # part moves the skin off its plane and is no in-plane strain
    delta = np.c_[-0.1 * rest[:, 0] + 0.04 * rest[:, 1], 0.02 * rest[:, 0] + 0.05 * rest[:, 1], 0.3 * rest[:, 0]]
    tensor, area = st.triangle_strains(rest, tris, delta)
    assert np.allclose(tensor, [-0.1, 0.05, 0.0, 0.03, 0.0, 0.0], atol=1e-12)
    assert np.isclose(area.sum(), 1.0)


def _feedback(scene, contractions: np.ndarray):
    """(the skin-line weights per render vertex read back from the transform-feedback buffer, the twin's): the
strain sum and everything line_weights makes of it."""
    from engine.ecs.components import DeformState
    from engine.ecs.runtime import make_app
    from engine.ecs.world import names, set_contraction
    from engine.gl.offscreen import render_offscreen
    from engine.gl.systems import add_gl_systems

    app = make_app(scene)
    renderer = add_gl_systems(app)
    try:
        for name, value in zip(names(), contractions, strict=True):
            set_contraction(name, value)
        render_offscreen(app, 32, 32, samples=0)  # selection + upload, like a frame
        out = renderer.deformed()[0]  # what the frame drew: deform_tf.vert's outputs
        state = app.get(DeformState)
        mesh = scene.mesh
        entries = renderer.gpu._strains(state.influence)
        frame = st.evaluate_strain(state.influence, entries, state.contractions)
        cpu = st.line_weights(frame, mesh.rest, mesh.normals, mesh.frame, st.skin_origin(mesh), scene.spec.wrinkles,
                              mesh.size)[mesh.vertex_pos]
    finally:
        app.stop()
        renderer.delete()
    return out[:, 3:].astype(np.float64), cpu


@pytest.mark.parametrize("scene_name", ["grid", "makehuman.yaml"])
def test_gpu_strain_equals_the_twin(gl_window, tmp_path, scene_name):
    scene = load_scene(grid_scene(tmp_path, WRINKLED_GRID) if scene_name == "grid" else SCENES / scene_name)
    rng = np.random.default_rng(3)
    contractions = np.array([rng.uniform(*d.range) for d in scene.spec.deformers])
    gpu, cpu = _feedback(scene, contractions)
    scale = np.abs(cpu).max()
    assert scale > 0.01, "the test must actually strain the skin"
    assert np.abs(gpu - cpu).max() <= 1e-4 * scale


def _render(scene, aus: list[str], size: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """(first frame, the same face drawn again as a still frame from the captured buffer), RGB."""
    from game.commands.export import face_values
    from game.headless import HeadlessRenderer

    with HeadlessRenderer(scene, size, size, 0, "textured") as r:
        r.set_face(face_values(scene, [], aus, []) or {})
        first = r.render()[..., :3].copy()
        still = r.render()[..., :3].copy()
    return first, still


def _high_pass(rgb: np.ndarray) -> np.ndarray:
    """Luminance minus its 5x5 box blur: what fine lines add."""
    lum = rgb.astype(np.float64) @ [0.299, 0.587, 0.114]
    pad = np.pad(lum, 2, mode="edge")
    blur = sum(pad[i:i + lum.shape[0], j:j + lum.shape[1]] for i in range(5) for j in range(5)) / 25.0
    return lum - blur


def test_lines_appear_where_the_skin_is_compressed_and_never_at_rest(gl_window):
    scene = load_scene(DEFAULT_SCENE)
    assert scene.spec.wrinkles.enabled, "on by default"
    plain = load_scene(DEFAULT_SCENE)
    plain.spec.wrinkles = replace(plain.spec.wrinkles, enabled=False)
    rest_on, rest_on_still = _render(scene, [])
    rest_off, _ = _render(plain, [])
    assert np.array_equal(rest_on, rest_off), "zero strain must change no pixel"
    assert np.array_equal(rest_on, rest_on_still)
    raised_on, raised_still = _render(scene, ["AU1=1", "AU2=1"])
    raised_off, _ = _render(plain, ["AU1=1", "AU2=1"])
    assert np.array_equal(raised_on, raised_still), "the still-frame path carries the strain too"
    changed = np.abs(raised_on.astype(int) - raised_off.astype(int)).max(axis=2) > 6
    rows, cols = np.nonzero(changed)
    assert len(rows) > 200, "brows raised: forehead lines"
    face = np.nonzero((rest_off.astype(int) - rest_off[0, 0].astype(int)).any(axis=2))
    top, bottom = face[0].min(), face[0].max()
    # the lines are on the forehead: above the eyes, in the upper part of the head
    assert np.median(rows) < top + 0.4 * (bottom - top)
    # the upper part of where they are (the brows' hair, below, is high-frequency anyway)
    r0, r1 = np.percentile(rows, [5, 60]).astype(int)
    c0, c1 = np.percentile(cols, [10, 90]).astype(int)
    box = (slice(r0, r1 + 1), slice(c0, c1 + 1))
    hf_on, hf_off = (np.abs(_high_pass(img)[box]).mean() for img in (raised_on, raised_off))
    hf_rest = np.abs(_high_pass(rest_off)[box]).mean()
    assert hf_on > 3.0 * hf_off and hf_on > 3.0 * hf_rest, (hf_on, hf_off, hf_rest)  # ~5x on the default head


def test_the_wrinkles_key_is_read_and_checked_with_file_and_line(tmp_path):
    from engine.core.errors import SceneError
    from engine.scene.spec import load_scene_spec
    from tests.helpers import GRID_SCENE

    path = grid_scene(tmp_path, GRID_SCENE + "wrinkles: {strength: 0.5, threshold: 0.2, enabled: false}\n")
    got = load_scene_spec(path).wrinkles
    assert (got.enabled, got.strength, got.threshold, got.wavelength) == (False, 0.5, 0.2, st.Wrinkles().wavelength)
    assert load_scene_spec(grid_scene(tmp_path)).wrinkles == st.Wrinkles()
    line = GRID_SCENE.count("\n") + 1
    for text, fragment in (("wrinkles: {strenght: 1}\n", "did you mean 'strength'"),
                           ("wrinkles: {wavelength: 0}\n", "wavelength"),
                           ("wrinkles: {cavity: 2}\n", "cavity"),
                           ("wrinkles: 3\n", "wrinkles")):
        with pytest.raises(SceneError) as info:
            load_scene_spec(grid_scene(tmp_path, GRID_SCENE + text))
        message = str(info.value)
        assert f":{line}:" in message and fragment in message, message


def test_no_wrinkles_option_turns_the_scene_lines_off(tmp_path):
    import argparse

    from game.options import add_view_options, parse_view

    parser = argparse.ArgumentParser()
    add_view_options(parser)
    scene = load_scene(grid_scene(tmp_path))
    parse_view(parser.parse_args([]), scene)
    assert scene.spec.wrinkles.enabled
    parse_view(parser.parse_args(["--no-wrinkles"]), scene)
    assert not scene.spec.wrinkles.enabled


def test_zones_draw_no_lines_unless_asked_and_muscles_do(tmp_path):
    """A zone's 'wrinkles' defaults to 0 (the thesis' lip-corner triangle drew rings where it ends), a muscle's to
    1; the standard rig turns them off for the tissue that bulges (zygomatic, smile pads), the lip stretch and the
    frown's pads (they drew creases down from the corners that the artist's frown lacks), and halves the crow's
    feet."""
    from engine.scene.spec import load_scene_spec

    assert [d.wrinkles for d in load_scene_spec(grid_scene(tmp_path)).deformers] == [0.0, 0.0, 0.0]
    assert [d.wrinkles for d in load_scene_spec(grid_scene(tmp_path, WRINKLED_GRID)).deformers] == [1.0, 1.0, 1.0]
    spec = load_scene_spec(DEFAULT_SCENE)
    off = {d.name for d in spec.deformers if d.wrinkles == 0.0}
    assert off == {d.name for d in spec.deformers if d.kind.section.name == "zones"} | {
        f"{m}_{s}" for m in ("zygomatic_major", "smile_pads", "risorius", "frown_pads") for s in "RL"}
    half = {d.name for d in spec.deformers if d.wrinkles == 0.5}
    assert half == {"orbicularis_oculi_R", "orbicularis_oculi_L"}  # the crow's feet at half strength
    assert all(d.wrinkles == 1.0 for d in spec.deformers if d.name not in off | half)
