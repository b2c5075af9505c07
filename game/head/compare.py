"""Documentation images of the generated head: side by side with the real heads, and a parameter gallery.

    python -m game.head.compare [--out docs/images]

writes heads_comparison.png (rows: the generated head, MakeHuman, Lee Perry-Smith, ICT-FaceKit; columns:
front, three-quarter, profile) and head_variants.png (a few edited parameter sets, front and three-quarter).
Real heads whose data is missing (they live outside the repository, under ../shared/data) are left out.
Renders go through `mimika render`, so the images show exactly what the engine draws.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image, ImageDraw

import game.head as head
from game.head.params import HeadParams

ROOT = Path(__file__).resolve().parents[2]
YAWS = (0.0, 35.0, 90.0)
TILE = 300
HEADS: tuple[tuple[str, Path | None], ...] = (
    ("generated (data/head)", None),
    ("MakeHuman", ROOT / "tests" / "scenes" / "makehuman.yaml"),
    ("Lee Perry-Smith scan", ROOT / "tests" / "scenes" / "lee_perry_smith.yaml"),
    ("ICT-FaceKit", ROOT / "tests" / "scenes" / "ict.yaml"),
)
# name -> parameter changes from the defaults (each within its documented range)
VARIANTS: dict[str, dict[str, float]] = {
    "default": {},
    "wide jaw, square chin": {"jaw_width": 11.6, "chin_width": 1.25, "cheek_fullness": 1.3},
    "long nose": {"nose_length": 1.12, "nose_projection": 1.2, "nose_width": 0.85},
    "big eyes": {"eye_size": 1.3, "eye_opening": 1.25, "eye_separation": 6.6},
    "narrow face": {"head_width": 13.8, "jaw_width": 9.4, "cheekbones": 0.6, "forehead_width": 0.88},
}
# a scene that shows a generated head folder without the default scene's zones and muscles
VARIANT_SCENE = """mesh:
  obj: head/head.obj
  up: +y
  front: +z
  units: cm
  draw: [skin, eye_L, eye_R, mouth, ear_L, ear_R]
  select: [skin]
landmarks: head/landmarks.yaml
camera:
  distance: 1.75
  target: {at: nasion, offset: [0, -1.5, -8]}
"""
# the bundled scene frames the face closely; for the comparison the head is framed like the real heads' scenes


def _scene_ok(scene: Path) -> bool:
    """The scene exists and its mesh file can be read (the real heads are optional data)."""
    if not scene.exists():
        return False
    for line in scene.read_text().splitlines():
        if line.strip().startswith("obj:"):
            return (scene.parent / line.split(":", 1)[1].strip()).exists()
    return True


def render(scene: Path, yaw: float, out: Path) -> Image.Image:
    cmd = [sys.executable, "-m", "game", "render", str(scene), "--out", str(out), "--size", f"{TILE}x{TILE}"]
    cmd += ["--yaw", f"{yaw:g}", "--samples", "4", "--no-plugins"]
    subprocess.run(cmd, check=True, cwd=ROOT, capture_output=True)
    return Image.open(out).convert("RGB")


def sheet(rows: list[tuple[str, list[Image.Image]]]) -> Image.Image:
    label_w = 170
    cols = max(len(tiles) for _, tiles in rows)
    img = Image.new("RGB", (label_w + cols * TILE, len(rows) * TILE), (34, 36, 44))
    draw = ImageDraw.Draw(img)
    for r, (label, tiles) in enumerate(rows):
        for c, tile in enumerate(tiles):
            img.paste(tile, (label_w + c * TILE, r * TILE))
        draw.multiline_text((10, r * TILE + TILE // 2 - 8), label.replace(", ", ",\n"), fill=(230, 230, 230))
    return img


def comparison(tmp: Path) -> Image.Image:
    rows = []
    for label, scene in HEADS:
        if scene is None:  # the shipped head, through a scene that frames it like the others
            scene = tmp / "generated.yaml"
            text = VARIANT_SCENE.replace("head/head.obj", str(ROOT / "data/head/head.obj"))
            scene.write_text(text.replace("head/landmarks.yaml", str(ROOT / "data/head/landmarks.yaml")))
        if not _scene_ok(scene):
            print(f"skipping {label}: {scene} or its mesh is missing", file=sys.stderr)
            continue
        rows.append((label, [render(scene, yaw, tmp / f"{scene.stem}_{yaw:g}.png") for yaw in YAWS]))
    return sheet(rows)


def variants(tmp: Path) -> Image.Image:
    rows = []
    for i, (label, changes) in enumerate(VARIANTS.items()):
        folder = tmp / f"variant{i}"
        head.write(head.generate(HeadParams().replace(**changes)), folder / "head")
        scene = folder / "scene.yaml"
        scene.write_text(VARIANT_SCENE)
        rows.append((label, [render(scene, yaw, folder / f"{yaw:g}.png") for yaw in YAWS[:2]]))
    # two variants per sheet row keeps the gallery wide rather than tall
    paired = []
    for k in range(0, len(rows), 2):
        pair = rows[k : k + 2]
        paired.append((" | ".join(lbl for lbl, _ in pair), [t for _, tiles in pair for t in tiles]))
    return sheet(paired)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m game.head.compare", description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "images")
    ap.add_argument("--only", choices=("comparison", "variants"), help="write just one of the two images")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        if args.only in (None, "comparison"):
            comparison(Path(tmp)).save(args.out / "heads_comparison.png", optimize=True)
            print(args.out / "heads_comparison.png")
        if args.only in (None, "variants"):
            variants(Path(tmp)).save(args.out / "head_variants.png", optimize=True)
            print(args.out / "head_variants.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
