#!/usr/bin/env bash
# The README's rigging sheet: heads that were not made for mimika (from ../shared/data: the Lee Perry-Smith scan,
# CC BY 3.0, MakeHuman's head, CC0, and ICT-FaceKit, MIT), each rigged by one `mimika rig` command, then their neutral face and the seven
# expressions rendered with mimika's own render command. Only the rendered pictures are kept.
set -euo pipefail
cd "$(dirname "$0")/.."
m=".venv/bin/mimika"
out=docs/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
faces="neutral joy surprise sadness anger fear disgust contempt"
for head in lee_perry_smith/LeePerrySmith makehuman_head/makehuman_head ict_facekit/generic_neutral_mesh; do
    name=$(basename "$head")
    $m rig "../shared/data/$head.obj" --out "$tmp/$name.yaml" --quiet
    for face in $faces; do
        extra=()
        [ "$face" != neutral ] && extra=(--expression "$face")
        $m render "$tmp/$name.yaml" --out "$tmp/${name}_$face.png" --size 256x256 --no-plugins "${extra[@]}"
    done
done
.venv/bin/python - "$tmp" "$out" $faces <<'PY'
import sys
from pathlib import Path

from PIL import Image

tmp, out, faces = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3:]
rows = ["LeePerrySmith", "makehuman_head", "generic_neutral_mesh"]
sheet = Image.new("RGB", (256 * len(faces), 256 * len(rows)))
for r, row in enumerate(rows):
    for c, face in enumerate(faces):
        sheet.paste(Image.open(tmp / f"{row}_{face}.png").convert("RGB"), (256 * c, 256 * r))
sheet.save(out / "rig_sheet.png", optimize=True)
PY
echo "wrote $out/rig_sheet.png"
