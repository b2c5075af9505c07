"""A small generic binary glTF 2.0 (GLB) writer: one buffer, accessors (dense or sparse), images, JSON.

Nothing here knows about faces; engine/export/scene_gltf.py assembles a scene with it. Spec: Khronos glTF 2.0.
"""

from __future__ import annotations

import json
import struct
from typing import Any

import numpy as np

FLOAT, UNSIGNED_SHORT, UNSIGNED_INT = 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4", 16: "MAT4"}
GLB_MAGIC, GLB_VERSION, CHUNK_JSON, CHUNK_BIN = 0x46546C67, 2, 0x4E4F534A, 0x004E4942


def _pad(data: bytes, fill: bytes = b"\0", to: int = 4) -> bytes:
    return data + fill * (-len(data) % to)


class GltfWriter:
    """Collects JSON objects and binary data; ``glb()`` returns the finished file."""

    def __init__(self, generator: str = "mimika") -> None:
        self.doc: dict[str, Any] = {"asset": {"version": "2.0", "generator": generator}}
        self._bin = bytearray()

    def add(self, kind: str, obj: dict[str, Any]) -> int:
        """Append ``obj`` to the top-level array ``kind`` (nodes, meshes, …); return its index."""
        items = self.doc.setdefault(kind, [])
        items.append(obj)
        return len(items) - 1

    def buffer_view(self, data: bytes, target: int | None = None, stride: int | None = None) -> int:
        # 4-byte alignment is enough for every component type used here (floats, u16, u32).
        self._bin.extend(b"\0" * (-len(self._bin) % 4))
        view: dict[str, Any] = {"buffer": 0, "byteOffset": len(self._bin), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        if stride is not None:
            view["byteStride"] = stride
        self._bin.extend(data)
        return self.add("bufferViews", view)

    def accessor(self, values: np.ndarray, target: int | None = ARRAY_BUFFER, minmax: bool = False,
                 component: int = FLOAT) -> int:
        """A dense accessor over (count, n) or (count,) values."""
        array = np.ascontiguousarray(values, dtype=np.float32 if component == FLOAT else
                                     np.uint16 if component == UNSIGNED_SHORT else np.uint32)
        width = 1 if array.ndim == 1 else array.shape[1]
        acc: dict[str, Any] = {"bufferView": self.buffer_view(array.tobytes(), target), "componentType": component,
                               "count": int(array.shape[0]), "type": TYPES[width]}
        if minmax:
            self._minmax(acc, array.reshape(len(array), width))
        return self.add("accessors", acc)

    def delta_accessor(self, values: np.ndarray, minmax: bool = False) -> int:
        """A VEC3 float accessor for morph-target deltas: sparse (zeros + changed rows) when that is smaller.

        A sparse accessor with no bufferView starts from zeros, so an all-zero target costs one index and one
        value (sparse needs count ≥ 1).
        """
        array = np.ascontiguousarray(values, dtype=np.float32)
        count = len(array)
        rows = np.nonzero(np.any(array != 0.0, axis=1))[0]
        index_type, index_size = (UNSIGNED_SHORT, 2) if count <= 65535 else (UNSIGNED_INT, 4)
        dense_size = 12 * count
        sparse_size = max(len(rows), 1) * (12 + index_size)
        if sparse_size >= dense_size:
            return self.accessor(array, ARRAY_BUFFER, minmax)
        if len(rows) == 0:
            rows = np.zeros(1, dtype=np.int64)
        indices = rows.astype(np.uint16 if index_type == UNSIGNED_SHORT else np.uint32)
        acc: dict[str, Any] = {
            "componentType": FLOAT, "count": count, "type": "VEC3",
            "sparse": {
                "count": len(rows),
                "indices": {"bufferView": self.buffer_view(_pad(indices.tobytes())), "componentType": index_type},
                "values": {"bufferView": self.buffer_view(array[rows].tobytes())},
            },
        }
        if minmax:
            self._minmax(acc, array)
        return self.add("accessors", acc)

    @staticmethod
    def _minmax(acc: dict[str, Any], array: np.ndarray) -> None:
        if len(array):
            acc["min"] = [float(v) for v in array.min(axis=0)]
            acc["max"] = [float(v) for v in array.max(axis=0)]

    def image(self, data: bytes, mime: str, name: str) -> int:
        return self.add("images", {"bufferView": self.buffer_view(data), "mimeType": mime, "name": name})

    def glb(self) -> bytes:
        doc = dict(self.doc)
        if self._bin:
            doc["buffers"] = [{"byteLength": len(self._bin)}]
        text = _pad(json.dumps(doc, separators=(",", ":")).encode("utf-8"), b" ")
        binary = _pad(bytes(self._bin))
        chunks = struct.pack("<II", len(text), CHUNK_JSON) + text
        if binary:
            chunks += struct.pack("<II", len(binary), CHUNK_BIN) + binary
        return struct.pack("<III", GLB_MAGIC, GLB_VERSION, 12 + len(chunks)) + chunks
