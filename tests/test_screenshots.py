"""Screenshots never collide, never overwrite, never leave half-written files."""

from __future__ import annotations

import numpy as np
from PIL import Image

from game.screenshots import encode, save_screenshot, screenshot_stem, write_new


def test_hundred_in_one_second_are_distinct(tmp_path):
    pixels = np.zeros((8, 8, 4), np.uint8)
    paths = {save_screenshot(pixels, tmp_path) for _ in range(100)}
    assert len(paths) == 100
    assert len(list(tmp_path.glob("*.jpg"))) == 100
    assert not list(tmp_path.glob(".*"))  # no temporary files left


def test_same_stem_never_overwrites(tmp_path):
    first = write_new(tmp_path, "shot", ".jpg", b"one")
    second = write_new(tmp_path, "shot", ".jpg", b"two")
    assert first.read_bytes() == b"one" and second.read_bytes() == b"two"
    assert second.name == "shot-2.jpg"


def test_jpeg_drops_alpha_and_png_keeps_pixels(tmp_path):
    pixels = np.random.default_rng(0).integers(0, 255, (10, 12, 4), dtype=np.uint8)
    (tmp_path / "a.jpg").write_bytes(encode(pixels, ".jpg"))
    (tmp_path / "a.png").write_bytes(encode(pixels, ".png"))
    assert Image.open(tmp_path / "a.jpg").mode == "RGB"
    assert np.array_equal(np.asarray(Image.open(tmp_path / "a.png")), pixels[..., :3])


def test_stem_is_sortable_and_microsecond_precise():
    assert screenshot_stem(0.5) < screenshot_stem(0.500001)


def test_saved_files_get_the_usual_permissions(tmp_path):
    from engine.core.yamlio import atomic_write_bytes, default_file_mode

    shot = write_new(tmp_path, "shot", ".jpg", b"x")
    atomic_write_bytes(tmp_path / "saved.yaml", b"a: 1\n")
    for path in (shot, tmp_path / "saved.yaml"):
        assert path.stat().st_mode & 0o777 == default_file_mode()
