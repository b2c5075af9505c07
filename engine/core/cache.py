"""A cache of derived arrays beside the scene (decoded textures, spread bases), keyed by what they derive from.

An entry's name is the hash of its inputs, so a stale entry is never found; it stores a digest of its own arrays,
so a corrupt or truncated one is never used (the caller computes again and the entry is rewritten). A folder that
cannot be written just goes without a cache.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import io
import zipfile
from collections.abc import Callable
from pathlib import Path

import numpy as np

from engine.core.yamlio import atomic_write_bytes

CACHE_FOLDER = ".mimika-cache"


def cache_beside(path: Path | str) -> Path:
    """The cache folder for files beside ``path`` (a scene file)."""
    return Path(path).parent / CACHE_FOLDER


def key_of(*parts: bytes | str | float | np.ndarray) -> str:
    digest = hashlib.sha256()
    for part in parts:
        if isinstance(part, np.ndarray):
            digest.update(f"{part.dtype.str}{part.shape}".encode())
            digest.update(np.ascontiguousarray(part).tobytes())
        elif isinstance(part, bytes):
            digest.update(part)
        else:
            digest.update(repr(part).encode())
        digest.update(b"\0")
    return digest.hexdigest()[:40]


def file_digest(path: Path | str) -> str:
    """The sha256 of a file's bytes, hex (raises OSError where it cannot be read)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@functools.cache
def source_digest(path: str) -> str | None:
    """The digest of a module's source (``__file__``), part of the keys of what it derives: None where it cannot be
    read, and then its callers cache nothing, since a changed module could not be told from the old one."""
    try:
        return file_digest(path)
    except OSError:
        return None


def _digest(arrays: dict[str, np.ndarray]) -> np.ndarray:
    return np.frombuffer(bytes.fromhex(key_of(*[a for _, a in sorted(arrays.items())])), np.uint8)


def cached(folder: Path | None, key: str, compute: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """``compute()``'s arrays, from ``folder/key.npz`` when a sound entry is there, else computed and stored."""
    if folder is None:
        return compute()
    entry = folder / f"{key}.npz"
    try:
        with np.load(entry, allow_pickle=False) as stored:
            arrays = {name: stored[name] for name in stored.files if name != "__digest__"}
            digest = stored["__digest__"]
        if np.array_equal(digest, _digest(arrays)):
            return arrays
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        pass  # missing, truncated, not an npz: compute
    arrays = compute()
    buf = io.BytesIO()
    np.savez(buf, __digest__=_digest(arrays), **arrays)
    with contextlib.suppress(OSError):
        folder.mkdir(exist_ok=True)
        atomic_write_bytes(entry, buf.getvalue())
    return arrays
