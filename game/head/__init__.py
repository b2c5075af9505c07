"""mimika's embedded default head: a parametric face generated from ~25 structure parameters.

generate(params) -> HeadAsset      build meshes, textures and landmarks in memory
write(asset, out_dir) -> paths     write head.obj/.mtl, textures, landmarks.yaml, params.yaml
load_params(path) -> HeadParams    read a YAML parameter file (ValueError names key and range)
main(argv) -> int                  `mimika head [--params FILE] [--out DIR] [--check]`
"""

from __future__ import annotations

import argparse
import io
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image

from game.head.landmarks import compute_landmarks, landmarks_yaml
from game.head.obj_writer import MTL_TEXT, ObjObject, obj_text
from game.head.params import SPECS, HeadParams, load_params, params_yaml
from game.head.parts import Part, ear, eyeball, mouth_interior
from game.head.shape import HeadField
from game.head.skin import Detail, Skin, build_skin, vertex_normals
from game.head.texture import SKIN_SIZE, ear_textures, eye_texture, mouth_texture, skin_textures
from game.head.uv import dir_to_uv, seam_corners

__all__ = [
    "HeadAsset",
    "HeadParams",
    "SPECS",
    "Detail",
    "generate",
    "generate_geometry",
    "write",
    "load_params",
    "main",
    "DEFAULT_OUT",
]

DEFAULT_OUT = Path(__file__).resolve().parents[2] / "data" / "head"


@dataclass
class HeadAsset:
    params: HeadParams
    skin: Skin
    field: HeadField
    objects: list[ObjObject]  # skin, eye_L, eye_R, mouth, ear_R, ear_L (OBJ order)
    landmarks: dict[str, list[float] | float]
    textures: dict[str, Image.Image]  # file name -> image

    def object(self, name: str) -> ObjObject:
        return next(o for o in self.objects if o.name == name)


def _skin_object(skin: Skin) -> ObjObject:
    uv = dir_to_uv(skin.directions)
    faces = skin.faces
    shift = seam_corners(uv[faces])
    corner_uv = faces.copy()
    shifted = shift > 0
    extra_vertices = np.unique(faces[shifted])
    extra_index = np.full(len(uv), -1)
    extra_index[extra_vertices] = len(uv) + np.arange(len(extra_vertices))
    corner_uv[shifted] = extra_index[faces[shifted]]
    all_uv = np.vstack([uv, uv[extra_vertices] + [1.0, 0.0]])
    return ObjObject(
        "skin", "skin", skin.positions, vertex_normals(skin.positions, faces), all_uv, faces, corner_uv
    )


def _part_object(part: Part, material: str) -> ObjObject:
    return ObjObject(part.name, material, part.positions, part.normals, part.uvs, part.faces, part.face_uvs)


def generate_geometry(
    params: HeadParams, detail: Detail | None = None
) -> tuple[Skin, HeadField, list[ObjObject]]:
    """Meshes only (no textures, no landmarks): what the parameter sweep test checks."""
    detail = detail or Detail()
    skin, fld = build_skin(params, detail)
    an = fld.a
    ex, ey, ez = an.eye
    eyes = [
        eyeball(np.array([sx * ex, ey, ez]), an.eye_radius, name)
        for name, sx in (("eye_L", 1.0), ("eye_R", -1.0))
    ]
    objects = [_skin_object(skin)] + [_part_object(e, "eye") for e in eyes]
    objects.append(_part_object(mouth_interior(an, skin), "mouth"))
    objects += [_part_object(ear(fld, side, detail), "ear") for side in (-1.0, 1.0)]
    return skin, fld, objects


def generate(params: HeadParams | None = None, skin_size: int = SKIN_SIZE, detail: Detail | None = None) -> HeadAsset:
    """``skin_size``: the skin textures' side in texels (datasets use 512: about a quarter of the 1024² cost);
    ``detail``: the mesh density (datasets' small images draw as well from fewer, larger triangles)."""
    params = params or HeadParams()
    skin, fld, objects = generate_geometry(params, detail)
    skin_obj = objects[0]
    diffuse, normal = skin_textures(fld, skin_obj.uvs[skin_obj.face_uvs], skin_obj.positions[skin_obj.faces],
                                    skin_size)
    ear_diffuse, ear_normal = ear_textures()
    textures = {
        "skin_diffuse.png": diffuse,
        "skin_normal.png": normal,
        "eye_diffuse.png": eye_texture(fld.a.eye_radius),
        "mouth_diffuse.png": mouth_texture(),
        "ear_diffuse.png": ear_diffuse,
        "ear_normal.png": ear_normal,
    }
    ears = {o.name: o.positions for o in objects if o.name.startswith("ear_")}
    return HeadAsset(params, skin, fld, objects, compute_landmarks(fld, skin, ears), textures)


def _png_bytes(img: Image.Image) -> bytes:
    buf = io.BytesIO()
    img.save(buf, format="PNG", optimize=False, compress_level=6)
    return buf.getvalue()


def file_contents(asset: HeadAsset) -> dict[str, bytes]:
    header = (
        "# mimika generated default head (`mimika head`): skin, eyes, mouth interior.\n"
        "# Units cm, +Y up, +Z front, +X the head's left. Parameters: params.yaml.\n"
    )
    files = {
        "head.obj": obj_text(asset.objects, "head.mtl", header).encode(),
        "head.mtl": MTL_TEXT.encode(),
        "landmarks.yaml": landmarks_yaml(asset.landmarks).encode(),
        "params.yaml": params_yaml(asset.params).encode(),
    }
    for name, img in asset.textures.items():
        files[name] = _png_bytes(img)
    return files


def write(asset: HeadAsset, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, data in file_contents(asset).items():
        path = out_dir / name
        tmp = path.with_suffix(path.suffix + ".tmp")
        tmp.write_bytes(data)
        tmp.replace(path)
        paths.append(path)
    return paths


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(
        prog="mimika head", description="Generate mimika's default head into a folder."
    )
    ap.add_argument(
        "--params", type=Path, help="YAML structure parameters (default: OUT/params.yaml if present)"
    )
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    ap.add_argument(
        "--check", action="store_true", help="exit 1 if the files in OUT differ from a fresh generation"
    )
    args = ap.parse_args(argv)
    try:
        src = args.params or (args.out / "params.yaml")
        params = load_params(src) if src.exists() else HeadParams()
    except (ValueError, OSError) as exc:
        print(f"mimika head: {exc}", file=sys.stderr)
        return 2
    asset = generate(params)
    if args.check:
        stale = [
            name
            for name, data in file_contents(asset).items()
            if not (args.out / name).exists() or (args.out / name).read_bytes() != data
        ]
        if stale:
            print(
                f"mimika head: out of date in {args.out}: {', '.join(stale)} (run `mimika head`)",
                file=sys.stderr,
            )
            return 1
        print(f"mimika head: {args.out} is up to date")
        return 0
    for path in write(asset, args.out):
        print(path)
    return 0
