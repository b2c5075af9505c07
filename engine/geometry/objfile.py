"""A small OBJ + MTL reader that keeps what trimesh drops: object names and the file's own vertex order.

Positions are kept exactly as the file's ``v`` lines (so data indexed by them, like expression deltas, still
applies); texture seams become several render vertices sharing one position index.
"""

from __future__ import annotations

import hashlib
import math
import warnings as pywarnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from engine.core.cache import cached, key_of, source_digest
from engine.core.errors import SceneError


@dataclass
class Material:
    name: str
    diffuse: tuple[float, float, float] = (0.8, 0.8, 0.8)
    specular: tuple[float, float, float] = (0.1, 0.1, 0.1)
    shininess: float = 20.0
    opacity: float = 1.0
    diffuse_map: Path | None = None
    normal_map: Path | None = None
    line: int = 0
    occlusion: float | None = None  # a scene's fixed ambient occlusion for it (None: baked where it is skin)
    double_sided: bool = False  # a scene's: its faces are drawn from both sides


@dataclass
class ObjPart:
    """The faces of one object (``o``; else ``g``; else the material name when the file names neither)."""

    name: str
    line: int
    corners_v: list[int] = field(default_factory=list)  # position index per triangle corner
    corners_vt: list[int] = field(default_factory=list)  # texture index per corner, -1 when absent
    materials: list[str] = field(default_factory=list)  # material per triangle


@dataclass
class ObjData:
    path: Path
    positions: np.ndarray  # (V, 3) float64, the file's v lines in order
    uvs: np.ndarray  # (T, 2) float64
    parts: dict[str, ObjPart]
    materials: dict[str, Material]
    warnings: list[str]


MAX_COORDINATE = 1e9


def merge_obj(base: ObjData, extra: ObjData) -> ObjData:
    """``base`` with ``extra``'s objects and materials added (its indices moved past base's); a name both use is
    an error naming the two files."""
    same = [name for name in extra.parts if name in base.parts]
    if same:
        raise SceneError(f"object '{same[0]}' is in both {base.path.name} and {extra.path.name}; rename one "
                         "(objects are named by the OBJ's o/g lines)", extra.path, extra.parts[same[0]].line)
    clash = [m for m, mat in extra.materials.items() if m in base.materials and base.materials[m] != mat]
    if clash:
        raise SceneError(f"material '{clash[0]}' of {extra.path.name} differs from the one of that name in "
                         f"{base.path.name}; rename one", extra.path, extra.materials[clash[0]].line)
    nv, nt = len(base.positions), len(base.uvs)
    parts = dict(base.parts)
    for name, part in extra.parts.items():
        parts[name] = ObjPart(name, part.line, [v + nv for v in part.corners_v],
                              [t + nt if t >= 0 else t for t in part.corners_vt], list(part.materials))
    return ObjData(base.path, np.concatenate([base.positions, extra.positions]),
                   np.concatenate([base.uvs.reshape(-1, 2), extra.uvs.reshape(-1, 2)]), parts,
                   {**base.materials, **extra.materials}, [*base.warnings, *extra.warnings])


def _floats(path: Path, line_no: int, values: list[str], count: int, what: str) -> list[float]:
    if len(values) < count:
        raise SceneError(f"'{what}' needs {count} numbers, got {len(values)}", path, line_no)
    try:
        out = [float(v) for v in values[:count]]
    except ValueError:
        raise SceneError(f"'{what}' has a value that is not a number: {' '.join(values)}", path, line_no) from None
    if not all(math.isfinite(v) for v in out):
        raise SceneError(f"'{what}' has a NaN or infinite coordinate: {' '.join(values)}", path, line_no)
    if not all(abs(v) <= MAX_COORDINATE for v in out):
        # float32 on the GPU, and squared lengths in normals and selection, overflow long before float64 does
        raise SceneError(f"'{what}' has a value beyond ±{MAX_COORDINATE:g}: {' '.join(values)} "
                         "(check the file's units)", path, line_no)
    return out


def read_obj(path: Path, cache: Path | None = None) -> ObjData:
    """The OBJ and its MTL files. With a ``cache`` folder (engine.core.cache; a scene's), a well-formed file's
    geometry is kept there under the digest of its bytes and of this parser: a scene opened again skips the
    parse (issue 16: ~0.16 s of every `mimika render`). The MTL files are always read again."""
    path = Path(path)
    try:
        if cache is not None and _parser_digest() is not None:
            raw = path.read_bytes()
            key = key_of(b"obj-1", _parser_digest(), hashlib.sha256(raw).digest())
            try:
                return _from_arrays(path, cached(cache, key, lambda: _to_arrays(path, _text(raw))))
            except _Irregular:
                pass  # the line reader below reports or parses it, uncached
        text = path.read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        raise SceneError("OBJ file not found", path) from None
    except OSError as exc:
        raise SceneError(f"cannot read OBJ file: {exc.strerror}", path) from None
    fast = _read_obj_blocks(path, text)
    if fast is not None:
        return fast
    return _read_obj_lines(path, text)


