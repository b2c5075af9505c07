"""A cache of derived arrays beside the scene (decoded textures, spread bases), keyed by what they derive from.

An entry's name is the hash of its inputs, so a stale entry is never found. It is one npz of two members, a table
and a blob holding every array, whose CRC-32 zipfile checks on reading, so a corrupt or truncated one is never
used (the caller computes again and the entry is rewritten). A folder that cannot be written just goes without a
cache.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import io
import json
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


_ALIGN = 64  # each array's bytes start on a multiple of this in the packed blob: every dtype's views stay aligned


def _pack(arrays: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The arrays as one byte blob and a JSON table of (name, dtype, shape, offset, size): numpy reads an npz
    member with a header parse and a zip seek each (≈ 0.1 ms), and a head's caches hold a few hundred arrays."""
    table, parts, offset = [], [], 0
    for name in sorted(arrays):
        a = np.asarray(arrays[name])
        raw = np.ascontiguousarray(a).reshape(-1).view(np.uint8)
        pad = -offset % _ALIGN
        if pad:
            parts.append(np.zeros(pad, np.uint8))
            offset += pad
        table.append([name, a.dtype.str, list(a.shape), offset, int(raw.size)])
        parts.append(raw)
        offset += raw.size
    blob = np.concatenate(parts) if parts else np.zeros(0, np.uint8)
    return {"__meta__": np.frombuffer(json.dumps(table).encode(), np.uint8), "__blob__": blob}


def _unpack(stored) -> dict[str, np.ndarray] | None:  # noqa: ANN001 - np.load's NpzFile
    """The arrays of a sound entry (packed, or one member per array with a digest, as written before), else
    None."""
    files = stored.files
    if "__meta__" in files:
        # no digest of its own: zipfile checks each member's CRC-32 as numpy reads all of it (a changed byte
        # raises BadZipFile) and a cut file has no central directory; a digest again cost ≈ 10 ms a head
        meta, blob = stored["__meta__"], stored["__blob__"]
        table = json.loads(meta.tobytes())
        if any(offset + size > len(blob) for _, _, _, offset, size in table):
            return None
        return {name: blob[offset:offset + size].view(np.dtype(dtype)).reshape(shape)
                for name, dtype, shape, offset, size in table}
    arrays = {name: stored[name] for name in files if name != "__digest__"}
    return arrays if np.array_equal(stored["__digest__"], _digest(arrays)) else None


def read_entry(entry: Path) -> dict[str, np.ndarray] | None:
    """The arrays of a cache entry file, or None where it is missing, truncated, corrupt or not an entry."""
    try:
        with np.load(entry, allow_pickle=False) as stored:
            return _unpack(stored)
    except (OSError, ValueError, KeyError, EOFError, TypeError, zipfile.BadZipFile):
        return None  # a table that does not fit its blob raises ValueError or TypeError too


def cached(folder: Path | None, key: str, compute: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """``compute()``'s arrays, from ``folder/key.npz`` when a sound entry is there, else computed and stored."""
    if folder is None:
        return compute()
    entry = folder / f"{key}.npz"
    found = read_entry(entry)
    if found is not None:
        return found
    arrays = compute()
    buf = io.BytesIO()
    np.savez(buf, **_pack(arrays))
    with contextlib.suppress(OSError):
        folder.mkdir(exist_ok=True)
        atomic_write_bytes(entry, buf.getvalue())
    return arrays
