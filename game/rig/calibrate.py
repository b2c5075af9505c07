"""Per-head muscle calibration: every muscle of a rigged head moves the face as far as it does on the reference rig.

The standard rig's strengths are fractions of each muscle's length, tuned on ICT-FaceKit against its artist ARKit
shapes at intensity 1.0 (benchmarks/ict_fidelity.py). On another head the same fractions move the skin more or
less, since landmarks land a little differently and a Waters cone catches more or fewer vertices. So after the
first write the rig builds the scene and scales each muscle's strength (and a sphincter's forward push) so that
it moves the face where a viewer reads it — the brows, lids, lip corners and centres, nostrils, cheeks and chin
(``POINTS``), per outer-eye-corner distance in the scene frame — as far as on the reference rig (``MOTION``). A
muscle that moves none of those points much, or moves them another way than on the reference (a misplaced
landmark: the two fields' cosine below ``MIN_COSINE``), is matched by its reach instead: the 99th percentile of
its displacement at contraction 1, in template centimetres, against ``standard.REACH_CM``. Before that, a linear
muscle's falloff radii written in centimetres are scaled by the muscle's length on this head over its length on
ICT-FaceKit (``fit_falloffs``), so they stay the same fraction of the muscle. Rotations are angles and mostly
need no calibration: the jaw's and the gaze's are the same on every head, and an upper lid closes where it meets
the lower one. The lower lid is the exception: its angle is a share (``overshoot``) of the way to the upper lid,
so a narrower or rounder eye than ICT-FaceKit's raised it less in AU7 (MakeHuman 0.79 times as far, the Lee
Perry-Smith scan 0.68 times), and its ``overshoot`` is scaled as a muscle's strength (``ANGLE_GAINED``).
``python -m game.rig.calibrate SCENE`` prints both tables for a scene made with scale 1.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from engine.deform.basis import ROTATE
from engine.deform.evaluate import evaluate_positions_at
from engine.deform.influence import pack
from engine.geometry.mesh import face_normal_sums, nearest
from engine.scene.build import Scene, load_scene
from game.rig import standard
from game.rig.falloffs import GAIN_LIMITS

# the landmarks a muscle is read at (and benchmarks.landmark_motion compares every head with the artist's at)
POINTS = [f"brow_{s}_{e}" for s in "RL" for e in ("inner", "mid", "outer")] + [
    f"lid_{s}_{e}" for s in "RL" for e in ("upper", "lower")] + [
    "lip_corner_R", "lip_corner_L", "upper_lip_center", "lower_lip_center", "nostril_R", "nostril_L", "cheek_R",
    "cheek_L", "chin"]
MIN_MOTION = 0.01  # per eye distance: a muscle moving no landmark this far on the reference is matched by reach
KEEP = 0.25  # a muscle is read at the landmarks it moves at least this share of its largest landmark motion
MIN_COSINE = 0.8  # below this the head's landmarks move another way than the reference's: a landmark is off
# A smile and a frown read by how far the lip corners rise or fall against the face: their pullers are matched
# on the corner's vertical motion alone. On Lee Perry-Smith (a narrower mouth, the zygomatic origin further out
# from the corner: the pull more sideways) the reach-matched zygomatic lifted the corner 0.8x as far (strength
# 0.159, now 0.200) and the FER classifier (benchmarks/expression_reading.py) read its joy 0.27 (mean over
# intensities 0.9/1.0/1.1), 0.67 with the rise matched
RISE_ONLY = {"zygomatic_major_R": "lip_corner_R", "depressor_anguli_R": "lip_corner_R"}
# rotations matched at the landmarks by their angle's scale (``overshoot``) as muscles are by their strength
ANGLE_GAINED = {"lid_lower_R"}

# Each standard muscle's motion at contraction 1 on ICT-FaceKit's hand scene (tests/scenes/ict.yaml: the standard
# rig at scale 1 with the kit's own landmarks), at the landmarks it moves, per outer-eye-corner distance in the
# scene frame (x right, y up, z front); right side and midline (the left mirrors). Printed by ``python -m
# game.rig.calibrate tests/scenes/ict.yaml``
MOTION: dict[str, dict[str, tuple[float, float, float]]] = {
    "frontalis_inner_R": {"brow_R_inner": (-0.0057, 0.0638, -0.0020), "brow_R_mid": (-0.0024, 0.0480, -0.0084)},
    "frontalis_outer_R": {"brow_R_inner": (-0.0126, 0.0333, -0.0042), "brow_R_mid": (-0.0214, 0.0806, -0.0349),
        "brow_R_outer": (-0.0063, 0.0712, -0.0211)},
    "corrugator_R": {"brow_R_inner": (0.0152, -0.0147, 0.0072), "brow_R_mid": (0.0359, -0.0308, 0.0324),
        "brow_R_outer": (0.0187, -0.0154, 0.0291), "lid_R_upper": (0.0153, -0.0060, 0.0084)},
    "orbicularis_oculi_R": {"lid_R_lower": (-0.0004, 0.0095, 0.0119), "cheek_R": (-0.0003, 0.0511, 0.0088)},
    "levator_nasi_R": {"lip_corner_R": (0.0060, 0.0669, 0.0142), "upper_lip_center": (-0.0042, 0.0424, -0.0009),
        "nostril_R": (0.0022, 0.0681, 0.0023), "cheek_R": (0.0204, 0.1086, 0.0156)},
    "levator_labii_R": {"lip_corner_R": (-0.0067, 0.0282, -0.0032), "upper_lip_center": (-0.0100, 0.0174, -0.0058),
        "nostril_R": (-0.0172, 0.0363, -0.0184), "cheek_R": (-0.0028, 0.0231, -0.0039)},
    "zygomatic_minor_R": {"lip_corner_R": (-0.0167, 0.0220, -0.0095), "upper_lip_center": (-0.0269, 0.0201, -0.0067),
        "lower_lip_center": (-0.0189, 0.0156, -0.0022), "nostril_R": (-0.0146, 0.0120, -0.0115),
        "cheek_R": (-0.0082, 0.0139, -0.0051)},
    "zygomatic_major_R": {"lip_corner_R": (0.0000, 0.1151, 0.0000)},
    "buccinator_R": {"lip_corner_R": (-0.0190, 0.0431, -0.0726)},
    "risorius_R": {"lip_corner_R": (-0.0757, -0.0202, -0.0653)},
    "depressor_anguli_R": {"lip_corner_R": (0.0000, -0.0476, 0.0000)},
    "depressor_labii_R": {"lip_corner_R": (-0.0016, -0.0111, -0.0044),
        "lower_lip_center": (-0.0094, -0.0257, -0.0127)},
    "lid_lower_R": {"lid_R_lower": (0.0142, 0.0307, 0.0116)},
    "procerus": {"brow_R_inner": (0.0051, -0.0243, 0.0038), "brow_L_inner": (-0.0049, -0.0236, 0.0035)},
    "mentalis": {"lip_corner_R": (0.0000, 0.0095, 0.0319), "lip_corner_L": (0.0000, 0.0095, 0.0320),
        "lower_lip_center": (0.0000, 0.0629, 0.0655), "chin": (0.0000, 0.0875, 0.0219)},
    "orbicularis_oris": {"lip_corner_R": (0.0613, 0.0031, 0.0374), "lip_corner_L": (-0.0613, 0.0031, 0.0374),
        "upper_lip_center": (0.0000, -0.0099, 0.0216), "lower_lip_center": (0.0000, 0.0098, 0.0216)},
    "lips_pucker": {"lip_corner_R": (0.0369, 0.0021, 0.0850), "lip_corner_L": (-0.0369, 0.0021, 0.0850),
        "upper_lip_center": (0.0000, -0.0127, 0.0780), "lower_lip_center": (0.0000, 0.0125, 0.0795),
        "nostril_R": (0.0052, -0.0082, 0.0226), "nostril_L": (-0.0052, -0.0081, 0.0225),
        "cheek_R": (0.0264, -0.0104, 0.0411), "cheek_L": (-0.0264, -0.0104, 0.0411)},
}


def landmark_rows(scene: Scene) -> tuple[list[str], np.ndarray, float] | None:
    """The ``POINTS`` the scene names, the skin position nearest each, and its outer-eye-corner distance (mesh
    units); None without the outer eye corners or any of the points."""
    spec, mesh = scene.spec, scene.mesh
    marks = {k: np.asarray(v, dtype=np.float64) for k, v in spec.landmarks.items() if isinstance(v, tuple)}
    names = [n for n in POINTS if n in marks]
    if "eye_R_outer" not in marks or "eye_L_outer" not in marks or not names:
        return None
    skin = mesh.positions_of(scene.context.default_objects)  # mesh.select, as the scene resolved it
    rows = skin[nearest(mesh.rest[skin], np.array([marks[n] for n in names]))]
    return names, rows, float(np.linalg.norm(marks["eye_R_outer"] - marks["eye_L_outer"]))


def motions(scene: Scene) -> dict[str, dict[str, np.ndarray]]:
    """Each displacement deformer's (and each ``ANGLE_GAINED`` rotation's) motion at contraction 1 at the skin
    vertex nearest each of ``POINTS`` the scene names, in its scene frame, per outer-eye-corner distance; empty
    without the outer eye corners."""
    found = landmark_rows(scene)
    if found is None:
        return {}
    names, rows, eye = found
    spec, mesh = scene.spec, scene.mesh
    out = {}
    sums = None
    for d, basis in zip(spec.deformers, scene.bases, strict=True):
        if basis is None or basis.count == 0:
            continue
        if basis.kind == ROTATE:
            if standard.right_name(d.name) not in ANGLE_GAINED:
                continue
            sums = face_normal_sums(mesh.rest, mesh.triangles) if sums is None else sums
            turned = evaluate_positions_at(mesh.rest, pack([basis], mesh.rest, mesh.triangles, sums), np.ones(1),
                                           rows)
            delta = (turned - mesh.rest[rows]) @ mesh.frame.T / eye
            out[d.name] = dict(zip(names, delta, strict=True))
            continue
        if basis.delta is None:
            continue
        at = {int(v): i for i, v in enumerate(basis.index)}
        moved = {}
        for name, row in zip(names, rows, strict=True):
            i = at.get(int(row))
            moved[name] = np.zeros(3) if i is None else basis.delta[i] @ mesh.frame.T / eye
        out[d.name] = moved
    return out


def reference(name: str) -> dict[str, np.ndarray]:
    """``MOTION`` for a muscle of either side (the left one's landmarks and x mirrored); empty if it has none."""
    table = MOTION.get(standard.right_name(name), {})
    if not name.endswith("_L"):
        return {k: np.asarray(v, dtype=np.float64) for k, v in table.items()}
    return {standard.mirror(k): np.asarray(v, dtype=np.float64) * (-1.0, 1.0, 1.0) for k, v in table.items()}


def motion_gain(name: str, moved: dict[str, np.ndarray]) -> float | None:
    """The strength factor that moves ``name``'s landmarks as far as the reference's (least squares along the
    reference motion); None where the motions disagree in direction or a landmark is missing."""
    ref = reference(name)
    if not ref or any(k not in moved for k in ref):
        return None
    axes = (0.0, 1.0, 0.0) if standard.right_name(name) in RISE_ONLY else (1.0, 1.0, 1.0)
    r = np.concatenate(list(ref.values()))
    d = np.concatenate([moved[k] * axes for k in ref])
    along = float(d @ r)
    if along <= 0.0 or along < MIN_COSINE * float(np.linalg.norm(d) * np.linalg.norm(r)):
        return None
    return float(r @ r) / along


def reaches(scene: Scene) -> dict[str, float]:
    """Each displacement deformer's reach at contraction 1, in mesh units."""
    out = {}
    for spec, basis in zip(scene.spec.deformers, scene.bases, strict=True):
        if basis is None or basis.kind == ROTATE or basis.delta is None or basis.count == 0:
            continue
        out[spec.name] = float(np.percentile(np.linalg.norm(basis.delta, axis=1), 99))
    return out


def gains(scene_path: Path, scale: float) -> dict[str, float]:
    """Strength factors for the muscles of a rig written with OBJ units per template cm ``scale`` (and angle
    factors for the ``ANGLE_GAINED`` rotations)."""
    out = {}
    scene = load_scene(scene_path)
    moved = motions(scene)
    for name in moved:
        if standard.right_name(name) in ANGLE_GAINED:
            gain = motion_gain(name, moved[name])
            if gain is not None and GAIN_LIMITS[0] <= gain <= GAIN_LIMITS[1] and abs(gain - 1.0) > 1e-3:
                out[name] = gain
    for name, reach in reaches(scene).items():
        gain = motion_gain(name, moved[name]) if name in moved else None  # (pads have no entry: not scaled)
        if gain is not None and not GAIN_LIMITS[0] <= gain <= GAIN_LIMITS[1]:
            gain = None  # the landmarks are off: match the reach
        if gain is None:
            reference_cm = standard.REACH_CM.get(standard.right_name(name))
            if reference_cm is None or reach <= 0.0:
                continue
            gain = reference_cm * scale / reach
        if GAIN_LIMITS[0] <= gain <= GAIN_LIMITS[1] and abs(gain - 1.0) > 1e-3:
            out[name] = gain
    return out


def motion_table(scene: Scene) -> dict[str, dict[str, np.ndarray]]:
    """``MOTION`` for a standard-rig scene: each right or midline muscle at the landmarks it moves."""
    moved = motions(scene)
    table = {}
    for spec in standard.SIDED + standard.MIDLINE:
        name = spec["name"]
        if name not in moved or ("strength" not in spec and name not in ANGLE_GAINED):
            continue  # pads are corrections that scale with the head
        if name in RISE_ONLY:
            table[name] = {RISE_ONLY[name]: moved[name][RISE_ONLY[name]] * (0.0, 1.0, 0.0)}
            continue
        size = {k: float(np.linalg.norm(v)) for k, v in moved[name].items()}
        peak = max(size.values(), default=0.0)
        if peak >= MIN_MOTION:
            table[name] = {k: moved[name][k] for k in POINTS if size.get(k, 0.0) >= KEEP * peak}
    return table


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description="print REACH_CM and MOTION for a standard-rig scene in centimetres "
                                 "(REFERENCE_CM: python -m game.rig.reference OBJ)")
    ap.add_argument("scene", type=Path, help="the scene")
    args = ap.parse_args(argv)
    scene = load_scene(args.scene)
    found = reaches(scene)
    names = [s["name"] for s in standard.SIDED + standard.MIDLINE if "strength" in s]
    print("REACH_CM = {")
    for name in names:
        if name in found:
            print(f'    "{name}": {found[name]:.4f},')
    print("}")
    print("MOTION: dict[str, dict[str, tuple[float, float, float]]] = {")
    for name, points in motion_table(scene).items():
        line = f'    "{name}": {{'
        for k, v in points.items():
            cell = f'"{k}": (' + ", ".join(f"{round(float(c), 4) + 0.0:.4f}" for c in v) + "), "
            if len(line) + len(cell) > 119:
                print(line.rstrip())
                line = "        "
            line += cell
        print(line.rstrip().removesuffix(",") + "},")
    print("}")


if __name__ == "__main__":
    main()
