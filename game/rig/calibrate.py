"""Per-head muscle calibration: every muscle of a rigged head reaches as far as it does on the reference rig.

The standard rig's strengths are fractions of each muscle's length, tuned on ICT-FaceKit against its artist ARKit
shapes at intensity 1.0 (benchmarks/ict_fidelity.py). On another head the same fractions move the skin more or
less, since landmarks land a little differently and a Waters cone catches more or fewer vertices. So after the
first write the rig builds the scene, measures each muscle's reach (the 99th percentile of its displacement at
contraction 1, density-independent) and scales its strength (and a sphincter's forward push) so that the reach,
in template centimetres, equals the reference one in ``standard.REACH_CM``. Before that, a linear muscle's falloff
radii written in centimetres are scaled by the muscle's length on this head over its length on ICT-FaceKit
(``fit_falloffs``), so they stay the same fraction of the muscle. Rotations (jaw, lids, gaze) are angles
and need no calibration. ``python -m game.rig.calibrate SCENE`` prints the table for a scene made with scale 1.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from engine.deform.basis import ROTATE
from engine.scene.build import Scene, load_scene
from game.rig import standard
from game.rig.falloffs import GAIN_LIMITS


def reaches(scene: Scene) -> dict[str, float]:
    """Each displacement deformer's reach at contraction 1, in mesh units."""
    out = {}
    for spec, basis in zip(scene.spec.deformers, scene.bases, strict=True):
        if basis is None or basis.kind == ROTATE or basis.delta is None or basis.count == 0:
            continue
        out[spec.name] = float(np.percentile(np.linalg.norm(basis.delta, axis=1), 99))
    return out


def gains(scene_path: Path, scale: float) -> dict[str, float]:
    """Strength factors for the muscles of a rig written with OBJ units per template cm ``scale``."""
    out = {}
    for name, reach in reaches(load_scene(scene_path)).items():
        reference = standard.REACH_CM.get(standard.right_name(name))
        if reference is None or reach <= 0.0:
            continue
        gain = reference * scale / reach
        if GAIN_LIMITS[0] <= gain <= GAIN_LIMITS[1] and abs(gain - 1.0) > 1e-3:
            out[name] = gain
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description="print REACH_CM for a standard-rig scene in centimetres (REFERENCE_CM: "
                                 "python -m game.rig.reference OBJ)")
    ap.add_argument("scene", type=Path, help="the scene")
    args = ap.parse_args(argv)
    found = reaches(load_scene(args.scene))
    names = [s["name"] for s in standard.SIDED + standard.MIDLINE]
    print("REACH_CM = {")
    for name in names:
        if name in found:
            print(f'    "{name}": {found[name]:.4f},')
    print("}")


if __name__ == "__main__":
    main()
