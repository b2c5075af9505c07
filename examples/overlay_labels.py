"""Proof that a mimika dataset's labels line up with its pixels: landmarks and mask drawn over the images.

    python examples/overlay_labels.py DATASET --out sheet.png [--count 12] [--columns 4] [--by-identity]

Each tile is one image with its segmentation mask tinted over it (one colour per class of dataset.json, the
skin left as it is) and its 68 landmarks: green where visible, red where the head hides them; the caption
names the expression (or the strongest action unit). ``--by-identity`` puts each identity on a row of its own.
Reads only the files a training script would read (labels.jsonl, images/, masks/, dataset.json), with numpy and
Pillow.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

PALETTE = np.array([[0, 0, 0], [230, 160, 120], [120, 200, 230], [90, 60, 30], [230, 60, 90], [170, 40, 120],
                    [240, 200, 60], [250, 250, 250], [60, 200, 90], [150, 30, 30], [255, 255, 200],
                    [200, 90, 200], [90, 90, 240], [240, 130, 40], [40, 160, 160]], dtype=np.float32)


def overlay(folder: Path, label: dict, plain: int, mask_alpha: float = 0.4) -> Image.Image:
    """The image with every class but ``plain`` (the skin: its tone stays visible) tinted, and the points."""
    image = np.asarray(Image.open(folder / label["image"]).convert("RGB"), dtype=np.float32)
    mask = np.asarray(Image.open(folder / label["mask"]))
    colours = PALETTE[mask % len(PALETTE)]
    tint = ((mask > 0) & (mask != plain))[..., None]
    tinted = np.where(tint, (1 - mask_alpha) * image + mask_alpha * colours, image)
    out = Image.fromarray(tinted.astype(np.uint8))
    draw = ImageDraw.Draw(out)
    r = max(1.0, out.width / 170)
    for x, y, seen in label["landmarks_2d"]:
        colour = (40, 255, 80) if seen else (255, 50, 50)
        draw.ellipse([x - r, y - r, x + r, y + r], fill=colour)
    return out


def caption(label: dict) -> str:
    if label["expression"]:
        return label["expression"]
    au = max(label["au"].items(), key=lambda kv: kv[1], default=("neutral", 0.0))
    return f"{au[0]} {au[1]:.2f}"


def sheet(folder: Path, rows: list[list[dict]], plain: int) -> Image.Image:
    tiles = [[overlay(folder, lab, plain) for lab in row] for row in rows]
    w, h = tiles[0][0].size
    columns = max(len(row) for row in tiles)
    out = Image.new("RGB", (columns * w, len(tiles) * h), (20, 20, 20))
    draw = ImageDraw.Draw(out)
    for r, (row, labs) in enumerate(zip(tiles, rows, strict=True)):
        for c, (tile, lab) in enumerate(zip(row, labs, strict=True)):
            out.paste(tile, (c * w, r * h))
            draw.text((c * w + 6, r * h + 4), caption(lab), fill=(255, 255, 255))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--count", type=int, default=12)
    ap.add_argument("--columns", type=int, default=4)
    ap.add_argument("--by-identity", action="store_true", help="one row per identity")
    args = ap.parse_args(argv)
    lines = (args.folder / "labels.jsonl").read_text(encoding="utf-8").splitlines()
    labels = [json.loads(line) for line in lines[: args.count]]
    classes = json.loads((args.folder / "dataset.json").read_text(encoding="utf-8"))["classes"]
    print("classes:", ", ".join(f"{c['id']} {c['name']}" for c in classes))
    if args.by_identity:
        by: dict[str, list[dict]] = {}
        for lab in labels:
            by.setdefault(str(lab["identity"]["id"]), []).append(lab)
        rows = [row[: args.columns] for row in by.values()]
    else:
        rows = [labels[i:i + args.columns] for i in range(0, len(labels), args.columns)]
    skin = next((c["id"] for c in classes if c["name"] == "skin"), -1)
    sheet(args.folder, rows, skin).save(args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
