"""``python -m benchmarks.head_profile [--head DIR]``: the generated head's face depths and widths beside
ICT-FaceKit's neutral mesh (read from ../shared/data), the numbers behind docs/head.md's realism table.

Both heads are put at the midpoint of their eye centres and ICT is scaled to the generated pupil distance.
ICT's eye-centre landmark sits deeper than a real eyeball centre (its sclera front is 1.68 cm ahead of it, a
1.2 cm eyeball's cornea ~1.3 cm), so its depths are printed less ICT_EYE_OFFSET.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml

from engine.geometry.objfile import read_obj

ROOT = Path(__file__).resolve().parents[1]
ICT_OBJ = ROOT.parent / "shared" / "data" / "ict_facekit" / "generic_neutral_mesh.obj"
ICT_MARKS = ROOT / "tests" / "scenes" / "ict_landmarks.yaml"
ICT_EYE_OFFSET = 0.4
POINTS = ("nose_tip", "subnasale", "upper_lip_center", "lower_lip_center", "chin", "lip_corner_L", "glabella")


def _skin(obj: Path, parts: tuple[str, ...]) -> np.ndarray:
    data = read_obj(obj)
    corners = np.concatenate([np.array(data.parts[p].corners_v) for p in parts if p in data.parts])
    return data.positions[np.unique(corners)]


def _centred(points: np.ndarray, marks: dict) -> tuple[np.ndarray, dict, float]:
    left, right = np.array(marks["eye_L_center"]), np.array(marks["eye_R_center"])
    mid = (left + right) / 2.0
    moved = {k: np.array(v) - mid for k, v in marks.items() if isinstance(v, list)}
    return points - mid, moved, float(np.linalg.norm(left - right))


def _width(points: np.ndarray, y: float, z_cut: float) -> float:
    band = points[(np.abs(points[:, 1] - y) < 0.2) & (points[:, 2] > z_cut)]
    return float(2.0 * np.abs(band[:, 0]).max()) if len(band) else float("nan")


def _depth(points: np.ndarray, x: float, y: float) -> float:
    band = points[(np.abs(points[:, 0] - x) < 0.3) & (np.abs(points[:, 1] - y) < 0.2)]
    return float(band[:, 2].max()) if len(band) else float("nan")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.head_profile", description=__doc__.splitlines()[0])
    ap.add_argument("--head", type=Path, default=ROOT / "data" / "head", help="a generated head folder")
    args = ap.parse_args(argv)
    if not ICT_OBJ.exists():
        print(f"head_profile: {ICT_OBJ} is missing (ICT-FaceKit lives in ../shared/data)", file=sys.stderr)
        return 2
    gen, gm, gen_sep = _centred(
        _skin(args.head / "head.obj", ("skin",)), yaml.safe_load((args.head / "landmarks.yaml").read_text())
    )
    ict, im, ict_sep = _centred(_skin(ICT_OBJ, ("M_Face", "M_BackHead")), yaml.safe_load(ICT_MARKS.read_text()))
    scale = gen_sep / ict_sep
    ict = ict * scale
    print(f"ICT scaled by {scale:.3f} to the same pupil distance; depths are cm in front of the eye centres\n")
    print("| landmark | generated y, depth | ICT y, depth |\n|---|---|---|")
    for name in POINTS:
        g, i = gm[name], im[name] * scale
        print(f"| {name} | {g[1]:.2f}, {g[2]:.2f} | {i[1]:.2f}, {i[2] - ICT_EYE_OFFSET:.2f} |")
    print("\nface width (cm) in front of a plane z_cut cm ahead of the eye centres, at heights y below them")
    ys = np.arange(0.0, -12.0, -1.0)
    print("| z_cut | " + " | ".join(f"y {y:.0f}" for y in ys) + " |\n|---|" + "---|" * len(ys))
    for z_cut in (-2.0, 0.0, 1.0, 2.0):
        cells = [f"{_width(gen, y, z_cut):.1f} / {_width(ict, y, z_cut + ICT_EYE_OFFSET):.1f}" for y in ys]
        print(f"| {z_cut:g} | " + " | ".join(cells) + " |")
    print("\n(cells: generated / ICT)")
    xs = (0.0, 1.5, 3.0, 4.0)
    print("\nprofile: depth (cm ahead of the eye centres) of the face's front at x cm from the midline")
    print("| y | " + " | ".join(f"x {x:g}" for x in xs) + " |\n|---|" + "---|" * len(xs))
    for y in np.arange(-4.0, -12.01, -0.5):
        cells = [f"{_depth(gen, x, y):.2f} / {_depth(ict, x, y) - ICT_EYE_OFFSET:.2f}" for x in xs]
        print(f"| {y:.1f} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
