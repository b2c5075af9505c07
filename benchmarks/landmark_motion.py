"""Each AU at intensity 1.0 on every head, against ICT-FaceKit's artist shape, where a viewer looks: at the landmarks
(python -m benchmarks.landmark_motion).

Only ICT-FaceKit has artist shapes, so the other heads (the default head, MakeHuman's hand scene, and the heads
`mimika rig` rigs from ../shared/data) are compared with ICT's ARKit shape at the same named landmarks: the brows,
lids, lip corners and centres, nostrils, cheeks and chin. Each head's displacement there is measured in its own
scene frame (x right, y up, z front) and divided by its outer-eye-corner distance, so heads of any size and units
compare; *cosine* and *ratio* (‖ours‖ / ‖artist's‖) are over the stacked landmark displacements. Goals as in
docs/fidelity.md: cosine ≥ 0.85, ratio within [0.8, 1.25].
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

from benchmarks.harness import rig_head
from benchmarks.ict_fidelity import COSINE_GOAL, DELTAS, PAIRS, RATIO_GOAL, Fields, cosine
from engine.scene.build import load_scene
from game.rig.calibrate import landmark_rows

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data"
SCENES = ROOT / "tests" / "scenes"
ICT_OBJ = SHARED / "ict_facekit" / "generic_neutral_mesh.obj"


class Head:
    """A scene's AU displacements at its landmarks, in its scene frame, per outer-eye-corner distance."""

    def __init__(self, path: Path):
        self.fields = Fields(load_scene(path))
        found = landmark_rows(self.fields.scene)
        if found is None:
            raise ValueError(f"{path.name} names no outer eye corners or face landmarks")
        self.names, self.rows, self.eye = found

    def __call__(self, terms: dict[str, float]) -> np.ndarray:
        frame = self.fields.scene.mesh.frame
        return self.fields.displacement(terms)[self.rows] @ frame.T / self.eye  # OBJ axes -> scene frame


class Artist:
    """ICT-FaceKit's ARKit shapes at the skin vertices its hand scene's landmarks pick (cm, +y up, +z front), per
    its outer-eye-corner distance."""

    def __init__(self, ict: Head) -> None:
        self.eye = ict.eye
        self.rows = dict(zip(ict.names, ict.rows, strict=True))
        self.deltas = np.load(DELTAS)

    def __call__(self, shape: str, names: list[str]) -> np.ndarray:
        return self.deltas[shape].astype(np.float64)[[self.rows[n] for n in names]] / self.eye


def main(argv: list[str] | None = None) -> int:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        scenes = {
            "ICT hand": SCENES / "ict.yaml",
            "ICT auto": rig_head(ICT_OBJ, folder / "ict.yaml"),
            "default head": ROOT / "data" / "default.yaml",
            "MakeHuman hand": SCENES / "makehuman.yaml",
            "MakeHuman auto": rig_head(SHARED / "makehuman_head" / "makehuman_head.obj", folder / "makehuman.yaml"),
            "Lee Perry-Smith auto": rig_head(SHARED / "lee_perry_smith" / "LeePerrySmith.obj", folder / "lps.yaml"),
        }
        heads = {name: Head(path) for name, path in scenes.items()}
        artist = Artist(heads["ICT hand"])
        print("cosine / ratio at the landmarks, per outer-eye-corner distance, against ICT's ARKit shape "
              f"(✗: cosine < {COSINE_GOAL} or ratio outside [{RATIO_GOAL[0]}, {RATIO_GOAL[1]}])\n")
        print("| AU | ARKit | " + " | ".join(heads) + " |\n|---|---|" + "---:|" * len(heads))
        met = dict.fromkeys(heads, 0)
        for term, shape in PAIRS:
            cells = []
            for name, head in heads.items():
                ours, art = head({term: 1.0}), artist(shape, head.names)
                cos, ratio = cosine(ours, art), float(np.linalg.norm(ours) / np.linalg.norm(art))
                ok = cos >= COSINE_GOAL and RATIO_GOAL[0] <= ratio <= RATIO_GOAL[1]
                met[name] += ok
                cells.append(f"{cos:.2f} / {ratio:.2f}" + ("" if ok else " ✗"))
            print(f"| {term} | {shape} | " + " | ".join(cells) + " |", flush=True)
        print("| both goals | | " + " | ".join(f"{met[n]} of {len(PAIRS)}" for n in heads) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
