"""``mimika rig`` on every real head in ../shared/data (run: python -m benchmarks.rig [--no-au]).

Prints, per head: the time of the whole command (a fresh process, as a user runs it), the landmark error against
the ground truth per landmark as a fraction of the outer-eye-corner distance (goal 0.05; ICT-FaceKit: the kit's
own 68 landmark vertices, tests/scenes/ict_landmarks.yaml; MakeHuman and Lee Perry-Smith: their hand-placed
files), and, for the auto-rigged ICT-FaceKit, each AU at intensity 1.0 against the kit's ARKit shape (cosine,
magnitude ratio; goals ≥ 0.85 and 0.8–1.25), beside the hand-tuned tests/scenes/ict.yaml.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from benchmarks.harness import rig_head

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data"
SCENES = ROOT / "tests" / "scenes"
HEADS = {
    "ICT-FaceKit": (SHARED / "ict_facekit" / "generic_neutral_mesh.obj", SCENES / "ict_landmarks.yaml"),
    "MakeHuman": (SHARED / "makehuman_head" / "makehuman_head.obj", SCENES / "makehuman_landmarks.yaml"),
    "Lee Perry-Smith": (SHARED / "lee_perry_smith" / "LeePerrySmith.obj",
                        SCENES / "lee_perry_smith_landmarks.yaml"),
}
REQUIRED = ["eye_R_outer", "eye_R_inner", "eye_L_inner", "eye_L_outer", "lip_corner_R", "lip_corner_L", "nose_tip",
            "brow_R_outer", "brow_R_inner", "brow_L_inner", "brow_L_outer"]
GOAL = 0.05


def rig(obj: Path, out: Path) -> float:
    start = time.perf_counter()
    rig_head(obj, out)
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-au", action="store_true", help="skip the AU comparison (the slow part)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        errors: dict[str, dict[str, float]] = {}
        print("## Time\n\n| head | vertices | `mimika rig` (s) |\n|---|---:|---:|")
        scenes = {}
        for name, (obj, truth) in HEADS.items():
            scene = folder / f"{obj.stem}.yaml"
            seconds = rig(obj, scene)
            scenes[name] = scene
            count = sum(1 for line in obj.read_text(errors="replace").splitlines() if line.startswith("v "))
            print(f"| {name} | {count} | {seconds:.1f} |")
            if truth is None:
                continue
            found = yaml.safe_load(scene.with_name(f"{obj.stem}_landmarks.yaml").read_text())
            true = yaml.safe_load(truth.read_text())
            eyes = np.linalg.norm(np.subtract(true["eye_R_outer"], true["eye_L_outer"]))
            errors[name] = {k: float(np.linalg.norm(np.subtract(found[k], true[k])) / eyes)
                            for k in true if isinstance(true[k], list) and k in found}
        names = list(errors)
        print(f"\n## Landmark error / outer-eye-corner distance (goal {GOAL}; * = a required landmark)\n")
        print("| landmark | " + " | ".join(names) + " |\n|---|" + "---:|" * len(names))
        for key in errors[names[0]]:
            cells = [f"{errors[n][key]:.3f}{' ✗' if errors[n][key] > GOAL else ''}" if key in errors[n] else "-"
                     for n in names]
            print(f"| {key}{' *' if key in REQUIRED else ''} | " + " | ".join(cells) + " |")
        for n in names:
            req = [errors[n][k] for k in REQUIRED]
            print(f"\n{n}: required landmarks within {GOAL}: {sum(e <= GOAL for e in req)} of {len(req)}, "
                  f"mean {np.mean(req):.3f}, worst {max(req):.3f}")
        if args.no_au:
            return 0
        from benchmarks import ict_fidelity

        auto, auto_faces = ict_fidelity.run(scenes["ICT-FaceKit"])
        hand, hand_faces = ict_fidelity.run(ict_fidelity.SCENE)
        print("\n## ICT-FaceKit AUs at intensity 1.0 against ARKit (auto rig | hand-tuned tests/scenes/ict.yaml)\n")
        print("| AU | ARKit | cosine (auto) | ratio (auto) | cosine (hand) | ratio (hand) |")
        print("|---|---|---:|---:|---:|---:|")
        for a, h in zip(auto, hand, strict=True):
            marks = ["" if ok else " ✗" for ok in ict_fidelity.meets(a)]
            print(f"| {a['au']} | {a['arkit']} | {a['cosine']:.3f}{marks[0]} | {a['ratio']:.2f}{marks[1]} | "
                  f"{h['cosine']:.3f} | {h['ratio']:.2f} |")
        met = sum(all(ict_fidelity.meets(a)) for a in auto)
        print(f"\nauto rig: {met} of {len(auto)} AUs meet both goals")
        print("\n## ICT-FaceKit expressions against ARKit shapes driven by the same recipe (auto | hand)\n")
        print("| expression | cosine (auto) | ratio (auto) | cosine (hand) | ratio (hand) |\n|---|---:|---:|---:|---:|")
        for a, h in zip(auto_faces, hand_faces, strict=True):
            print(f"| {a['expression']} | {a['cosine']:.3f} | {a['ratio']:.2f} | {h['cosine']:.3f} | "
                  f"{h['ratio']:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
