"""Built deformer bases and the packed influence, kept in the scene's ``.mimika-cache`` (engine.core.cache).

Building every basis and packing them is a third of a warm ``mimika render`` (issue 16), and both are pure
functions of what is hashed here: the mesh arrays, each deformer's kind, parameters (landmarks resolved, files
by content) and the scene's landmarks, and the source code that builds them (``CODE`` below, plus the module of
any plugin kind in use). A parameter of a type this module does not know, or a kind whose source cannot be
read, is simply not cached. Hot reload and the selection system's rebuilds call ``build_deformer`` directly, so
an edit is never served from here; an edit read at the next start changes the key.
"""

from __future__ import annotations

import hashlib
import sys
from collections.abc import Callable
from dataclasses import fields
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from engine.core.cache import cache_beside, cached, file_digest, key_of
from engine.core.schema import FileRef, PointRef
from engine.deform.basis import Basis
from engine.deform.influence import Influence, Rotation, pack
from engine.deform.registry import BuildContext, DeformerType
from engine.scene.spec import DeformerSpec

ENGINE = Path(__file__).resolve().parents[1]
# Everything a kernel or pack runs: the deformer kinds and their helpers (zone, waters, spread, influence), the
# face kinds and the rotation rigs they share, the mesh helpers and the numeric/schema code they call, and
# build_deformer (which applies the spread). Broad on purpose: a needless rebuild is cheap, a stale hit is wrong.
CODE = ("deform/**/*.py", "face/**/*.py", "geometry/*.py", "core/numeric.py", "core/schema.py", "core/cache.py",
        "scene/build.py", "scene/basis_cache.py")
VERSION = b"basis-cache-1"


class _Uncacheable(Exception):
    """A value whose effect on the result this module cannot vouch for."""


@cache
def engine_digest() -> str | None:
    """A digest of the engine source that builds bases and packs them (read once per process); None where the
    source is not there to read (a frozen build): nothing is cached then, as a new version could not be told."""
    paths = sorted({p for pattern in CODE for p in ENGINE.glob(pattern)})
    if not any(p.name == "basis_cache.py" for p in paths):
        return None
    digest = hashlib.sha256(VERSION)
    try:
        for path in paths:
            digest.update(str(path.relative_to(ENGINE)).encode())
            digest.update(path.read_bytes())
    except OSError:
        return None
    return digest.hexdigest()


def kind_digest(kind: DeformerType) -> str | None:
    """The engine digest plus the source of a kind living outside the engine (a plugin); None when unreadable."""
    engine = engine_digest()
    if engine is None:
        return None
    parts = [engine]
    for function in (kind.build, kind.inside, kind.outline):
        if function is None:
            continue
        module = sys.modules.get(getattr(function, "__module__", "") or "")
        source = getattr(module, "__file__", None)
        if not source:
            return None
        path = Path(source).resolve()
        if path.is_relative_to(ENGINE):
            continue
        try:
            parts.append(file_digest(path))
        except OSError:
            return None
    return key_of(*parts)


def _canon(value: Any) -> Any:
    """A plain, deterministic stand-in for a parameter value (repr-stable); _Uncacheable for unknown types."""
    if value is None or isinstance(value, bool | int | str):
        return value
    if isinstance(value, float):
        return ("f", value.hex())  # exact, and -0.0 differs from 0.0
    if isinstance(value, np.ndarray):
        return ("a", key_of(value))
    if isinstance(value, np.generic):
        return _canon(value.item())
    if isinstance(value, list | tuple):
        return (type(value).__name__, tuple(_canon(v) for v in value))
    if isinstance(value, dict):
        return ("d", tuple((str(k), _canon(v)) for k, v in sorted(value.items(), key=lambda kv: str(kv[0]))
                           if not str(k).startswith("__")))  # __line__/__lines__: messages only
    if isinstance(value, PointRef):
        return ("p", _canon(value.xyz), value.landmark, _canon(value.offset))
    if isinstance(value, FileRef):  # by content: an edited weight file is a new key
        try:
            return ("file", file_digest(value.path))
        except OSError as exc:
            raise _Uncacheable from exc  # the kernel reports it
    raise _Uncacheable(type(value).__name__)


