"""Materials and window antialiasing: MTL colours without textures, textures with alpha blended over what is
behind them, the transparent pass only when something is see-through, FXAA smoothing edges only."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from tests.conftest import DEFAULT_SCENE
from tests.helpers import grid_obj, write

SIZE = 96
SCENE = """\
mesh:
  obj: grid.obj
  select: [front]
camera:
  distance: 1.3
zones: []
"""


def _grid_with_material(folder: Path, kd: str, texture: np.ndarray | None) -> Path:
    obj = grid_obj(folder / "grid.obj")
    text = obj.read_text()
    obj.write_text("mtllib grid.mtl\n" + text.replace("o front\n", "o front\nusemtl front\n")
                   .replace("o back\n", "o back\nusemtl back\n"))
    mtl = f"newmtl front\nKd {kd}\nKs 0 0 0\n"
    if texture is not None:
        Image.fromarray(texture).save(folder / "front.png")
        mtl += "map_Kd front.png\n"
    write(folder / "grid.mtl", mtl + "newmtl back\nKd 0.05 0.9 0.05\nKs 0 0 0\n")
    return write(folder / "scene.yaml", SCENE)


def _render(scene_path: Path) -> tuple[np.ndarray, object]:
    from engine.ecs.runtime import make_app
    from engine.gl.offscreen import render_offscreen
    from engine.gl.systems import add_gl_systems
    from engine.scene.build import load_scene

    app = make_app(load_scene(scene_path))
    renderer = add_gl_systems(app)
    try:
        return render_offscreen(app, SIZE, SIZE, samples=0)[..., :3].astype(np.int16), renderer
    finally:
        app.stop()


def test_untextured_material_renders_its_mtl_colour(gl_window, tmp_path):
    pixels, _ = _render(_grid_with_material(tmp_path, "0.9 0.1 0.1", None))
    centre = pixels[SIZE // 2 - 4:SIZE // 2 + 4, SIZE // 2 - 4:SIZE // 2 + 4].reshape(-1, 3).mean(axis=0)
    assert centre[0] > 2.5 * centre[1] and centre[0] > 2.5 * centre[2], centre


def test_scene_material_overrides_recolour_and_blend_without_touching_the_mtl(gl_window, tmp_path):
    """mesh.materials: a red MTL colour turned blue by the scene, and made half see-through (the green back sheet
    shows); an unknown material or a colour out of range names its line."""
    from engine.core.errors import MimikaError
    from engine.scene.build import load_scene

    scene = _grid_with_material(tmp_path, "0.9 0.1 0.1", None)
    mtl = (tmp_path / "grid.mtl").read_text()
    text = SCENE.replace("  select: [front]\n", "  select: [front]\n  materials:\n    front: MATERIAL\n")
    write(scene, text.replace("MATERIAL", "{diffuse: [0.1, 0.1, 0.9]}"))
    blue, _ = _render(scene)
    write(scene, text.replace("MATERIAL", "{diffuse: [0.9, 0.9, 0.9], opacity: 0.5}"))
    faded, renderer = _render(scene)
    c = (slice(SIZE // 2 - 4, SIZE // 2 + 4),) * 2
    b, f = blue[c].reshape(-1, 3).mean(axis=0), faded[c].reshape(-1, 3).mean(axis=0)
    assert b[2] > 2.5 * b[0], b
    assert f[1] > f[0] + 25, f  # green from behind comes through
    assert renderer.batches[0].blend_textured
    assert (tmp_path / "grid.mtl").read_text() == mtl
    rgba = np.zeros((4, 4, 4), np.uint8)
    rgba[...] = (20, 200, 30, 255)
    Image.fromarray(rgba).save(tmp_path / "green.png")
    write(scene, text.replace("MATERIAL", "{diffuse: [1, 1, 1], diffuse_map: green.png}"))
    green, _ = _render(scene)
    g = green[c].reshape(-1, 3).mean(axis=0)
    assert g[1] > 2 * g[0], g  # the scene's texture replaces the MTL's colour
    write(scene, text.replace("front: MATERIAL", "frnt: {opacity: 0.5}"))
    with pytest.raises(MimikaError, match=r"scene\.yaml:5: 'materials' names 'frnt'.*did you mean 'front'"):
        load_scene(scene)
    write(scene, text.replace("MATERIAL", "{diffuse: [2, 0, 0]}"))
    with pytest.raises(MimikaError, match=r"scene\.yaml:5: 'diffuse' of material 'front' must be 3 numbers"):
        load_scene(scene)


def test_texture_alpha_is_blended_over_what_lies_behind(gl_window, tmp_path):
    """Half-transparent white in front of the green back sheet: the pixel is between the two, and only the
    see-through material goes to the transparent pass."""
    rgba = np.zeros((8, 8, 4), np.uint8)
    rgba[...] = (255, 255, 255, 128)
    see_through, renderer = _render(_grid_with_material(tmp_path, "1 1 1", rgba))
    rgba[..., 3] = 255
    (tmp_path / "opaque").mkdir()
    opaque, opaque_renderer = _render(_grid_with_material(tmp_path / "opaque", "1 1 1", rgba))
    c = (slice(SIZE // 2 - 4, SIZE // 2 + 4),) * 2
    mixed, solid = see_through[c].reshape(-1, 3).mean(axis=0), opaque[c].reshape(-1, 3).mean(axis=0)
    assert solid[0] > 150 and abs(solid[0] - solid[1]) < 10, solid  # opaque white-grey: no green shows
    assert mixed[1] > mixed[0] + 25, mixed  # green from behind comes through
    assert [b.blend_textured for b in renderer.batches] == [True, False]
    assert not any(b.blend_textured for b in opaque_renderer.batches)


def test_fxaa_smooths_edges_and_leaves_flat_regions_alone(gl_window):
    from engine.ecs.components import Viewport
    from engine.ecs.runtime import make_app
    from engine.gl.framebuffer import Offscreen, WindowTarget
    from engine.gl.systems import add_gl_systems
    from engine.scene.build import load_scene

    app = make_app(load_scene(DEFAULT_SCENE))
    add_gl_systems(app)
    size = 160
    app.insert(Viewport(size, size))
    shown = Offscreen(size, size)
    images = {}
    try:
        for method in ("none", "fxaa"):
            target = WindowTarget(method)
            if method == "none":
                shown.bind()
            else:
                target.begin(size, size)
            app.step(0.0)
            target.present(into=shown.fbo)
            images[method] = shown.read()[..., :3].astype(np.int16)
            target.delete()
    finally:
        shown.delete()
        app.stop()
    plain, smooth = images["none"], images["fxaa"]
    background = np.all(plain == plain[0, 0], axis=-1)
    edge = background ^ np.roll(background, 1, axis=1)  # pixels beside the silhouette, left-right
    changed = np.any(plain != smooth, axis=-1)
    assert edge.sum() > 50
    assert changed[edge].mean() > 0.3, "FXAA left the silhouette as it was"
    near_edge = np.any([np.roll(~background, (dy, dx), axis=(0, 1)) for dy in range(-2, 3)
                        for dx in range(-2, 3)], axis=0)
    assert not changed[background & ~near_edge].any(), "FXAA changed flat background"


@pytest.mark.parametrize("renderer_name, software", [("llvmpipe (LLVM 15.0.6, 256 bits)", True),
                                                     ("NVIDIA GeForce RTX 3080/PCIe/SSE2", False)])
def test_auto_antialias_uses_msaa_only_on_a_real_gpu(renderer_name, software):
    from engine.gl.framebuffer import SOFTWARE_RENDERERS

    assert any(name in renderer_name.lower() for name in SOFTWARE_RENDERERS) == software


def test_decoded_textures_are_cached_by_content_and_never_trusted_when_corrupt(tmp_path):
    from engine.core.cache import read_entry
    from engine.gl.meshgpu import decode_image

    image = tmp_path / "skin.png"
    pixels = np.random.default_rng(1).integers(0, 255, (16, 24, 4), dtype=np.uint8)
    Image.fromarray(pixels).save(image)
    cache = tmp_path / ".mimika-cache"
    first = decode_image(image, cache)
    assert np.array_equal(first, pixels[::-1]) and len(list(cache.glob("*.npz"))) == 1
    entry = next(cache.glob("*.npz"))
    assert np.array_equal(decode_image(image, cache), first)  # served from the cache
    raw = bytearray(entry.read_bytes())
    raw[len(raw) // 2] ^= 0xFF  # one flipped byte in the stored pixels
    entry.write_bytes(bytes(raw))
    assert np.array_equal(decode_image(image, cache), first)
    entry.write_bytes(b"not a cache entry")  # truncated / garbage
    assert np.array_equal(decode_image(image, cache), first)
    assert read_entry(entry)["rgba"].shape == (16, 24, 4)  # rewritten
    Image.fromarray(pixels[:, ::-1].copy()).save(image)  # the texture changed: another entry, new pixels
    assert np.array_equal(decode_image(image, cache), pixels[::-1, ::-1])
    assert len(list(cache.glob("*.npz"))) == 2


def test_a_scene_texture_opens_ict_cornea_so_its_irises_show_and_the_lids_still_cover_them(tmp_path):
    """ICT-FaceKit ships no textures: without one the sclera ball hides the iris ball inside it. The test scene
    gives the sclera ict_eye.png (clear cornea, pupil) through mesh.materials; a blink still covers the iris."""
    import subprocess
    import sys

    from tests.conftest import SCENES

    def brown_pixels(*extra: str) -> int:
        out = tmp_path / "eye.png"
        result = subprocess.run([sys.executable, "-m", "game", "render", str(SCENES / "ict.yaml"), "--out", str(out),
                                 "--size", "120x120", "--target", "eye_R_center", "--distance", "0.4",
                                 "--no-plugins", *extra], capture_output=True, text=True, timeout=120)
        assert result.returncode == 0, result.stderr
        rgb = np.asarray(Image.open(out).convert("RGB")).astype(int)[40:80, 40:80]
        return int(((rgb[..., 0] - rgb[..., 2] > 40) & (rgb[..., 0] > rgb[..., 1])).sum())

    open_eye = brown_pixels()
    assert open_eye > 30, "the iris must show through the cornea"
    assert brown_pixels("--au", "AU45=1") < 0.1 * open_eye, "a closed lid covers it"
