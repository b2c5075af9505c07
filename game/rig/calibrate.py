"""Per-head muscle calibration: every muscle of a rigged head reaches as far as it does on the reference rig.

The standard rig's strengths are fractions of each muscle's length, tuned on ICT-FaceKit against its artist ARKit
shapes at intensity 1.0 (benchmarks/ict_fidelity.py). On another head the same fractions move the skin more or
less, since landmarks land a little differently and a Waters cone catches more or fewer vertices. So after the
first write the rig builds the scene, measures each muscle's reach (the 99th percentile of its displacement at
contraction 1, density-independent) and scales its strength (and a sphincter's forward push) so that the reach,
in template centimetres, equals the reference one in ``standard.REACH_CM``; the lip corner's pullers (zygomatic
major, depressor anguli) instead so that the corner rises or falls, per outer-eye-corner distance, as far as on the
reference rig (``CORNER_RISE``). Before that, a linear muscle's falloff radii written in centimetres are scaled
by the muscle's length on this head over its length on ICT-FaceKit (``fit_falloffs``), so they stay the same
fraction of the muscle. Rotations (jaw, lids, gaze) are angles and need no calibration. ``python -m
game.rig.calibrate SCENE`` prints the table (and the corner rises) for a scene made with scale 1.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from engine.deform.basis import ROTATE
from engine.geometry.mesh import nearest
from engine.scene.build import Scene, load_scene
from game.rig import standard
from game.rig.falloffs import GAIN_LIMITS

# The lip corner's rise (scene frame's up axis) per outer-eye-corner distance at contraction 1 on ICT-FaceKit's hand
# scene (tests/scenes/ict.yaml, the standard rig at scale 1; the measure of benchmarks/landmark_motion.py), printed
# by ``python -m game.rig.calibrate tests/scenes/ict.yaml``. A smile and a frown read by how far the corners rise or
# fall against the face, which the 99th-percentile reach does not see: on Lee Perry-Smith (a narrower mouth, the
# zygomatic origin further out from the corner: the pull more sideways) the reach-matched zygomatic lifted the
# corner 0.8x as far (strength 0.159, now 0.200) and the FER classifier (benchmarks/expression_reading.py) read its
# joy 0.27 (mean over intensities 0.9/1.0/1.1), 0.67 with the rise matched (and the zygomatic's band fitted to the
# mouth, game.rig.falloffs); MakeHuman's auto rig 0.83x (AU12 at the landmarks ratio 0.86 -> 1.06). The depressor
# anguli lowered Lee Perry-Smith's corner 0.86x as far (AU15 ratio 1.02 -> 1.19 there, 0.92 -> 1.08 on
# MakeHuman's). On ICT's auto rig both gains are within 2.5 % of 1
CORNER_RISE = {"zygomatic_major_R": ("lip_corner_R", 0.1151), "depressor_anguli_R": ("lip_corner_R", -0.0476)}


def corner_rises(scene: Scene) -> dict[str, float]:
    """Each muscle of ``CORNER_RISE`` (either side): its landmark's rise at contraction 1 per eye distance."""
    spec, mesh = scene.spec, scene.mesh
    marks = {k: np.asarray(v, dtype=np.float64) for k, v in spec.landmarks.items() if isinstance(v, tuple)}
    if "eye_R_outer" not in marks or "eye_L_outer" not in marks:
        return {}
    eye = float(np.linalg.norm(marks["eye_R_outer"] - marks["eye_L_outer"]))
    skin = mesh.positions_of(spec.select if spec.select is not None else list(mesh.part_positions))
    out = {}
    for d, basis in zip(spec.deformers, scene.bases, strict=True):
        entry = CORNER_RISE.get(standard.right_name(d.name))
        if entry is None or basis is None or basis.delta is None or basis.count == 0:
            continue
        mark = standard.mirror(entry[0]) if d.name.endswith("_L") else entry[0]
        if mark not in marks:
            continue
        vertex = skin[nearest(mesh.rest[skin], marks[mark][None])[0]]  # the skin vertex landmark_motion reads
        rows = np.flatnonzero(basis.index == vertex)
        if len(rows):
            out[d.name] = float((basis.delta[rows[0]] @ mesh.frame.T)[1]) / eye
    return out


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
    scene = load_scene(scene_path)
    rises = corner_rises(scene)
    for name, reach in reaches(scene).items():
        reference = standard.REACH_CM.get(standard.right_name(name))
        gain = None
        if rises.get(name):  # both per eye distance, and signed (the depressor's corner falls): no units
            gain = CORNER_RISE[standard.right_name(name)][1] / rises[name]
            if not GAIN_LIMITS[0] <= gain <= GAIN_LIMITS[1]:  # the corner landmark is off: match the reach
                gain = None
        if gain is None:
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
    scene = load_scene(args.scene)
    found = reaches(scene)
    names = [s["name"] for s in standard.SIDED + standard.MIDLINE]
    print("REACH_CM = {")
    for name in names:
        if name in found:
            print(f'    "{name}": {found[name]:.4f},')
    print("}")
    for name, rise in corner_rises(scene).items():
        print(f"{name}: lip corner rise {rise:.4f} per eye distance (CORNER_RISE)")


if __name__ == "__main__":
    main()
