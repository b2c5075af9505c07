"""A fast PNG writer for dataset images and masks: 8-bit RGB, RGBA or grey, every row with the "Up" filter.

Pillow's PNG encoder picks a filter per row by trying all five (libpng's heuristic); at zlib level 1 that choice
is most of its time: ≈ 11 ms of CPU for a 512² RGB face, against ≈ 1.5 ms here for files within a few % of the
size (the Up filter — each byte minus the one above — is one numpy subtraction). The pixels are the same: any
PNG reader decodes exactly the array that was given (tests/test_dataset_png.py). The deflate stream comes from
Intel's ISA-L (the ``isal`` package) where it is installed: its level 1 is a standard zlib stream, ≈ 1.0 ms for a
512² face against zlib level 1's 4.7, and 2 % smaller (docs/benchmarks.md, Datasets sixth round); without it,
zlib. Both release the GIL, so the writer thread compresses while the render thread draws.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np

try:
    from isal import isal_zlib as _deflate  # levels 0-3; any zlib inflater reads its streams
except ImportError:  # pragma: no cover - a platform without its wheels
    _deflate = zlib

FAST_LEVEL = 1  # the same number means "fast" to both: ISA-L's 1 of 0-3, zlib's 1 of 1-9

SIGNATURE = b"\x89PNG\r\n\x1a\n"
COLOUR_TYPES = {1: 0, 3: 2, 4: 6}  # channels → PNG colour type: grey, RGB, RGBA
UP = 2  # PNG filter type: the byte minus the byte above (zero above the first row)


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def encode_png(pixels: np.ndarray) -> bytes:
    """PNG bytes of (H, W) or (H, W, C) uint8 pixels, C in 1, 3, 4, compressed for speed."""
    if pixels.dtype != np.uint8 or pixels.ndim not in (2, 3):
        raise ValueError(f"expected (H, W[, C]) uint8 pixels, got {pixels.dtype} {pixels.shape}")
    channels = 1 if pixels.ndim == 2 else pixels.shape[2]
    if channels not in COLOUR_TYPES:
        raise ValueError(f"expected 1, 3 or 4 channels, got {channels}")
    height, width = pixels.shape[:2]
    rows = np.ascontiguousarray(pixels).reshape(height, width * channels)
    filtered = np.empty((height, width * channels + 1), np.uint8)
    filtered[:, 0] = UP
    filtered[0, 1:] = rows[0]
    np.subtract(rows[1:], rows[:-1], out=filtered[1:, 1:])  # uint8 wraps modulo 256, as the filter is defined
    header = struct.pack(">IIBBBBB", width, height, 8, COLOUR_TYPES[channels], 0, 0, 0)
    return b"".join([SIGNATURE, _chunk(b"IHDR", header), _chunk(b"IDAT", _deflate.compress(filtered.data, FAST_LEVEL)),
                     _chunk(b"IEND", b"")])
