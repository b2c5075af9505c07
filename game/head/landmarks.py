"""Named landmarks of the rest head. Zones and muscles are placed from these, so they follow the shape.

"R" is the person's right (-X), "L" the person's left (+X). Surface landmarks are found by casting a ray
from RAY_CENTRE toward an anatomical target and taking the skin point it meets; a few are inner points.
"""

from __future__ import annotations

import numpy as np

from game.head.raycast import trace_inward
from game.head.shape import RAY_CENTRE, HeadField
from game.head.skin import Skin

Array = np.ndarray

# name -> description; written as the header of landmarks.yaml. {S} is R or L.
DESCRIPTIONS: dict[str, str] = {
    "forehead_center": "middle of the forehead, on the skin",
    "glabella": "between the brows, above the nose",
    "nasion": "deepest point of the nose bridge between the eyes",
    "brow_{S}_inner": "inner end of the brow hair (corrugator pulls it)",
    "brow_{S}_mid": "middle of the brow arch",
    "brow_{S}_outer": "outer end of the brow hair",
    "frontalis_{S}": "frontalis muscle: upper forehead point above the brow middle",
    "corrugator_{S}": "corrugator origin: bone just above the nose end of the brow",
    "procerus": "procerus origin on the nose bridge",
    "eye_{S}_center": "eyeball centre (inner point; lid rotations pivot here)",
    "lid_{S}_upper": "middle of the upper lid margin",
    "lid_{S}_lower": "middle of the lower lid margin",
    "eye_{S}_inner": "inner eye corner (medial canthus)",
    "eye_{S}_outer": "outer eye corner (lateral canthus)",
    "orbicularis_oculi_{S}": "skin at the outer orbital rim (crow's feet)",
    "nose_bridge": "the nose's back (dorsum) at the height of the eyes",
    "nose_tip": "nose tip (pronasale)",
    "nostril_{S}": "nostril opening, under the nose",
    "nasalis_{S}": "side of the nose (nasalis)",
    "subnasale": "where the columella meets the upper lip",
    "levator_labii_{S}": "levator labii superioris origin below the eye",
    "zygomatic_minor_{S}": "zygomaticus minor origin on the cheekbone",
    "zygomatic_origin_{S}": "zygomaticus major origin on the cheekbone",
    "cheekbone_{S}": "most prominent point of the cheekbone",
    "cheek_{S}": "soft cheek below the cheekbone",
    "temple_{S}": "temple, behind the outer brow",
    "upper_lip_center": "middle of the upper lip's red part",
    "lower_lip_center": "middle of the lower lip's red part",
    "mouth_center": "between the lips at the mouth opening (inner point)",
    "lip_corner_{S}": "mouth corner (commissure)",
    "risorius_{S}": "risorius origin on the cheek toward the ear",
    "buccinator_{S}": "buccinator: cheek skin beside the molars",
    "depressor_anguli_{S}": "depressor anguli oris origin on the jaw below the mouth corner",
    "depressor_labii_{S}": "depressor labii inferioris origin below the lower lip",
    "mentalis_{S}": "mentalis origin on the chin",
    "masseter_{S}": "masseter belly on the jaw side",
    "chin": "chin point (pogonion)",
    "jaw_pivot_{S}": "the jaw's turning axis at each side, below the joint in front of the ear (inner point)",
    "jaw_hinge": "middle of the jaw's turning axis, where artist jaw-open shapes rotate (inner point)",
    "jaw_angle_{S}": "jaw angle (gonion), on the skin",
    "ear_{S}": "outermost point of the ear (on the ear part)",
    "neck_base": "centre of the neck cut (inner point)",
    "eye_radius": "eyeball radius (a number, not a point)",
}


# The jaw's hinge as artist jaw-open shapes turn it (ICT-FaceKit's jawOpen: the fixed point of the lower teeth's
# motion, benchmarks/ict_landmarks.py) lies below and behind the joint itself: the jaw also slides forward.
HINGE_SHIFT = np.array([0.0, -3.1, -0.3])


def _surface(fld: HeadField, targets: Array) -> Array:
    d = targets - RAY_CENTRE
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    r = trace_inward(fld, RAY_CENTRE, d, box=fld.bounds())
    return RAY_CENTRE + r[:, None] * d


