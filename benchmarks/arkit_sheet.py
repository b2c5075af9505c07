"""The seven expressions on ICT-FaceKit: mimika's muscles beside the kit's artist ARKit shapes driven by the same
recipe (python -m benchmarks.arkit_sheet [OUT.png]; default docs/images/expressions_vs_arkit.png).

Rows: ICT's ARKit shapes, the hand-tuned rig (tests/scenes/ict.yaml), the rig `mimika rig` writes for the same
OBJ. Each recipe of data/facs.yaml is turned into ARKit weights through the AU ↔ shape pairs of
benchmarks/ict_fidelity.py (`arkit_weights`: an AU without a side drives both sides, and approximations for the AUs
ARKit has no shape for). The ARKit face is written as a temporary OBJ and rendered with the same camera.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

from benchmarks.harness import rig_head
from benchmarks.ict_fidelity import arkit_weights

ROOT = Path(__file__).resolve().parents[1]
ICT = ROOT.parent / "shared" / "data" / "ict_facekit"
SCENE = ROOT / "tests" / "scenes" / "ict.yaml"
OUT = ROOT / "docs" / "images" / "expressions_vs_arkit.png"
FACES = ("joy", "surprise", "sadness", "anger", "fear", "disgust", "contempt")
SIZE = 256


def arkit_obj(weights: dict[str, float], deltas, path: Path) -> None:
    """The neutral OBJ with its v lines moved by Σ w·delta; everything else as it was."""
    source = ICT / "generic_neutral_mesh.obj"
    lines = source.read_text().splitlines()
    rows = [i for i, line in enumerate(lines) if line.startswith("v ")]
    rest = np.array([[float(v) for v in lines[i].split()[1:4]] for i in rows])
    moved = rest + sum(w * deltas[s].astype(np.float64) for s, w in weights.items())
    for i, p in zip(rows, moved, strict=True):
        lines[i] = f"v {p[0]:.6f} {p[1]:.6f} {p[2]:.6f}"
    lines = [f"mtllib {ICT / 'ICTFaceModelMaterial.mtl'}" if line.startswith("mtllib") else line for line in lines]
    path.write_text("\n".join(lines) + "\n")


def arkit_scene(weights: dict[str, float], deltas, folder: Path, name: str) -> Path:
    """A scene: the hand-tuned ICT scene on the neutral OBJ moved by ``weights`` of the ARKit shapes (written into
    ``folder`` as NAME.obj and NAME.yaml; no muscle fires unless asked, so it renders the artist's face)."""
    obj = folder / f"{name}.obj"
    arkit_obj(weights, deltas, obj)
    text = SCENE.read_text().replace("../../../shared/data/ict_facekit/generic_neutral_mesh.obj", str(obj))
    for beside in ("ict_landmarks.yaml", "ict_eye.png"):  # files the scene names beside itself
        text = text.replace(beside, str(SCENE.parent / beside))
    scene = folder / f"{name}.yaml"
    scene.write_text(text.replace("../../data/", f"{ROOT / 'data'}/"))
    return scene


def render(scene: Path, out: Path, *extra: str) -> None:
    subprocess.run([sys.executable, "-m", "game", "render", str(scene), "--out", str(out), "--size", f"{SIZE}x{SIZE}",
                    "--no-plugins", "--mode", "clay", *extra], check=True, capture_output=True)


def main(argv: list[str] | None = None) -> int:
    from PIL import Image, ImageDraw

    out = Path(argv[0]) if argv else OUT
    facs = yaml.safe_load((ROOT / "data" / "facs.yaml").read_text())["expressions"]
    deltas = np.load(ICT / "ict_expression_deltas_f16.npz")
    with tempfile.TemporaryDirectory() as tmp:
        tmp_path = Path(tmp)
        auto = rig_head(ICT / "generic_neutral_mesh.obj", tmp_path / "auto.yaml")
        cells: dict[tuple[int, int], Path] = {}
        for c, face in enumerate(FACES):
            scene = arkit_scene(arkit_weights(facs[face]), deltas, tmp_path, f"arkit_{face}")
            cells[(0, c)] = tmp_path / f"a_{face}.png"
            render(scene, cells[(0, c)])
            cells[(1, c)] = tmp_path / f"h_{face}.png"
            render(SCENE, cells[(1, c)], "--expression", face)
            cells[(2, c)] = tmp_path / f"r_{face}.png"
            render(auto, cells[(2, c)], "--expression", face)
            print(f"arkit_sheet: {face}", file=sys.stderr)
        labels = ["ARKit shapes", "mimika (hand rig)", "mimika rig (auto)"]
        sheet = Image.new("RGB", (SIZE * len(FACES), SIZE * len(labels)), (30, 32, 36))
        draw = ImageDraw.Draw(sheet)
        for (r, c), path in cells.items():
            sheet.paste(Image.open(path).convert("RGB"), (SIZE * c, SIZE * r))
        for r, label in enumerate(labels):
            draw.text((6, SIZE * r + 6), label, fill=(235, 235, 235))
        for c, face in enumerate(FACES):
            draw.text((SIZE * c + 6, SIZE - 18), face, fill=(235, 235, 235))
        sheet.save(out, optimize=True)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
