#!/usr/bin/env bash
# Regenerates the README's pictures with mimika's own render command (headless, same shaders as the editor).
set -euo pipefail
cd "$(dirname "$0")/.."
m=".venv/bin/mimika"
out=docs/images
mkdir -p "$out"
$m render --out "$out/readme_neutral.png" --size 480x560 --no-plugins
$m render --out "$out/readme_zones.png" --size 480x560 --zones --no-plugins
$m render --out "$out/readme_brows.png" --size 480x560 --no-plugins \
    --set brow_R=0.5 --set brow_L=0.5 --set brow_inner=0.3 --set lip_corner_R=0.3 --set lip_corner_L=0.3
$m render --out "$out/readme_joy.png" --size 480x560 --no-plugins --expression joy --yaw 25
$m render --out "$out/readme_wire.png" --size 480x560 --no-plugins --mode wireframe --yaw 35
.venv/bin/python - "$out" <<'PY'
import sys
from pathlib import Path

from PIL import Image

out = Path(sys.argv[1])
names = ["neutral", "zones", "brows", "joy", "wire"]
images = [Image.open(out / f"readme_{n}.png") for n in names]
strip = Image.new("RGB", (sum(i.width for i in images), images[0].height))
x = 0
for image in images:
    strip.paste(image, (x, 0))
    x += image.width
strip.save(out / "readme_strip.png", optimize=True)
for n in names:
    (out / f"readme_{n}.png").unlink()
PY
echo "wrote $out/readme_strip.png"
