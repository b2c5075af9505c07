"""Writing the head as OBJ + MTL text with fixed float precision (byte-identical for identical input)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

Array = np.ndarray


@dataclass
class ObjObject:
    name: str
    material: str
    positions: Array  # (n, 3): one `v` line each
    normals: Array  # (n, 3): one `vn` line each, indexed like positions
    uvs: Array  # (m, 2): `vt` lines
    faces: Array  # (f, 3) indices into positions/normals
    face_uvs: Array  # (f, 3) indices into uvs


def _rows(prefix: str, arr: Array, fmt: str) -> str:
    if len(arr) == 0:
        return ""
    line = prefix + " " + " ".join([fmt] * arr.shape[1]) + "\n"
    # replace "-0.00000" so tiny negative noise cannot change the bytes
    return "".join(line % tuple(r) for r in arr).replace("-0.00000", "0.00000")


def obj_text(objects: list[ObjObject], mtllib: str, header: str) -> str:
    parts = [header, f"mtllib {mtllib}\n"]
    v_off = vt_off = 0
    for ob in objects:
        parts.append(f"o {ob.name}\n")
        parts.append(_rows("v", np.round(ob.positions, 5), "%.5f"))
        parts.append(_rows("vt", np.round(ob.uvs, 5), "%.5f"))
        parts.append(_rows("vn", np.round(ob.normals, 5), "%.5f"))
        parts.append(f"usemtl {ob.material}\n")
        f = ob.faces + 1 + v_off
        t = ob.face_uvs + 1 + vt_off
        corners = np.stack([f, t, f], axis=-1).reshape(len(f), 9)
        parts.append("".join("f %d/%d/%d %d/%d/%d %d/%d/%d\n" % tuple(c) for c in corners))  # noqa: UP031
        v_off += len(ob.positions)
        vt_off += len(ob.uvs)
    return "".join(parts)


MTL_TEXT = """# Materials of mimika's generated default head
newmtl skin
Ka 0.0 0.0 0.0
Kd 1.0 1.0 1.0
Ks 0.12 0.12 0.12
Ns 24
map_Kd skin_diffuse.png
map_Bump skin_normal.png

newmtl eye
Ka 0.0 0.0 0.0
Kd 1.0 1.0 1.0
Ks 0.5 0.5 0.5
Ns 96
map_Kd eye_diffuse.png

newmtl mouth
Ka 0.0 0.0 0.0
Kd 1.0 1.0 1.0
Ks 0.05 0.05 0.05
Ns 10
map_Kd mouth_diffuse.png

newmtl ear
Ka 0.0 0.0 0.0
Kd 1.0 1.0 1.0
Ks 0.1 0.1 0.1
Ns 20
map_Kd ear_diffuse.png
map_Bump ear_normal.png
"""
