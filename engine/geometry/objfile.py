"""A small OBJ + MTL reader that keeps what trimesh drops: object names and the file's own vertex order.

Positions are kept exactly as the file's ``v`` lines (so data indexed by them, like expression deltas, still
applies); texture seams become several render vertices sharing one position index.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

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


def read_obj(path: Path) -> ObjData:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        raise SceneError("OBJ file not found", path) from None
    except OSError as exc:
        raise SceneError(f"cannot read OBJ file: {exc.strerror}", path) from None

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
    if degenerate:
        warnings.append(f"{path}: skipped {degenerate} degenerate triangle(s) that repeat a vertex")
    if not positions or not any(p.materials for p in parts.values()):
        raise SceneError("OBJ file has no faces (expected 'v' and 'f' lines)", path)

    materials: dict[str, Material] = {}
    for lib, line_no in mtllibs:
        materials.update(read_mtl(path.parent / lib, path, line_no, warnings))
    return ObjData(
        path=path,
        positions=np.asarray(positions, dtype=np.float64),
        uvs=np.asarray(uvs, dtype=np.float64).reshape(-1, 2),
        parts=parts,
        materials=materials,
        warnings=warnings,
    )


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