def _parser_digest() -> str | None:
    """This parser's source: part of every cached parse's key (None, and no cache, where it cannot be read)."""
    return source_digest(__file__)


def _text(raw: bytes) -> str:
    """The text read_text gives: UTF-8 with replacement, universal newlines (\r\n and \r become \n)."""
    return raw.decode("utf-8", errors="replace").replace("\r\n", "\n").replace("\r", "\n")


class _Irregular(Exception):
    """The block reader declined the file: the line reader handles it (and nothing is cached)."""


def _to_arrays(path: Path, text: str) -> dict[str, np.ndarray]:
    pieces = _blocks(path, text)
    if pieces is None:
        raise _Irregular
    positions, uvs, parts, mtllibs, degenerate = pieces
    names = sorted({m for p in parts.values() for m in p.materials})
    number = {m: i for i, m in enumerate(names)}
    return {"positions": positions, "uvs": uvs, "part_names": np.array(list(parts), dtype=str),
            "part_lines": np.array([p.line for p in parts.values()], np.int64),
            "part_triangles": np.array([len(p.materials) for p in parts.values()], np.int64),
            "corners_v": np.array([v for p in parts.values() for v in p.corners_v], np.int64),
            "corners_vt": np.array([t for p in parts.values() for t in p.corners_vt], np.int64),
            "material_names": np.array(names, dtype=str),
            "materials": np.array([number[m] for p in parts.values() for m in p.materials], np.int64),
            "mtllib_names": np.array([lib for lib, _ in mtllibs], dtype=str),
            "mtllib_lines": np.array([line for _, line in mtllibs], np.int64), "degenerate": np.asarray(degenerate)}


def _from_arrays(path: Path, a: dict[str, np.ndarray]) -> ObjData:
    parts: dict[str, ObjPart] = {}
    names = a["material_names"].tolist()
    corners_v, corners_vt, materials = a["corners_v"].tolist(), a["corners_vt"].tolist(), a["materials"].tolist()
    at = 0
    for name, line, count in zip(a["part_names"].tolist(), a["part_lines"].tolist(), a["part_triangles"].tolist(),
                                 strict=True):
        parts[name] = ObjPart(name, line, corners_v[3 * at:3 * (at + count)], corners_vt[3 * at:3 * (at + count)],
                              [names[m] for m in materials[at:at + count]])
        at += count
    mtllibs = list(zip(a["mtllib_names"].tolist(), a["mtllib_lines"].tolist(), strict=True))
    return _finish(path, a["positions"], a["uvs"], parts, mtllibs, [], int(a["degenerate"]))


def _finish(path: Path, positions: np.ndarray, uvs: np.ndarray, parts: dict[str, ObjPart],
            mtllibs: list[tuple[str, int]], warnings: list[str], degenerate: int) -> ObjData:
    if degenerate:
        warnings.append(f"{path}: skipped {degenerate} degenerate triangle(s) that repeat a vertex")
    if not len(positions) or not any(p.materials for p in parts.values()):
        raise SceneError("OBJ file has no faces (expected 'v' and 'f' lines)", path)
    materials: dict[str, Material] = {}
    for lib, line_no in mtllibs:
        materials.update(read_mtl(path.parent / lib, path, line_no, warnings))
    return ObjData(path=path, positions=positions, uvs=uvs.reshape(-1, 2), parts=parts, materials=materials,
                   warnings=warnings)


_OTHER_LINE_BREAKS = "\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"
_SPACE = np.zeros(256, bool)
_SPACE[[9, 10, 13, 32]] = True


