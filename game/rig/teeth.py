"""Teeth, gums and a tongue for a head that has none: the generated head's (``game.head.parts.dental``), placed by the
head's own mouth landmarks and kept behind its lips, written as an OBJ beside the scene, which draws it through
``mesh.extra``. ``lips_part`` turns the lower row, its gum and the tongue with the jaw (its ``rigid`` objects); the
upper row and gum stay with the skull."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy import ndimage

from engine.core.yamlio import atomic_write_bytes
from game.head.parts import dental
from game.head.texture import GUMS, TEETH, TONGUE, texel
from game.rig.heightmap import HeightMap

OBJECTS = ("mimika_teeth", "mimika_gums", "mimika_tongue")  # named so data/dataset.yaml's classes tell them apart
# the generated head's colours where its teeth, gums and tongue sample data/head/mouth_diffuse.png, and its dull
# sheen (a brighter highlight made the rows look like metal in the mouth's shadow)
MATERIALS = {name: texel(colour) for name, colour in zip(OBJECTS, (TEETH, GUMS, TONGUE), strict=True)}
PIECES = (OBJECTS[0], OBJECTS[0], OBJECTS[2], OBJECTS[1], OBJECTS[1])  # game.head.parts.dental's, in its order
DEPTH = 1.25  # template cm from the lip line to the teeth's front, as on the generated head
CLEARANCE = 0.3  # template cm the teeth keep behind the skin's frontmost surface (the lips, the chin's fold)
MAX_SHIFT = 1.5  # template cm: a head that needs the teeth pushed further back has no room for them
# template cm: gaps in the front view narrower than this (lips that part a little at rest, a groove between them)
# are closed before the teeth are kept behind it, so they may show in the slit; a mouth open wider at rest shows
# them inside it. Without it, Lee Perry-Smith's slightly parted lips (the front view 5-8 cm deep in the slit)
# pushed the teeth 5.4 cm back and none were added
SLIT = 1.0
# template cm from the lip line down to the lower row's edge: behind the lower lip, as a person's lower incisors
# are while the upper ones show (the generated head's 0.08 put both edges on the line, and an opened jaw bared a
# grey band of lower teeth across the bottom of the mouth: Lee Perry-Smith's surprise read 0.39, now 0.50; 0.64
# toothless, where its anger read 0.42 and reads 0.56 with them)
LOWER_TOP = 0.35


@dataclass
class Mouth:
    """Teeth rows, gums and tongue in the OBJ's coordinates: (positions, faces, object and material name) per piece."""

    pieces: list[tuple[np.ndarray, np.ndarray, str]]
    shift: float  # template cm the pieces were pushed back to clear the skin


def place(marks: dict[str, Any], frame: np.ndarray, scale: float, view: HeightMap, origin: np.ndarray) -> Mouth | None:
    """The teeth, gums and tongue for a head whose landmarks are ``marks`` (OBJ coordinates); ``view`` is its front
    height map in template cm about ``origin`` (frame coordinates, as ``locate.front_view`` makes it). None
    where they would have to sit more than ``MAX_SHIFT`` behind the lip line to clear the skin."""

    def at(name: str) -> np.ndarray:  # template cm about the origin, scene frame
        return (np.asarray(marks[name], dtype=np.float64) @ frame.T - origin) / scale

    centre = at("mouth_center")
    half = 0.5 * abs(float(at("lip_corner_L")[0] - at("lip_corner_R")[0]))
    local = dental(np.array([0.0, centre[1], centre[2]]), half, 1.0, float(centre[2]) - DEPTH, LOWER_TOP)
    local = [(p + np.array([centre[0], 0.0, 0.0]), f) for p, f in local]
    points = np.vstack([p for p, _ in local])
    size = max(3, int(round(SLIT / view.step)) | 1)
    depth = np.where(np.isfinite(view.depth), view.depth, np.nanmin(view.depth, initial=0.0) - 100.0)
    closed = ndimage.grey_closing(depth, size=(size, size))  # fills pits narrower than SLIT: the front stays
    skin = view.sample(points[:, :2], np.where(np.isfinite(view.depth), closed, np.nan))
    over = points[:, 2] - (skin - CLEARANCE)  # NaN where no skin is in front of them
    shift = float(np.max(over[np.isfinite(over)], initial=0.0))
    if shift > MAX_SHIFT:
        return None
    pieces = []
    for (p, f), material in zip(local, PIECES, strict=True):
        moved = p - np.array([0.0, 0.0, shift])
        pieces.append(((moved * scale + origin) @ frame, f, material))  # frame rows are orthonormal
    return Mouth(pieces, shift)


def write(mouth: Mouth, obj_path: Path, source: str) -> list[Path]:
    """``obj_path`` and its MTL beside it (atomically); returns both."""
    mtl_path = obj_path.with_suffix(".mtl")
    mtl = [f"# Materials of {obj_path.name}, written by `mimika rig`"]
    for name, colour in MATERIALS.items():
        mtl += [f"newmtl {name}", "Kd " + " ".join(f"{c:.3f}" for c in colour), "Ks 0.05 0.05 0.05", "Ns 10"]
    lines = [f"# Teeth, gums and a tongue for {source}, written by `mimika rig` (docs/rigging.md): the head has none.",
             f"mtllib {mtl_path.name}"]
    base = 1
    for positions, faces, material in mouth.pieces:  # each piece's object and material share a name
        lines += [f"v {x:.6g} {y:.6g} {z:.6g}" for x, y, z in positions]
        lines += [f"o {material}", f"usemtl {material}"]
        lines += [f"f {a + base} {b + base} {c + base}" for a, b, c in faces]
        base += len(positions)
    atomic_write_bytes(mtl_path, ("\n".join(mtl) + "\n").encode("utf-8"))
    atomic_write_bytes(obj_path, ("\n".join(lines) + "\n").encode("utf-8"))
    return [obj_path, mtl_path]
