#!/usr/bin/env bash
# docs/images/dataset_sheet.png (docs/datasets.md): four generated identities (rows) in six expressions each, as
# `mimika dataset` writes them, with the labels drawn over them by examples/overlay_labels.py (mask tinted per
# class, the 68 landmarks green where visible and red where hidden). Every image starts from an expression.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed 's/^  probability: 0.3/  probability: 1.0/' data/dataset.yaml > "$tmp/sheet.yaml"
.venv/bin/mimika dataset --out "$tmp/ds" --config "$tmp/sheet.yaml" --identities 4 --count 24 --seed 26 \
    --size 256x256 --samples 4 --quiet
.venv/bin/python examples/overlay_labels.py "$tmp/ds" --out docs/images/dataset_sheet.png --count 24 --columns 6 \
    --by-identity
