"""Mipmaps kept in the scene's cache are the driver's own bytes (issue 16: making them costs a new process ~80 ms of
llvmpipe compiling its mipmap shader): a texture loaded from the cache equals one the driver mipmapped itself,
level for level, and a damaged entry is made again."""

from __future__ import annotations

import numpy as np
from PIL import Image


def _levels(texture: int) -> list[np.ndarray]:
    from pyglet import gl

    from engine.gl.meshgpu import _levels as sizes

    gl.glBindTexture(gl.GL_TEXTURE_2D, texture)
    width, height = gl.GLint(), gl.GLint()
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH, width)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_HEIGHT, height)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    out = []
    for level, (w, h) in enumerate(sizes(width.value, height.value)):
        pixels = np.empty((h, w, 4), np.uint8)
        gl.glGetTexImage(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels.ctypes.data)
        out.append(pixels)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
    return out


def test_cached_mipmaps_are_the_drivers_and_a_damaged_entry_is_made_again(gl_window, tmp_path, monkeypatch):
    from pyglet import gl

    from engine.core.cache import read_entry
    from engine.gl.meshgpu import load_texture

    image = tmp_path / "skin.png"
    pixels = np.random.default_rng(16).integers(0, 255, (48, 80, 4), dtype=np.uint8)  # not square, not 2^n
    pixels[..., 3] = 255
    Image.fromarray(pixels).save(image)
    cache = tmp_path / ".mimika-cache"
    made: list[int] = []
    generate = gl.glGenerateMipmap
    monkeypatch.setattr(gl, "glGenerateMipmap", lambda target: (made.append(1), generate(target)))
    textures = []
    try:
        textures.append(load_texture(image, [], None)[0])  # no cache: the driver makes them, as before
        before = set(cache.glob("*.npz")) if cache.exists() else set()
        textures.append(load_texture(image, [], cache)[0])  # made by the driver and stored
        stored = set(cache.glob("*.npz")) - before
        assert len(stored) == 2  # the decoded image and its mipmaps
        assert len(made) == 2
        textures.append(load_texture(image, [], cache)[0])  # uploaded from the cache
        assert len(made) == 2
        mips = max(stored, key=lambda p: len(read_entry(p)))
        mips.write_bytes(b"damaged")
        textures.append(load_texture(image, [], cache)[0])  # made again
        assert len(made) == 3
        reference = _levels(textures[0])
        assert len(reference) == 7 and reference[-1].shape == (1, 1, 4)  # 80×48 … 1×1
        for texture in textures[1:]:
            levels = _levels(texture)
            assert all(np.array_equal(a, b) for a, b in zip(reference, levels, strict=True))
        assert len(read_entry(mips)) == 6  # rewritten: 6 levels
    finally:
        gl.glDeleteTextures(len(textures), (gl.GLuint * len(textures))(*textures))