def context_digest(ctx: BuildContext) -> str:
    """Everything of the build context a kernel may read: every mesh array, the objects, landmarks."""
    mesh = ctx.mesh
    arrays = [getattr(mesh, f.name) for f in fields(mesh) if isinstance(getattr(mesh, f.name), np.ndarray)]
    parts = sorted(mesh.part_positions.items())
    zone_objects = sorted(ctx.zone_objects.items())
    return key_of(*arrays, float(mesh.size), repr([name for name, _ in parts]), *[a for _, a in parts],
                  repr(_canon(list(ctx.default_objects))), repr([name for name, _ in zone_objects]),
                  *[a for _, a in zone_objects], repr(_canon(ctx.landmarks)), *ctx.welded)


def deformer_key(spec: DeformerSpec, context: str) -> str | None:
    """The cache key of one deformer's basis, or None when it must not be cached."""
    code = kind_digest(spec.kind)
    if code is None:
        return None
    try:
        params = repr(_canon(spec.params))
    except _Uncacheable:
        return None
    return key_of(b"basis", code, context, spec.kind.name, spec.kind.section.name, ("f", float(spec.spread).hex()),
                  params)


def _basis_arrays(basis: Basis) -> dict[str, np.ndarray]:
    out = {"kind": np.asarray(basis.kind), "index": basis.index, "angle": np.asarray(basis.angle),
           "arc": np.asarray(basis.arc)}
    for name in ("delta", "weight", "pivot", "axis"):
        value = getattr(basis, name)
        if value is not None:
            out[name] = value
    return out


class _Unpackable(Exception):
    def __init__(self, bases: list[Basis]) -> None:
        super().__init__()
        self.bases = bases


def _packable(basis: Basis) -> bool:
    """Whether the basis has the dtypes and shapes Basis.linear/rotation give, which _join/_split keep exactly."""
    def ok(value: np.ndarray | None, dtype: type, shape: tuple[int, ...]) -> bool:
        return value is None or (isinstance(value, np.ndarray) and value.dtype == dtype and value.shape == shape)

    k = len(basis.index) if isinstance(basis.index, np.ndarray) else -1
    return (ok(basis.index, np.int64, (k,)) and ok(basis.delta, np.float64, (k, 3))
            and ok(basis.weight, np.float64, (k,)) and ok(basis.pivot, np.float64, (3,))
            and ok(basis.axis, np.float64, (3,))
            and isinstance(basis.kind, int) and isinstance(basis.angle, float) and isinstance(basis.arc, bool))


def _join(bases: list[Basis]) -> dict[str, np.ndarray]:
    """All bases of a scene as a few concatenated arrays: one npz of ~12 arrays loads in a fraction of the time
    of one entry (or one array) per deformer."""
    def present(name: str) -> np.ndarray:
        return np.array([getattr(b, name) is not None for b in bases])

    def rows(name: str, shape: tuple[int, ...]) -> np.ndarray:
        values = [getattr(b, name) for b in bases if getattr(b, name) is not None]
        return np.concatenate(values) if values else np.zeros((0, *shape))

    def vectors(name: str) -> np.ndarray:
        return np.array([getattr(b, name) if getattr(b, name) is not None else np.zeros(3) for b in bases],
                        dtype=np.float64).reshape(-1, 3)

    return {"kind": np.array([b.kind for b in bases], dtype=np.int64), "angle": np.array([b.angle for b in bases]),
            "arc": np.array([b.arc for b in bases], dtype=bool), "count": np.array([b.count for b in bases]),
            "index": np.concatenate([b.index for b in bases]) if bases else np.zeros(0, dtype=np.int64),
            "has_delta": present("delta"), "delta": rows("delta", (3,)), "has_weight": present("weight"),
            "weight": rows("weight", ()), "has_pivot": present("pivot"), "pivot": vectors("pivot"),
            "has_axis": present("axis"), "axis": vectors("axis")}