def _tokens(block: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where each whitespace-separated token of a byte block starts, and the block's line of each token."""
    space = _SPACE[block]
    starts = np.flatnonzero(~space & np.concatenate(([True], space[:-1])))
    return starts, np.searchsorted(np.flatnonzero(block == 10), starts)


def _parse(text: bytes, dtype: type) -> np.ndarray | None:
    """Whitespace-separated numbers; None at a token that is not one (numpy warns or raises there)."""
    with pywarnings.catch_warnings():
        pywarnings.simplefilter("error")
        try:
            return np.fromstring(text, dtype=dtype, sep=" ")
        except (ValueError, DeprecationWarning):
            return None


def _numbers(block: np.ndarray, lines: int, width: int) -> np.ndarray | None:
    """A (lines, width) table from a block of lines that all hold the same count >= width of numbers (more: w,
    vertex colours, ignored); None when a line differs or a token is not a number."""
    if lines == 0:
        return np.zeros((0, width))
    _, line_of = _tokens(block)
    counts = np.bincount(line_of, minlength=lines)
    if counts.min() != counts.max() or counts[0] < width:
        return None
    values = _parse(block.tobytes(), np.float64)
    if values is None:
        return None
    if len(values) != counts.sum():
        return None
    return np.ascontiguousarray(values.reshape(lines, int(counts[0]))[:, :width])


def _read_obj_blocks(path: Path, text: str) -> ObjData | None:
    """The line reader's result for well-formed files, each kind of line (v, vt, f) parsed as one numpy block:
    no Python per line. None when anything is unusual; the line reader then says what and where."""
    pieces = _blocks(path, text)
    if pieces is None:
        return None
    positions, uvs, parts, mtllibs, degenerate = pieces
    return _finish(path, positions, uvs, parts, mtllibs, [], degenerate)


def _blocks(path: Path, text: str) -> tuple[np.ndarray, np.ndarray, dict[str, ObjPart], list[tuple[str, int]],
                                            int] | None:
    """What _read_obj_blocks gives _finish (positions, uvs, parts, mtllibs, degenerate count), or None."""
    if text.count("\r") != text.count("\r\n") or any(c in text for c in _OTHER_LINE_BREAKS):
        return None  # line breaks str.splitlines knows but a newline scan does not: keep the line numbers right
    data = np.frombuffer(text.encode("utf-8") + b"\n\0\0\0", np.uint8)
    ends = np.flatnonzero(data == 10)
    starts = np.concatenate(([0], ends[:-1] + 1))
    c0, c1, c2 = data[starts], data[starts + 1], data[starts + 2]
    if np.any(_SPACE[c0] & (c0 != 10) & (c0 != 13)) or b"\\\n" in data.tobytes():
        return None  # indented lines, continuations: the line reader
    is_v = (c0 == ord("v")) & (c1 == 32)
    is_vt = (c0 == ord("v")) & (c1 == ord("t")) & (c2 == 32)
    is_f = (c0 == ord("f")) & (c1 == 32)
    vn_vp = (c0 == ord("v")) & ((c1 == ord("n")) | (c1 == ord("p"))) & _SPACE[c2]
    if np.any(((c0 == ord("v")) & ~is_v & ~is_vt & ~vn_vp) | ((c0 == ord("f")) & ~is_f)):
        return None  # 'v' or 'f' without numbers, a tab after the tag: the line reader explains or parses them
    lengths = ends - starts + 1
    blanked = data.copy()
    blanked[starts[is_v | is_vt | is_f]] = 32  # the tags become spaces, so a block is numbers only
    blanked[starts[is_vt] + 1] = 32

    def block(mask: np.ndarray) -> np.ndarray:
        return blanked[:len(data) - 3][np.repeat(mask, lengths)[:len(data) - 3]]

    positions = _numbers(block(is_v), int(is_v.sum()), 3)
    uvs = _numbers(block(is_vt), int(is_vt.sum()), 2) if is_vt.any() else np.zeros((0, 2))
    if positions is None or uvs is None:
        return None
    if not np.all(np.isfinite(positions)) or np.abs(positions).max(initial=0.0) > MAX_COORDINATE:
        return None
    if not np.all(np.isfinite(uvs)) or np.abs(uvs).max(initial=0.0) > MAX_COORDINATE:
        return None
    f_lines = np.flatnonzero(is_f)
    corners = _face_corners(block(is_f), len(f_lines), len(positions), len(uvs))
    if corners is None:
        return None
    vi, ti, per_face = corners
    # which o/g/usemtl applies to each face: the last one before it in the file
    named_by_o = "\no " in "\n" + text
    named_by_g = not named_by_o and "\ng " in "\n" + text
    candidates = np.flatnonzero(np.isin(c0, np.frombuffer(b"ogum", np.uint8)))
    raw = data.tobytes()
    current_name: str | None = None
    material = ""
    mtllibs: list[tuple[str, int]] = []

    def key() -> tuple[str, str]:
        name = current_name or (material if not (named_by_o or named_by_g) and material else "default")
        return name, material

    key_ids: dict[tuple[str, str], int] = {key(): 0}
    state_lines, state_keys = [-1], [0]
    for line in candidates.tolist():
        tag, _, rest = raw[starts[line]:ends[line]].decode("utf-8", errors="replace").strip().partition(" ")
        rest = rest.strip()
        if tag == "o" and named_by_o or tag == "g" and named_by_g:
            current_name = rest or "default"
        elif tag == "usemtl":
            material = rest
        elif tag == "mtllib":
            mtllibs.append((rest, line + 1))
            continue
        else:
            continue
        state_lines.append(line)
        state_keys.append(key_ids.setdefault(key(), len(key_ids)))
    face_key = np.asarray(state_keys)[np.searchsorted(np.asarray(state_lines), f_lines, side="right") - 1]
    # fan triangulation of every face at once
    first = np.concatenate(([0], np.cumsum(per_face)[:-1]))
    fan = per_face - 2
    tri_face = np.repeat(np.arange(len(per_face)), fan)
    k = np.arange(len(tri_face)) - np.repeat(np.cumsum(fan) - fan, fan) + 1
    base = first[tri_face]
    corner = np.stack([base, base + k, base + k + 1], axis=1)
    tv, tt = vi[corner], ti[corner]
    good = (tv[:, 0] != tv[:, 1]) & (tv[:, 1] != tv[:, 2]) & (tv[:, 0] != tv[:, 2])
    tri_key = face_key[tri_face]
    parts: dict[str, ObjPart] = {}
    names = {kk: kid for kk, kid in key_ids.items()}
    materials_of = np.array([mat for (_, mat) in names], dtype=object)
    part_of_key = np.array([name for (name, _) in names], dtype=object)
    used = np.unique(face_key)
    first_face = {int(kid): int(np.argmax(face_key == kid)) for kid in used}
    for kid in sorted(first_face, key=first_face.get):  # parts in the order of their first face
        name = part_of_key[kid]
        if name not in parts:
            parts[name] = ObjPart(name, int(f_lines[first_face[kid]]) + 1)
    tri_part = np.array([list(parts).index(n) if n in parts else -1 for n in part_of_key], np.int64)[tri_key]
    for index, part in enumerate(parts.values()):
        sel = np.flatnonzero(good & (tri_part == index))  # file order, as the line reader appends them
        part.corners_v = tv[sel].ravel().tolist()
        part.corners_vt = tt[sel].ravel().tolist()
        part.materials = materials_of[tri_key[sel]].tolist()
    return positions, uvs, parts, mtllibs, int(len(good) - good.sum())


def _face_corners(block: np.ndarray, faces: int, n_v: int,
                  n_vt: int) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Position and texture index (0-based, -1 without) per face corner, and the corners per face; None for
    anything the line reader must explain (mixed forms, out-of-range or malformed indices)."""
    if faces == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int64)
    token_at, line_of = _tokens(block)
    per_face = np.bincount(line_of, minlength=faces)
    slashes = np.flatnonzero(block == 47)
    per_token = np.bincount(np.searchsorted(token_at, slashes, side="right") - 1, minlength=len(token_at))
    if per_face.min() < 3 or per_token.min() != per_token.max() or per_token[0] > 2:
        return None  # mixed forms (v and v/vt in one file), too few corners
    fields = int(per_token[0]) + 1
    if fields == 3 and b"//" in block.tobytes():  # v//vn: no texture index, 0 for the reader below
        text = block.tobytes().replace(b"//", b"/0/").replace(b"/", b" ")
    else:
        spaced = block.copy()
        spaced[slashes] = 32
        text = spaced.tobytes()
    values = _parse(text, np.int64)  # integers: 5x faster than parsing them as floats
    if values is None or len(values) != len(token_at) * fields:
        return None
    table = values.astype(np.int64).reshape(len(token_at), fields)
    v = table[:, 0]
    vi = np.where(v > 0, v - 1, n_v + v)
    if np.any(v == 0) or vi.min() < 0 or vi.max() >= n_v:
        return None
    ti = np.full(len(vi), -1, np.int64)
    if fields >= 2:
        t = table[:, 1]
        ti = np.where(t > 0, t - 1, np.where(t < 0, n_vt + t, -1))
        if np.any((t != 0) & ((ti < 0) | (ti >= n_vt))):
            return None
    return vi, ti, per_face


def _read_obj_lines(path: Path, text: str) -> ObjData:
    """The line-by-line reader: any file, exact errors with file:line."""
    positions: list[list[float]] = []
    uvs: list[list[float]] = []
    parts: dict[str, ObjPart] = {}
    warnings: list[str] = []
    mtllibs: list[tuple[str, int]] = []
    named_by_o = "\no " in "\n" + text
    named_by_g = not named_by_o and "\ng " in "\n" + text
    current_name: str | None = None
    material = ""
    degenerate = 0

    def part_for(line_no: int) -> ObjPart:
        name = current_name or (material if not (named_by_o or named_by_g) and material else "default")
        if name not in parts:
            parts[name] = ObjPart(name, line_no)
        return parts[name]

    pending: list[tuple[ObjPart, str, int, list[str]]] = []  # resolved once all v/vt are known (negative indices)
    for line_no, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line[0] == "#":
            continue
        tag, _, rest = line.partition(" ")
        values = rest.split()
        if tag == "v":
            positions.append(_floats(path, line_no, values, 3, "v"))
        elif tag == "vt":
            uv = _floats(path, line_no, values, min(len(values), 2) or 1, "vt")  # v is optional (0)
            uvs.append([uv[0], uv[1] if len(uv) > 1 else 0.0])
        elif tag == "f":
            if len(values) < 3:
                raise SceneError(f"a face needs at least 3 vertices, got {len(values)}", path, line_no)
            pending.append((part_for(line_no), material, line_no, values))
        elif tag == "o" and named_by_o or tag == "g" and named_by_g:
            current_name = rest.strip() or "default"
        elif tag == "usemtl":
            material = rest.strip()
        elif tag == "mtllib":
            mtllibs.append((rest.strip(), line_no))

    n_v, n_vt = len(positions), len(uvs)
    for part, mat, line_no, values in pending:
        corners: list[tuple[int, int]] = []
        for token in values:
            fields = token.split("/")
            try:
                vi = int(fields[0])
                ti = int(fields[1]) if len(fields) > 1 and fields[1] else 0
            except ValueError:
                message = f"face vertex '{token}' is not of the form v, v/vt or v/vt/vn"
                raise SceneError(message, path, line_no) from None
            vi = vi - 1 if vi > 0 else n_v + vi
            if not 0 <= vi < n_v:
                raise SceneError(
                    f"face refers to vertex {fields[0]}, but the file has {n_v} vertices", path, line_no
                )
            if ti:
                ti = ti - 1 if ti > 0 else n_vt + ti
                if not 0 <= ti < n_vt:
                    raise SceneError(
                        f"face refers to texture coordinate {fields[1]}, but the file has {n_vt}", path, line_no
                    )
            else:
                ti = -1
            corners.append((vi, ti))
        for k in range(1, len(corners) - 1):  # fan triangulation
            tri = (corners[0], corners[k], corners[k + 1])
            if len({c[0] for c in tri}) < 3:
                degenerate += 1
                continue
            for vi, ti in tri:
                part.corners_v.append(vi)
                part.corners_vt.append(ti)
            part.materials.append(mat)
    return _finish(path, np.asarray(positions, dtype=np.float64).reshape(-1, 3), np.asarray(uvs, dtype=np.float64),
                   parts, mtllibs, warnings, degenerate)


def read_mtl(path: Path, obj_path: Path, obj_line: int, warnings: list[str]) -> dict[str, Material]:
    """Materials of one mtllib. A missing library or texture is a warning: the face still renders, flat."""
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        warnings.append(f"{obj_path}:{obj_line}: material library '{path.name}' not found; using flat colours")
        return {}
    out: dict[str, Material] = {}
    current: Material | None = None
    for line_no, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line[0] == "#":
            continue
        tag, _, rest = line.partition(" ")
        values = rest.split()
        if tag == "newmtl":
            current = out[rest.strip()] = Material(rest.strip(), line=line_no)
            continue
        if current is None:
            continue
        if tag == "Kd":
            current.diffuse = tuple(_floats(path, line_no, values, 3, "Kd"))  # type: ignore[assignment]
        elif tag == "Ks":
            current.specular = tuple(_floats(path, line_no, values, 3, "Ks"))  # type: ignore[assignment]
        elif tag == "Ns":
            current.shininess = _floats(path, line_no, values, 1, "Ns")[0]
        elif tag == "d":
            current.opacity = _floats(path, line_no, values, 1, "d")[0]
        elif tag in ("map_Kd", "map_Bump", "bump", "norm"):
            if not values:
                continue
            texture = path.parent / values[-1]  # options such as -bm 1.0 come before the file name
            if not texture.is_file():
                warnings.append(f"{path}:{line_no}: texture '{values[-1]}' not found; using a flat material")
            elif tag == "map_Kd":
                current.diffuse_map = texture
            elif current.normal_map is None:
                current.normal_map = texture
    return out