def compute_landmarks(fld: HeadField, skin: Skin, ears: dict[str, Array]) -> dict[str, list[float] | float]:
    """`ears`: the ear parts' vertex positions by object name (ear_L, ear_R); the rest is on the skin."""
    an, p = fld.a, fld.params
    lf = p.lower_face
    ex, ey, ez = an.eye
    mx, my, mz = an.mouth
    tx, ty, tz = an.nose_tip
    hw = an.mouth_half_width

    # bilateral surface targets given for the left side (+x); mirrored for the right
    sided: dict[str, tuple[float, float, float]] = {
        # the ends and middle of the painted brow hair (texture.py), as the iBUG-68 points 17-26 mark them
        "brow_{S}_inner": (ex - 1.9, 1.9, 9.5),
        "brow_{S}_mid": (ex + 0.05, 2.1, 9.5),
        "brow_{S}_outer": (ex + 2.5, 1.45, 8.0),  # where the tail ends, 1.2 cm beyond the outer eye corner
        "frontalis_{S}": (ex, 5.2, 9.0),
        "corrugator_{S}": (ex - 1.9, 1.4, 9.5),
        "orbicularis_oculi_{S}": (ex + 2.0, -0.1, 7.5),
        # the lower outer corner of the nose wing (iBUG-68 points 31/35)
        "nostril_{S}": (0.62 * p.nose_width + 0.64, ty - 0.65 * p.nose_length - 0.42, tz - 2.15),
        "nasalis_{S}": (0.85, -2.6, 9.5),
        "levator_labii_{S}": (ex - 1.2, -2.0, 9.0),
        "zygomatic_minor_{S}": (ex + 0.6, -2.3, 8.5),
        "zygomatic_origin_{S}": (ex + 1.78, -3.3, 7.0),
        "cheekbone_{S}": (3.97, -2.35, 7.5),
        "cheek_{S}": (3.6, -4.8, 7.5),
        "temple_{S}": (p.head_width * 0.42, 2.0, 4.5),
        "risorius_{S}": (hw + 2.3, my + 0.4, 5.5),
        "buccinator_{S}": (hw + 1.0, my + 0.3, 7.0),
        "depressor_anguli_{S}": (hw * 0.8, my - 2.6 * lf, 8.0),
        "depressor_labii_{S}": (hw * 0.45, my - 1.8 * lf, 9.0),
        "mentalis_{S}": (0.7, an.chin[1] + 0.6, 9.0),
        "masseter_{S}": (an.gonion[0] + 0.3, -5.5 * lf, 2.5),
        "jaw_angle_{S}": (an.gonion[0] + 0.5, an.gonion[1] - 0.2, an.gonion[2]),
    }
    central: dict[str, tuple[float, float, float]] = {
        "forehead_center": (0.0, 6.1, 9.0),
        "glabella": (0.0, 1.5, 9.5),
        "nasion": (0.0, 0.6, 9.5),
        "procerus": (0.0, 0.0, 9.5),
        "nose_bridge": (0.0, ey + 0.15, 10.0),  # at the eyes' height, as iBUG-68 point 27
        "nose_tip": (0.0, ty, tz + 1.0),
        "subnasale": an.subnasale,
        "upper_lip_center": (0.0, my + 0.45 * lf, mz),
        "lower_lip_center": (0.0, my - 0.55 * lf, mz),
        "chin": (an.chin[0], an.chin[1] - 0.6, an.chin[2] - 0.45),  # menton, iBUG-68 point 8
    }
    names: list[str] = []
    targets: list[tuple[float, float, float]] = []
    for name, t in central.items():
        names.append(name)
        targets.append(t)
    for name, (x, y, z) in sided.items():
        for side, sx in (("R", -1.0), ("L", 1.0)):
            names.append(name.replace("{S}", side))
            targets.append((sx * x, y, z))
    pts = _surface(fld, np.array(targets, dtype=float))
    found = dict(zip(names, pts, strict=True))

    out: dict[str, Array | float] = {}
    # eye landmarks from the lid rings: ring 2 is the front edge of the lid margin
    for side in ("R", "L"):
        op = skin.openings[f"eye_{side}"]
        ring = skin.positions[op.rings[2]]
        n = len(op.t)
        out[f"eye_{side}_center"] = np.array(an.eye) * np.array([1.0 if side == "L" else -1.0, 1.0, 1.0])
        out[f"lid_{side}_upper"] = ring[n // 4]
        out[f"lid_{side}_lower"] = ring[3 * n // 4]
        out[f"eye_{side}_outer"] = ring[0]
        out[f"eye_{side}_inner"] = ring[n // 2]
    mouth = skin.openings["mouth"]
    m2 = skin.positions[mouth.rings[2]]
    n = len(mouth.t)
    corner_l, corner_r = m2[0], m2[n // 2]
    if corner_l[0] < corner_r[0]:
        corner_l, corner_r = corner_r, corner_l
    out["lip_corner_R"] = corner_r
    out["lip_corner_L"] = corner_l
    rim = skin.positions[mouth.rings[0]]
    out["mouth_center"] = 0.5 * (rim[n // 4] + rim[3 * n // 4])
    for side, sx in (("R", -1.0), ("L", 1.0)):
        out[f"jaw_pivot_{side}"] = np.array(an.tmj) * np.array([sx, 1.0, 1.0]) + HINGE_SHIFT
    out["jaw_hinge"] = np.array(an.tmj) * np.array([0.0, 1.0, 1.0]) + HINGE_SHIFT
    for side in ("R", "L"):  # the outermost point of the ear part
        pts = ears[f"ear_{side}"]
        out[f"ear_{side}"] = pts[np.argmax(np.abs(pts[:, 0]))]
    bottom = skin.positions[skin.neck_rows[-1]]
    out["neck_base"] = bottom.mean(axis=0)
    out.update(found)

    ordered: dict[str, list[float] | float] = {}
    for key in DESCRIPTIONS:
        if key == "eye_radius":
            ordered["eye_radius"] = round(float(an.eye_radius), 4)
            continue
        for name in [key.replace("{S}", "R"), key.replace("{S}", "L")] if "{S}" in key else [key]:
            ordered[name] = [round(float(c), 4) for c in out[name]]
    return ordered


INNER_POINTS = ("eye_R_center", "eye_L_center", "jaw_pivot_R", "jaw_pivot_L", "jaw_hinge", "mouth_center",
                "neck_base")


def landmarks_yaml(marks: dict[str, list[float] | float]) -> str:
    lines = [
        "# Landmarks of mimika's generated default head (rest pose), written by `mimika head`.",
        "# Coordinates in cm: +Y up, +Z front (the face looks toward +Z), +X the head's LEFT.",
        "# R = the person's right (-X), L = the person's left (+X). Points lie on the skin unless noted.",
        "#",
    ]
    for key, text in DESCRIPTIONS.items():
        lines.append(f"#   {key:<24} {text}")
    lines.append("")
    for name, value in marks.items():
        if isinstance(value, float):
            lines.append(f"{name}: {value:.4f}")
        else:
            lines.append(f"{name}: [{value[0]:.4f}, {value[1]:.4f}, {value[2]:.4f}]")
    return "\n".join(lines) + "\n"