def _split(a: dict[str, np.ndarray]) -> list[Basis]:
    out, at, at_delta, at_weight = [], 0, 0, 0
    for m, count in enumerate(a["count"].tolist()):
        delta = weight = None
        if a["has_delta"][m]:
            delta, at_delta = a["delta"][at_delta:at_delta + count], at_delta + count
        if a["has_weight"][m]:
            weight, at_weight = a["weight"][at_weight:at_weight + count], at_weight + count
        out.append(Basis(int(a["kind"][m]), a["index"][at:at + count], delta, weight,
                         a["pivot"][m].copy() if a["has_pivot"][m] else None,
                         a["axis"][m].copy() if a["has_axis"][m] else None, float(a["angle"][m]), bool(a["arc"][m])))
        at += count
    return out


def build_all(specs: list[DeformerSpec], ctx: BuildContext,
              build: Callable[[list[DeformerSpec], BuildContext], list[Basis]]) -> list[Basis]:
    """``build(specs, ctx)`` (every deformer's basis, or an exception), from the cache beside the scene when one
    sound entry for exactly these inputs is there. A deformer that cannot be keyed builds them all uncached."""
    if not specs:
        return build(specs, ctx)
    context = context_digest(ctx)
    keys = [deformer_key(spec, context) for spec in specs]
    if any(key is None for key in keys):
        return build(specs, ctx)

    def compute() -> dict[str, np.ndarray]:
        bases = build(specs, ctx)
        if not all(_packable(b) for b in bases):
            raise _Unpackable(bases)
        return _join(bases)

    try:
        return _split(cached(cache_beside(ctx.file), key_of(b"bases", *keys), compute))
    except _Unpackable as exc:  # a plugin's own dtypes: used as built, not stored
        return exc.bases


def pack_cached(bases: list[Basis | None], rest: np.ndarray, triangles: np.ndarray,
                normal_sums: Callable[[], np.ndarray], folder: Path | None) -> Influence:
    """``pack(bases, rest, triangles, normal_sums())`` through the cache ``folder`` (None: no cache); the normal
    sums are computed only when the entry has to be made."""
    code = engine_digest()
    if folder is None or code is None:
        return pack(bases, rest, triangles, normal_sums())
    parts: list[Any] = [b"influence", code, rest, triangles, len(bases)]
    for basis in bases:
        if basis is None:
            parts.append(repr(None))
            continue
        arrays = sorted(_basis_arrays(basis).items())
        parts.append(repr([name for name, _ in arrays]))
        parts.extend(a for _, a in arrays)

    def compute() -> dict[str, np.ndarray]:
        influence = pack(bases, rest, triangles, normal_sums())
        out = {name: getattr(influence, name) for name in ("position", "deformer", "kind", "slot", "weight", "delta",
                                                            "dnormal", "span")}
        rot = influence.rotations
        out["rot_deformer"] = np.array([r.deformer for r in rot], dtype=np.int64)
        out["rot_pivot"] = np.array([r.pivot for r in rot], dtype=np.float64).reshape(-1, 3)
        out["rot_axis"] = np.array([r.axis for r in rot], dtype=np.float64).reshape(-1, 3)
        out["rot_angle"] = np.array([r.angle for r in rot], dtype=np.float64)
        out["deformers"] = np.asarray(influence.deformers)
        return out

    a = cached(folder, key_of(*parts), compute)
    rotations = [Rotation(int(m), p, x, float(t))
                 for m, p, x, t in zip(a["rot_deformer"], a["rot_pivot"], a["rot_axis"], a["rot_angle"], strict=True)]
    return Influence(a["position"], a["deformer"], a["kind"], a["slot"], a["weight"], a["delta"], a["dnormal"],
                     a["span"], rotations, int(a["deformers"]))

