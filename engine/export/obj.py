"""A deformed face as OBJ + MTL + textures (copied beside it), for tools that read no morph targets.

Positions keep the source OBJ's ``v`` order (restricted to the drawn objects), so per-vertex data made for the
original still lines up; one ``o`` per drawn object, one ``usemtl`` per material, smooth normals as ``vn``.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from engine.core.yamlio import atomic_write_bytes
from engine.geometry.objfile import Material
from engine.scene.build import Scene


def _mtl_block(mat: Material, textures: dict[Path, str]) -> list[str]:
    lines = [f"newmtl {mat.name}", "Ka 0 0 0", "Kd {:.4f} {:.4f} {:.4f}".format(*mat.diffuse),
             "Ks {:.4f} {:.4f} {:.4f}".format(*mat.specular), f"Ns {mat.shininess:g}", f"d {mat.opacity:g}", "illum 2"]
    if mat.diffuse_map is not None and mat.diffuse_map in textures:
        lines.append(f"map_Kd {textures[mat.diffuse_map]}")
    if mat.normal_map is not None and mat.normal_map in textures:
        lines.append(f"norm {textures[mat.normal_map]}")
    return [*lines, ""]


def write_obj(scene: Scene, positions: np.ndarray, normals: np.ndarray, out: Path) -> list[Path]:
    """Write ``out`` (.obj), its .mtl and textures; ``positions``/``normals`` over welded positions (P, 3).

    Returns every file written. Each is written atomically, so an interrupted export leaves no half file.
    """
    mesh = scene.mesh
    out = Path(out)
    stem = out.stem
    drawn = np.unique(mesh.vertex_pos)
    remap = np.full(len(mesh.rest), -1, dtype=np.int64)
    remap[drawn] = np.arange(len(drawn))

    textures: dict[Path, str] = {}
    written: list[Path] = []
    for g in mesh.groups:
        for tex in (g.material.diffuse_map, g.material.normal_map):
            if tex is not None and tex.is_file() and tex not in textures:
                name = f"{stem}_{tex.name}"
                textures[tex] = name
                target = out.parent / name
                if tex.resolve() != target.resolve():
                    shutil.copyfile(tex, target)
                written.append(target)

    mtl_lines = [f"# {len(dict.fromkeys(g.material.name for g in mesh.groups))} materials written by mimika", ""]
    seen: set[str] = set()
    for g in mesh.groups:
        if g.material.name not in seen:
            seen.add(g.material.name)
            mtl_lines += _mtl_block(g.material, textures)
    mtl = out.with_suffix(".mtl")
    atomic_write_bytes(mtl, "\n".join(mtl_lines).encode("utf-8"))
    written.append(mtl)

    # Text is built with numpy formatting: a 30k-vertex head is written in well under a second.
    chunks = [f"# {scene.spec.path.name} deformed by mimika\nmtllib {mtl.name}\n"]
    chunks.append("".join(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in positions[drawn]))
    chunks.append("".join(f"vt {u:.6f} {v:.6f}\n" for u, v in mesh.vertex_uv))
    chunks.append("".join(f"vn {x:.5f} {y:.5f} {z:.5f}\n" for x, y, z in normals[drawn]))
    current_part = None
    for g in mesh.groups:
        if g.part != current_part:
            chunks.append(f"o {g.part}\n")
            current_part = g.part
        chunks.append(f"usemtl {g.material.name}\n")
        corners = mesh.indices[g.first:g.first + g.count].astype(np.int64).reshape(-1, 3)
        v = remap[mesh.vertex_pos[corners]] + 1
        t = corners + 1
        chunks.append("".join(f"f {a}/{d}/{a} {b}/{e}/{b} {c}/{f}/{c}\n"
                              for (a, b, c), (d, e, f) in zip(v.tolist(), t.tolist(), strict=True)))
    atomic_write_bytes(out, "".join(chunks).encode("utf-8"))
    written.insert(0, out)
    return written
