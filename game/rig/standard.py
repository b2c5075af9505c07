"""The standard muscle rig, placed by landmarks: the ``muscles:`` section ``mimika rig`` writes for any head.

Muscles are written for the person's right side from landmark names plus offsets in centimetres in the scene
frame (x the viewer's right, y up, z front); ``rig`` scales them to the head's units, turns them into the OBJ's
axes and mirrors the left side (x → −x, names _R → _L). The names match data/facs.yaml. Scenes keep the written
YAML, so they can be tuned by hand afterwards; this module is where the placement tuned on ICT-FaceKit
(benchmarks/ict_fidelity.py) is recorded. ``python -m game.rig.standard --scale S …`` prints the section alone.
"""

from __future__ import annotations

import argparse
import re
from typing import Any

import numpy as np

Spec = dict[str, Any]


def at(name: str, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> Spec:
    return {"at": name, "offset": [dx, dy, dz]}


# Right side only; lengths in cm (scaled). "width"/"height"/"depth"/"protrude" are lengths too.
SIDED: list[Spec] = [
    {"name": "frontalis_inner_R", "type": "sheet", "spread": 1.5, "fibres": 4,
     "attachments": [at("forehead_center", -0.62, 4.23, 0.95), at("forehead_center", -6.51, 3.3, 0.47)],
     "insertions": [at("brow_R_inner", -0.38, 0.11, 3.26), at("brow_R_inner", -3.84, 1.82, 0.85)], "angle": 27.79,
     "falloff_start": 1.0, "falloff_end": 1.4, "strength": 0.4556, "slide": True},
    # a sheet's fibres meet 0 at a slope at their cones' edges (no 'edge' option): with 0.5 cm of spread the
    # outline drew a bumpy ridge above the brow (AU2); 1 cm smooths it away. Strength rescaled to ARKit's norm
    # (ratio 1, browOuterUp_R) after the spread: AU2R 0.909 -> 0.915 (0.75 cm: 0.914, 1.25 cm: 0.911)
    {"name": "frontalis_outer_R", "type": "sheet", "spread": 1.0, "fibres": 4,
     "attachments": [at("forehead_center", -3.04, 2.98, -1.61), at("forehead_center", -7.92, 1.65, -3.6)],
     "insertions": [at("brow_R_mid", -0.64, 0.19, 1.32), at("brow_R_outer", 0.77, 0.33, 1.12)],
     "angle": 34.01, "falloff_start": 1.0, "falloff_end": 1.25, "strength": 0.1849, "slide": True},
    {"name": "corrugator_R", "type": "linear", "spread": 1.5, "attachment": at("glabella", 4.32, -6.8, 7.24),
     "insertion": at("brow_R_mid", -3.07, 0.51, 7.73), "angle": 43.35, "strength": 0.1617,
     "slide": True},
    # AU4's brow tissue (engine/deform/kinds/pads.py): corrugator and procerus lower the brow in one smooth field
    # (AU4R cosine 0.894 vs browDown_R), but what makes ICT's artist's brow read as angry is finer: the brow rolls
    # down and forward over the upper lid, which recedes under it into a fold, and the forehead above is not
    # dragged down with it (the classifier read anger 0.12 on our baked anger, 0.28 with browDown's detail alone
    # added). Fitted on the hand ICT rig: centres greedily (matching pursuit) among the skin vertices within
    # 3.5 cm of the brow landmarks and the glabella, radius 0.8/1.1/1.5 cm (1.5 always won; with 2.2 allowed the
    # fit took ICT's smooth field over the detail: the auto rig read 0.45, not 0.63), 16 picked, written as
    # offsets from the nearest brow landmark; moves by ridge least squares (lambda 1e-4) against browDown_R minus
    # AU4R's muscles. AU4R 0.894 -> 0.974; baked anger reads 0.47 (ARKit's 0.39). No spread: 0.5 cm smoothed the
    # forehead's faint lumps but lost the fold (0.36). Not calibrated (no REACH_CM entry): moves scale with the head
    {"name": "brow_pads_R", "type": "pads", "pads": [
        # the forehead: held up and back against the corrugator's and procerus' broad downward drag
        {"center": at("brow_R_mid", 0.43, 3.29, -1.11), "radius": 1.5, "move": [-0.152, 0.123, -0.155]},
        {"center": at("brow_R_mid", -0.1, 2.27, -0.96), "radius": 1.5, "move": [-0.148, 0.146, -0.193]},
        {"center": at("brow_R_mid", -1.3, 2.22, -2.12), "radius": 1.5, "move": [-0.133, 0.145, -0.214]},
        {"center": at("brow_R_mid", 1.37, 2.0, -0.06), "radius": 1.5, "move": [-0.15, 0.151, -0.154]},
        # the brow's top edge: drawn toward the midline, its inner end held up, so the brow bunches below it
        {"center": at("brow_R_inner", 0.56, 1.18, -0.24), "radius": 1.5, "move": [-0.067, 0.128, -0.021]},
        {"center": at("brow_R_mid", -0.07, 0.21, -0.14), "radius": 1.5, "move": [0.118, -0.014, -0.077]},
        {"center": at("brow_R_outer", -0.15, 1.22, -0.69), "radius": 1.5, "move": [0.007, 0.138, -0.002]},
        {"center": at("brow_R_outer", 0.53, 0.57, 0.74), "radius": 1.5, "move": [0.092, 0.059, -0.022]},
        # the brow's lower edge: rolled down, toward the midline and forward over the upper lid
        {"center": at("brow_R_mid", 0.74, -0.67, 0.45), "radius": 1.5, "move": [0.116, -0.217, 0.121]},
        {"center": at("brow_R_inner", -0.45, -0.83, -0.23), "radius": 1.5, "move": [0.101, -0.107, 0.094]},
        {"center": at("brow_R_mid", -0.89, -1.22, -0.39), "radius": 1.5, "move": [0.061, -0.161, 0.126]},
        # the brow's tail and the temple: forward, lowered less than the corrugator lowers them
        {"center": at("brow_R_outer", -0.49, -0.41, -1.11), "radius": 1.5, "move": [0.067, 0.108, 0.131]},
        {"center": at("brow_R_outer", -1.24, -0.44, -3.17), "radius": 1.5, "move": [0.068, 0.073, 0.15]},
        # the upper lid below the brow and the outer canthus: drawn back under the overhang (the fold)
        {"center": at("brow_R_mid", -0.13, -2.17, -0.7), "radius": 1.5, "move": [-0.163, 0.029, -0.099]},
        {"center": at("brow_R_mid", 1.17, -2.38, -0.39), "radius": 1.5, "move": [-0.058, 0.017, -0.032]},
        {"center": at("brow_R_outer", 0.82, -2.43, 0.44), "radius": 1.5, "move": [-0.073, 0.025, -0.037]},
    ]},
    # orbital part: the arc below the eye mostly rises as it shortens (sideways 0.05), pushing the cheek up and
    # a little forward; 'smooth' so its rim leaves no crease on the cheek. Its crow's feet at half strength
    # ('wrinkles: 0.5'): at full strength they lined the whole lower lid and cheek of ICT's joy, which the FER
    # classifier (benchmarks/expression_reading.py) then read happy 0.52 / 0.58 / 0.78 at intensities 0.9 / 1.0 /
    # 1.1, against 0.67 / 0.84 / 0.85 at half and 0.68 / 0.80 / 0.70 without lines (the bundled head: 0.65 / 0.58
    # / 0.65 and 0.39 / 0.64 / 0.70, within its noise)
    {"name": "orbicularis_oculi_R", "type": "sphincter", "spread": 0.5, "wrinkles": 0.5,
     "center": at("eye_R_center", -2.06, -0.02, -0.05), "width": 6.8, "height": 21.25, "depth": 5.05,
     "inner": 0.0, "strength": 0.3761, "protrude": 0.3419, "sector": [149.15, 342.73], "sideways": 0.02,
     "profile": "smooth"},
    # AU6's passive tissue (engine/deform/kinds/pads.py): what the orbital orbicularis pushes ahead of it, which no
    # muscle shape of the rig has (docs/fidelity.md). Centres and radii by a bounded Nelder-Mead search (centres
    # within 1.5 cm of the skin, radii <= 7 cm), moves by least squares against ICT's cheekSquint minus AU6's
    # orbicularis and lids; moves are in the scene frame and, like the radii, scale with the head
    {"name": "cheek_pads_R", "type": "pads", "spread": 1.0, "pads": [
        # the nasolabial end of the malar fat pad and the lip corner: drawn up, out and back
        {"center": at("lip_corner_R", -0.79, 1.13, 1.38), "radius": 3.52, "move": [-0.198, 0.144, -0.297]},
        # the side of the head around the ear, up to the temple: drawn a little down and back
        {"center": at("eye_R_center", -3.67, -1.67, -8.43), "radius": 7.01, "move": [0.003, -0.096, -0.025]},
        # the lower cheek down to the jaw line, carried forward
        {"center": at("zygomatic_origin_R", -2.02, -5.33, -3.21), "radius": 7.0, "move": [-0.085, -0.062, 0.252]},
    ]},
    {"name": "levator_nasi_R", "type": "linear", "spread": 1.5, "attachment": at("eye_R_inner", -0.03, 5.77, 3.26),
     "insertion": at("nostril_R", -3.01, 0.65, 1.07), "angle": 29.29, "strength": 0.1572, "slide": True},
    # AU9's tissue (engine/deform/kinds/pads.py): the levator nasi and procerus lift the nose wing in one smooth
    # field (AU9R cosine 0.911 vs noseSneer_R) and the sneer reads as nothing (the classifier, baked with exact
    # normals: 0.06 angry at AU9 1.0; the artist's noseSneer 0.66), where the artist's also draws the inner brow
    # and the skin between the eyes down, lifts the cheek beside the nose, raises and flares the nose wing
    # (nostril pads out and up: there is no AU38 of its own) and deepens the fold beside it. Fitted on the hand
    # ICT rig as brow_pads: centres greedily (matching pursuit) among the skin vertices within 3 cm of the
    # nostril, nose bridge and tip, inner canthus and glabella, radius 0.8/1.1/1.5 cm, 16 picked, written as
    # offsets from the nearest of those landmarks; moves by ridge least squares (lambda 1e-4) against noseSneer_R
    # minus AU9R's muscles. AU9R 0.911 -> 0.951 (auto rig 0.904 -> 0.949); baked AU9 reads 0.67 angry, baked anger
    # 0.47 -> 0.63; live anger, mean over intensities 0.9-1.1, 0.48 -> 0.51 on the hand ICT rig, 0.67 -> 0.71 auto.
    # With the upper lip centre as an anchor too (0.951) a pad bulged the skin below the lower lip. Not calibrated
    # (no REACH_CM entry): moves scale with the head
    {"name": "nose_pads_R", "type": "pads", "pads": [
        # the inner brow and the skin between the eyes: drawn down, a little toward the midline
        {"center": at("glabella", -2.28, -0.33, -0.27), "radius": 1.5, "move": [0.076, -0.364, -0.102]},
        {"center": at("glabella", -2.23, 1.37, -0.51), "radius": 1.5, "move": [0.078, -0.341, 0.097]},
        {"center": at("glabella", -0.84, -0.81, -0.17), "radius": 1.5, "move": [0.034, -0.29, 0.013]},
        {"center": at("eye_R_inner", -1.68, 2.32, 0.89), "radius": 1.5, "move": [0.078, -0.271, 0.024]},
        # beside the nose below the inner canthus: the cheek lifted and carried forward
        {"center": at("eye_R_inner", 0.14, -1.49, 0.92), "radius": 1.5, "move": [-0.012, 0.195, 0.217]},
        {"center": at("eye_R_inner", -1.73, -2.23, 0.35), "radius": 1.5, "move": [-0.173, 0.124, 0.201]},
        # the nose wing and nostril: up, out (flared) and forward; the dorsum beside it held down
        {"center": at("nostril_R", -1.06, 1.56, -0.75), "radius": 1.5, "move": [-0.063, 0.343, 0.33]},
        {"center": at("nostril_R", -0.49, -1.45, 0.31), "radius": 1.5, "move": [-0.129, 0.317, -0.084]},
        {"center": at("nostril_R", -1.6, -1.7, -0.51), "radius": 1.5, "move": [0.053, 0.176, -0.14]},
        {"center": at("nostril_R", 1.64, 1.41, -0.92), "radius": 1.5, "move": [0.024, 0.118, 0.074]},
        {"center": at("nostril_R", 0.3, 0.89, 1.05), "radius": 1.5, "move": [-0.049, -0.135, 0.122]},
        {"center": at("nostril_R", 1.02, -0.2, 0.66), "radius": 1.5, "move": [0.035, -0.124, -0.012]},
        # the upper lip's red and the lip corner below the nose wing: held down against the levator's lift
        {"center": at("nostril_R", 1.07, -2.78, -0.26), "radius": 1.5, "move": [0.039, -0.254, -0.078]},
        {"center": at("nostril_R", -0.44, -2.56, -0.76), "radius": 1.5, "move": [0.05, -0.165, -0.052]},
        {"center": at("nostril_R", -0.15, -2.83, 0.35), "radius": 1.1, "move": [-0.02, -0.358, -0.014]},
        {"center": at("nostril_R", -2.45, -1.27, -1.13), "radius": 1.5, "move": [0.12, -0.242, -0.005]},
    ]},
    # origin on the infraorbital margin below the eye, insertion in the upper lip lateral to the philtrum
    {"name": "levator_labii_R", "type": "linear", "spread": 1.0, "attachment": at("eye_R_center", 0.0, -1.1, 1.3),
     "insertion": at("upper_lip_center", -2.01, 0.37, -0.77), "angle": 24.5, "falloff_start": 4.87,
     "falloff_end": 6.76, "strength": 0.2093, "slide": True},
    {"name": "zygomatic_minor_R", "type": "linear", "spread": 1.0,
     "attachment": at("cheekbone_R", 0.0, 0.0, -0.5), "insertion": at("upper_lip_center", -1.7, -0.3, -0.5),
     "angle": 25, "strength": 0.123, "slide": True},
    # depressor anguli: 1.15x the strength that matches ARKit's field norm (ratio 1), because its field spreads
    # wider than the artist's and the lip corner, which is what a viewer reads, moved only 0.82x as far (frown);
    # now ~0.95x, at ratio 1.15.
    # zygomatic major: the thesis' linear edge met 0 at a slope all along the cone's rim and drew a crease from
    # the nose wing up across the cheek (a fold no smile has; the nasolabial one runs down to the lip corner), so
    # its weight reaches 0 flat ('smooth') and the skin carries it 0.5 cm further. Angle, strength and falloff by
    # a Nelder-Mead search (90 evaluations from the linear edge's values) on AU12R's cosine vs mouthSmile_R plus
    # half joy's, with the lip corner kept >= 0.95x the artist's travel and the ratio in [0.9, 1.2]: AU12R 0.928
    # -> 0.939 (ratio 1.15 -> 1.09, the corner 0.95x -> 0.98x); the full effect reaches past the insertion.
    # Spreads 0 and 1 cm, refitted, gave 0.936 and 0.935, and 1 cm flattened the cheek's bulge with the crease:
    # the FER classifier (benchmarks/expression_reading.py) read joy, live on this rig at intensities 0.8-1.1,
    # 0.15-0.30 (linear edge 0.27-0.60, no spread 0.24-0.57, 0.5 cm 0.42-0.61). No skin lines from it or the smile
    # pads ('wrinkles: 0'): the cheek they push up bulges; shaded as compression it drew lines across the whole
    # cheek (the bundled head's joy read 0.57 with them, looked aged), while the crow's feet come from the
    # orbicularis oculi
    {"name": "zygomatic_major_R", "type": "linear", "spread": 0.5, "wrinkles": 0,
     "attachment": at("zygomatic_origin_R", -1.86, 2.19, -3.25),
     "insertion": at("lip_corner_R", -0.71, 0.49, -1.39), "angle": 23.44, "falloff_start": 8.84,
     "falloff_end": 11.48, "strength": 0.1801, "edge": "smooth"},
    # AU12's lips (engine/deform/kinds/pads.py): the zygomatic lifts the corner, but ICT's mouthSmile carries the
    # whole mouth up into a curve (both lip centres and the chin ~0.2 cm per side) and keeps the midline from being
    # dragged to the smiling side. Centres and radii placed by hand after a greedy search (lip midline, chin), moves
    # by ridge least squares against 1.15 x mouthSmile minus the zygomatic (1.15: the corner keeps moving as far
    # as the artist's, see the zygomatic's comment) with the mouth's 20 landmarks weighted 20x. The fit's lower
    # pads lifted the lower lip through the upper one where they touch (0.3 mm) and closed joy's parted lips
    # (0.41 cm at the midline, the artist's 0.40, to 0.33), so the chin pad was moved down and the red's pad down
    # to the contact by hand, lifts raised to keep the lip centres: ICT's 0.6 mm gap stays 0.24 mm, joy's 0.39 cm.
    # Not calibrated (no REACH_CM entry), as the cheek pads: their moves scale with the head
    {"name": "lip_lift_R", "type": "pads", "spread": 1.0, "pads": [
        # the upper lip beside the midline: held from sliding to the smiling side
        {"center": at("upper_lip_center", -0.4, -0.42, -0.24), "radius": 2.0, "move": [0.385, -0.015, 0.017]},
        # the lower lip and the chin below it: lifted and drawn back
        {"center": at("lower_lip_center", -0.4, -1.6, -0.3), "radius": 3.0, "move": [0.045, 0.45, -0.131]},
        # the upper lip's red down to where the lips touch: lifted and drawn back
        {"center": at("upper_lip_center", -0.3, -0.45, 0.0), "radius": 1.5, "move": [-0.163, 0.3, -0.135]},
    ]},
    # AU12's soft tissue (engine/deform/kinds/pads.py): the muscles and lip_lift match mouthSmile's field (AU12R
    # cosine 0.939) but not its shape: the normal part of the field's band between 0 and 20 umbrella smoothings
    # (what shading shows; the classifier read the artist's band as joy, docs/expression-reading.md) had cosine
    # 0.35 over the face, the nasolabial fold half as deep, and the cheek lateral to it not bulging at all (-0.10).
    # Here the cheek mass the zygomatic pushes up and out over the fold, the fold's lip side held back, and the
    # lips' red rounded. Fitted on the hand ICT rig: centres greedily (group matching pursuit) among 160 skin
    # vertices within 3.5 cm of the mouth, nose wing and cheek landmarks, radius 0.8/1.2/1.8/2.5 cm, 12 picked and
    # written as offsets from the nearest landmark; moves by ridge least squares (lambda 1e-3) against
    # mouthSmile_R minus AU12R's muscles, on the displacement plus 8x that band's normal part, lips, fold and cheek
    # weighted 3x. AU12R 0.939 -> 0.959 (ratio 1.09 -> 1.03); the band's cosine 0.35 -> 0.80 (fold 0.86 -> 0.95,
    # cheek -0.10 -> 0.95); the classifier's joy, mean over intensities 0.9-1.1, 0.52 -> 0.73 live and 0.64 -> 0.91
    # baked (auto rig 0.72 -> 0.88, 0.50 -> 0.91). 16 pads fitted the lower lip's sides too (AU12R 0.961) but read
    # worse (0.61 live, 0.88 baked). No spread: it would blur the fold. Not calibrated (no REACH_CM entry): moves
    # scale with the head
    {"name": "smile_pads_R", "type": "pads", "wrinkles": 0, "pads": [
        # the cheek lateral to the fold: pushed up, out and forward into the round of the smile
        {"center": at("cheek_R", -0.46, 2.38, -0.35), "radius": 2.5, "move": [-0.217, 0.405, 0.105]},
        {"center": at("cheek_R", -2.17, 1.54, -1.71), "radius": 2.5, "move": [-0.265, 0.372, 0.148]},
        {"center": at("cheek_R", -1.95, -0.91, -2.31), "radius": 2.5, "move": [-0.493, 0.373, -0.031]},
        {"center": at("cheek_R", 0.3, 1.03, 0.15), "radius": 1.8, "move": [-0.122, 0.188, 0.089]},
        {"center": at("cheek_R", -1.16, 0.44, -0.81), "radius": 2.5, "move": [-0.131, -0.088, 0.348]},
        {"center": at("cheek_R", -0.66, -0.66, -0.57), "radius": 2.5, "move": [-0.021, -0.152, 0.261]},
        # the nose wing and the fold's upper end: up and back, so the fold deepens beside it
        {"center": at("nostril_R", -0.53, 0.7, 0.3), "radius": 2.5, "move": [-0.144, 0.139, -0.07]},
        # around and below the lip corner: the corner's tissue toward the midline, the skin below it forward
        {"center": at("lip_corner_R", 0.24, -0.24, 0.15), "radius": 2.5, "move": [0.128, -0.049, -0.071]},
        {"center": at("lip_corner_R", -1.61, -1.14, -1.36), "radius": 2.5, "move": [0.138, -0.271, 0.249]},
        # the lips' red: the lower lip rolled forward, the upper one beside the philtrum drawn back and out
        {"center": at("lower_lip_center", -1.07, 1.0, -0.51), "radius": 1.8, "move": [-0.039, -0.151, 0.163]},
        {"center": at("upper_lip_center", 0.18, -0.36, -1.01), "radius": 2.5, "move": [0.045, 0.054, -0.049]},
        {"center": at("upper_lip_center", -1.03, -0.13, -0.23), "radius": 1.2, "move": [-0.221, 0.037, -0.116]},
        # the fold's shading (#14), fitted when the renderer turned normals to first order, which flattened the
        # cheek's round (live joy 0.65 where the same field baked, with exact normals, read 0.84). Fitted on the
        # hand ICT rig after the 12 above: centres greedily among skin vertices within 3.5 cm of the cheek, nose
        # wing and lip corner, radius 1.2/1.8/2.5 cm, 6 picked, written as offsets from the nearest of those
        # landmarks; moves by ridge least squares (lambda 1e-3) against mouthSmile_R minus AU12R (cheek and fold
        # weighted 3x) plus 3x the first-order normal change against mouthSmile_R's exact normal turn, on the
        # cheek and fold away from the lips (1.2 cm). AU12R 0.959 (ratio 1.03 -> 1.04); live joy, 3 yaws x 27
        # crops, 0.65 -> 0.87, auto rig 0.89 -> 0.96 (normal weight 1: 0.78; displacement alone, 12 pads: 0.62).
        # The 4th and 5th, 0.3 cm apart, draw the lip corner's crease and carry the corner 5 % further; with the
        # corner held still the fit read 0.76
        {"center": at("nostril_R", 0.08, 0.92, 0.65), "radius": 1.8, "move": [0.057, -0.069, 0.033]},
        {"center": at("lip_corner_R", -0.49, 0.83, 0.06), "radius": 1.2, "move": [0.039, 0.127, -0.161]},
        {"center": at("nostril_R", -0.57, 0.38, -0.52), "radius": 1.2, "move": [-0.101, 0.120, -0.028]},
        {"center": at("lip_corner_R", 0.68, -0.13, -0.18), "radius": 1.2, "move": [0.323, -0.336, 0.179]},
        {"center": at("lip_corner_R", 0.40, 0.15, -0.13), "radius": 1.2, "move": [-0.262, 0.258, -0.139]},
        {"center": at("nostril_R", -0.86, 2.18, -0.79), "radius": 1.8, "move": [-0.066, -0.003, 0.070]},
    ]},
    {"name": "buccinator_R", "type": "linear", "spread": 0.5,
     "attachment": at("lip_corner_R", -0.81, 2.04, -3.48),
     "insertion": at("lip_corner_R", -0.04, -0.62, -0.18), "angle": 24.97, "strength": 0.233},
    # no skin lines ('wrinkles: 0'): its lateral pull compressed the lower cheek into diagonal lines from the lip
    # corner to the jaw in fear (AU20 1.0), heavy on every head, which the artist's fear and real lip stretching lack
    {"name": "risorius_R", "type": "linear", "wrinkles": 0,
     "attachment": at("lip_corner_R", -5.2, -1.39, -4.49),
     "insertion": at("lip_corner_R", -0.3, -0.17, -0.86), "angle": 19.9, "strength": 0.1475},
    {"name": "depressor_anguli_R", "type": "linear", "spread": 1.5, "attachment": at("chin", -5.14, -2.7, -3.23),
     "insertion": at("lip_corner_R", -0.6, -0.38, -0.61), "angle": 16.45, "strength": 0.1301, "slide": True},
    # AU15's soft tissue (engine/deform/kinds/pads.py): the depressor anguli draws the corner down and back, and the
    # lower lip beside it with it, so the lip line stays straight and tips; ICT's mouthFrown drops the corner
    # (0.46 cm) but the lower lip half way to the midline only 0.10 cm (ours 0.24), an arch, and the skin below the
    # corner and the chin bunch forward (+0.17 / +0.07 cm; ours went 0.19 cm back) into the bulge of a sad mouth.
    # Fitted on the hand ICT rig: centres greedily (group matching pursuit) among ~250 skin vertices within 3.5 cm
    # of the lip corner, lip centres, mouth centre and chin, radius 0.8/1.2/1.8/2.5 cm, written as offsets from the
    # nearest of those landmarks; moves by ridge least squares (lambda 1e-3) against mouthFrown_R minus the
    # depressor anguli, within 3 cm of those landmarks weighted 3x. Of the 10 picked, the four on the upper lip and
    # the cheek above the corner (AU15R 0.921 -> 0.935) were dropped: they lifted the cheek beside the corner and
    # the bundled head's sadness read 0.50 with them, 0.59 without (0.61 with no pads), and the six refitted.
    # AU15R 0.874 -> 0.925 (ratio 1.15 -> 1.04; auto rig 0.867 -> 0.918, 1.22 -> 1.11); sadness read
    # (benchmarks/expression_reading.py) 0.88 -> 0.90 on the hand ICT rig, 0.75 -> 0.76 auto, 0.61 -> 0.62 on the
    # bundled head, 0.52 -> 0.63 on MakeHuman's auto rig (0.47 -> 0.44 hand, noise). No skin lines from it
    # ('wrinkles: 0'): the bunching drew creases from the corner down, which the artist's frown lacks. Not
    # calibrated (no REACH_CM entry): moves scale with the head
    {"name": "frown_pads_R", "type": "pads", "wrinkles": 0, "pads": [
        # below and lateral to the corner, and the chin beside the midline: pushed forward and up (the bulge)
        {"center": at("lip_corner_R", -0.49, -1.39, -0.45), "radius": 2.5, "move": [-0.065, -0.072, 0.078]},
        {"center": at("lip_corner_R", -1.87, -0.1, -1.3), "radius": 2.5, "move": [-0.081, 0.213, 0.252]},
        {"center": at("lip_corner_R", -0.66, -1.94, -0.77), "radius": 1.8, "move": [0.107, 0.168, 0.284]},
        {"center": at("chin", -1.72, 0.81, -0.02), "radius": 2.5, "move": [0.044, 0.111, 0.215]},
        # the lower lip between the corner and the midline: held up and forward, so the lip line arches
        {"center": at("mouth_center", -1.37, -0.41, -0.07), "radius": 1.8, "move": [0.094, 0.117, 0.109]},
        {"center": at("lip_corner_R", 0.32, -0.99, 0.26), "radius": 1.2, "move": [0.063, 0.136, 0.241]},
    ]},
    # origin on the mandible's lower border lateral to the symphysis, insertion in the lower lip
    {"name": "depressor_labii_R", "type": "linear", "spread": 1.0, "attachment": at("chin", -1.79, -1.78, -2.47),
     "insertion": at("lower_lip_center", -0.86, 0.07, -0.34), "angle": 23.85, "falloff_start": 3.64,
     "falloff_end": 7.32, "strength": 0.1765, "slide": True},
    # AU23 (lip tightener): the lips pressed flat and thinned, the lower lip and chin pushed up into the upper lip,
    # which is drawn down and back (ICT's mouthPress, the benchmark's AU23). The orbicularis-oris sphincter it
    # fired before narrowed and pushed the mouth forward into a pout (cosine 0.18 vs mouthPress, -0.57 vs
    # mouthRollLower+Upper). Fitted on the hand ICT rig: centres greedily (matching pursuit) among the skin
    # vertices within 3 cm of the lip centres, corner, mouth centre and chin, radius 0.8/1.1/1.5/2.2 cm, 16
    # picked, written as offsets from the nearest of those landmarks; moves by ridge least squares (lambda 1e-4)
    # against mouthPress_R alone. AU23 (both sides) 0.18 -> 0.874, ratio 1.52 -> 0.86; anger's mouth (AU23 0.5,
    # AU24 0.4, AU17 0.3 vs its ARKit shapes) 0.728 -> 0.911. The classifier reads pressed lips as less angry, the
    # artist's too (baked: browDown, eyeSquint, eyeWide and noseSneer alone 0.56, with the mouth 0.39): live anger,
    # mean over intensities 0.9-1.1 with the nose pads, 0.51 -> 0.39 on the hand ICT rig, 0.71 -> 0.60 auto. Not
    # calibrated (no REACH_CM entry): moves scale with the head
    {"name": "lip_press_R", "type": "pads", "pads": [
        # the lower lip, the skin below it and the chin: pushed up into the upper lip and a little forward
        {"center": at("lip_corner_R", 0.72, -1.28, 0.45), "radius": 2.2, "move": [-0.027, 0.295, 0.197]},
        {"center": at("lip_corner_R", -0.86, -2.07, -1.0), "radius": 2.2, "move": [0.042, 0.345, 0.223]},
        {"center": at("lower_lip_center", 0.23, -0.97, -0.63), "radius": 2.2, "move": [0.007, 0.167, 0.104]},
        {"center": at("lower_lip_center", -0.65, 0.28, 0.04), "radius": 1.5, "move": [-0.004, 0.131, 0.059]},
        {"center": at("chin", -1.54, 0.31, -0.16), "radius": 2.2, "move": [0.027, 0.433, 0.178]},
        {"center": at("chin", -1.66, -0.44, -2.36), "radius": 2.2, "move": [-0.018, 0.138, 0.24]},
        {"center": at("chin", 0.4, 0.01, 0.0), "radius": 2.2, "move": [-0.008, 0.149, 0.081]},
        # the lip corner and the cheek beside it: lifted a little with the lower lip, not drawn in
        {"center": at("lip_corner_R", -0.9, 1.62, -0.26), "radius": 2.2, "move": [-0.089, 0.089, 0.156]},
        {"center": at("lip_corner_R", 0.25, 0.07, -0.39), "radius": 2.2, "move": [0.032, 0.089, 0.005]},
        {"center": at("lip_corner_R", -1.87, -0.1, -1.3), "radius": 2.2, "move": [-0.086, 0.112, 0.06]},
        # the upper lip: its red drawn down and back (thinned), the skin above it forward, under the nose back
        {"center": at("upper_lip_center", -1.53, -0.24, -0.5), "radius": 1.5, "move": [0.089, -0.041, -0.11]},
        {"center": at("upper_lip_center", 0.0, -0.44, -0.06), "radius": 1.1, "move": [-0.002, -0.058, -0.092]},
        {"center": at("upper_lip_center", 0.0, 0.48, -0.27), "radius": 1.5, "move": [-0.001, -0.051, 0.065]},
        {"center": at("upper_lip_center", -1.6, 0.6, -0.82), "radius": 1.5, "move": [0.025, 0.015, 0.233]},
        {"center": at("upper_lip_center", -1.04, 2.76, -0.46), "radius": 2.2, "move": [-0.003, -0.024, -0.092]},
        {"center": at("upper_lip_center", 0.0, 2.57, 1.25), "radius": 2.2, "move": [0.002, -0.043, -0.054]},
    ]},
    {"name": "lid_upper_R", "type": "eyelid", "center": "eye_R_center", "lid": "lid_R_upper",
     "closed_at": at("lid_R_lower", 0.0, 0.1, 0.0), "radius": "eye_radius",
     "range": [-0.6, 1.0], "overshoot": 1.14, "margin": 45.45, "hold": 0.06, "reach": 24.52, "shell": 2.1,
     "width": 2.6, "objects": "LIDS"},
    # the lower lid (and the skin below it, as the palpebral orbicularis tightens) turns up and toward the
    # medial canthus: the axis is tilted from 'right' toward 'up'. Its weight's fall below the lid, though
    # smoothstepped, is steep enough to draw an arc line under the eye (AU6, AU7); spread 1 cm along the skin it
    # is gone, and the fit improves (AU6R 0.887 -> 0.893, AU7R 0.854 -> 0.870 at ratio 1.08 -> 0.94; 0.5 cm
    # left the line and gained half of that). The margin now rises 0.92x the artist's in AU7 (1.18x before), so
    # the overshoot stays (0.656 would restore the old travel)
    {"name": "lid_lower_R", "type": "eyelid", "spread": 1.0, "center": "eye_R_center", "lid": "lid_R_lower",
     "closed_at": at("lid_R_upper", 0.0, -0.1, 0.0), "radius": "eye_radius", "overshoot": 0.5,
     "margin": 40.0, "hold": 0.15, "reach": 120.0, "shell": 2.26, "width": 2.36, "axis": [1.0, -0.441, -0.063],
     "objects": "LIDS"},
]

MIDLINE: list[Spec] = [
    {"name": "procerus", "type": "linear", "spread": 1.5,
     "attachment": at("nose_bridge", 0.0, -1.2, 0.2), "insertion": at("glabella", 0.0, 0.8, 0.0),
     "angle": 35, "strength": 0.1499, "slide": True},
    # mentalis raises the chin boss and pushes the lower lip up and out; modelled as the lower half of an
    # ellipse around the mouth squeezed upward (no sideways squeeze), not as a Waters cone (see docs/fidelity.md)
    {"name": "mentalis", "type": "sphincter", "spread": 1.0, "center": "mouth_center", "width": 12.72, "height": 12.86,
     "depth": 3.44, "inner": 0.0, "strength": 0.7377, "protrude": 0.6865, "sector": [179.04, 360.99], "sideways": 0.0,
     "profile": "smooth"},
    {"name": "orbicularis_oris", "type": "sphincter", "spread": 0.5, "center": "mouth_center", "width": 8.31,
     "height": 2.3, "depth": 2.29, "inner": 0.44, "strength": 0.2878, "protrude": 0.4128},
    {"name": "lips_pucker", "type": "sphincter", "spread": 0.5, "center": "mouth_center", "width": 18.31,
     "height": 5.49, "depth": 4.73, "inner": 0.0, "strength": 0.1527, "protrude": 0.8451},
    {"name": "jaw", "type": "jaw", "pivot": "jaw_hinge", "mouth": "mouth_center", "angle": 36,
     "blend": [-1.0, 12.0], "fade": [30.0, 70.0]},
    # the lower lip's share of the jaw turn that the jaw's plane weight leaves out where the lips touch, and the
    # lower teeth, gums and tongue (engine/face/kinds/lip_part.py: told apart from the upper ones along the
    # surface and by piece, which a plane cannot do); AU25 fires it alone (lips part), AU26/27 with the jaw.
    # soft 0.8: the modiolus holds the corner between the lips, so the change from the lower lip's turn to the
    # upper lip's none is wide there (±2 cm of walk difference on ICT): the corners drop 0.48x as far as the lower
    # lip (ICT's jawOpen 0.37x; with 0.2 it was 0.63x) and the upper lip beside them dips (jawOpen: 0.7-0.8 cm), an
    # oval opening instead of a box (a corner-holding pad was tried: a ball lifts both lips, so the upper corners
    # rose into horns)
    {"name": "lips_part", "type": "lip_part", "pivot": "jaw_hinge", "mouth": "mouth_center", "angle": 36,
     "blend": [-1.0, 12.0], "fade": [30.0, 70.0], "upper": "upper_lip_center", "lower": "lower_lip_center",
     "corner": "lip_corner_R", "soft": 0.8, "reach": 1.6, "rigid": "JAW_RIGID", "split": 6.5},
]

GAZE: list[Spec] = [
    {"name": "gaze_yaw_R", "type": "gaze", "objects": "EYE_R", "center": "eye_R_center", "angle": 30,
     "range": [-1.0, 1.0]},
    {"name": "gaze_pitch_R", "type": "gaze", "objects": "EYE_R", "center": "eye_R_center", "angle": 25,
     "axis": [-1.0, 0.0, 0.0], "range": [-1.0, 1.0]},
]

# Each displacement muscle's reach at contraction 1 on ICT-FaceKit (cm), where the tables above are tuned: the
# rig scales every head's muscles to it (game/rig/calibrate.py, which also prints this table).
REACH_CM = {
    "frontalis_inner_R": 0.5889,
    "frontalis_outer_R": 0.8035,
    "corrugator_R": 0.5438,
    "orbicularis_oculi_R": 0.9231,
    "levator_nasi_R": 0.8368,
    "levator_labii_R": 0.5339,
    "zygomatic_minor_R": 0.4215,
    "zygomatic_major_R": 1.5229,
    "buccinator_R": 0.8621,
    "risorius_R": 0.9529,
    "depressor_anguli_R": 0.5630,
    "depressor_labii_R": 0.4213,
    "procerus": 0.3133,
    "mentalis": 1.0458,
    "orbicularis_oris": 0.6663,
    "lips_pucker": 0.8360,
}

LENGTHS = {"width", "height", "depth", "protrude", "falloff_start", "falloff_end", "spread"}


def mirror(value: Any) -> Any:
    if isinstance(value, str):
        return value.replace("_R_", "_L_").replace("_R", "_L") if "_R" in value else value
    if isinstance(value, dict):
        out = {k: mirror(v) for k, v in value.items()}
        if "offset" in value:
            out["offset"] = [-value["offset"][0], *value["offset"][1:]]
        if "sector" in value:  # angles from the right axis: x -> -x maps a to 180 - a
            out["sector"] = [180.0 - value["sector"][1], 180.0 - value["sector"][0]]
        if "axis" in value:
            out["axis"] = [value["axis"][0], -value["axis"][1], -value["axis"][2]]
        if "move" in value:  # a pad's move, in the scene frame
            out["move"] = [-value["move"][0], *value["move"][1:]]
        if "keep" in value:  # a half-space's kept side, in the scene frame
            out["keep"] = {"+x": "-x", "-x": "+x"}[value["keep"]]
        return out
    if isinstance(value, list):
        return [mirror(v) for v in value]
    return value


def fmt(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return value
    if isinstance(value, float | int):
        return f"{round(value, 4):g}"
    if isinstance(value, list):
        return "[" + ", ".join(fmt(v) for v in value) + "]"
    if isinstance(value, dict):
        if value.get("offset") == [0.0, 0.0, 0.0]:
            return value["at"]
        return "{" + ", ".join(f"{k}: {fmt(v)}" for k, v in value.items()) + "}"
    raise TypeError(value)


def frame_vector(values: list[float], scale: float, frame: np.ndarray | None) -> list[float]:
    """A frame vector (x right, y up, z front) in the OBJ's axes, times ``scale``."""
    v = np.asarray(values, dtype=np.float64) * scale
    if frame is not None:
        v = frame.T @ v
    return [round(float(x), 5) + 0.0 for x in v]


def scaled(spec: Spec, scale: float, groups: dict[str, list[str]], frame: np.ndarray | None = None) -> Spec:
    """One muscle for a head: offsets and lengths times ``scale``, offsets and axes turned by ``frame`` (the
    mesh's rows right, up, front; None keeps them), object groups (``LIDS``…) replaced by the head's objects."""
    out: Spec = {}
    for key, value in spec.items():
        if key == "pads":  # centres turn with the OBJ's axes; moves are in the scene frame, so they only scale
            value = [{"center": {"at": p["center"]["at"], "offset": frame_vector(p["center"]["offset"], scale, frame)},
                      "radius": p["radius"] * scale, "move": frame_vector(p["move"], scale, None)} for p in value]
        elif key == "half_space":  # its point turns with the OBJ's axes; 'keep' is in the scene frame
            point = value["point"]
            value = {"point": {"at": point["at"], "offset": frame_vector(point["offset"], scale, frame)},
                     "keep": value["keep"], "blend": value["blend"] * scale}
        elif isinstance(value, dict) and "offset" in value:
            value = {"at": value["at"], "offset": frame_vector(value["offset"], scale, frame)}
        elif isinstance(value, list) and value and isinstance(value[0], dict):
            value = [{"at": v["at"], "offset": frame_vector(v["offset"], scale, frame)} for v in value]
        elif key == "axis":
            value = frame_vector(value, 1.0, frame)
        elif key in LENGTHS and not (spec["type"] == "sheet" and key.startswith("falloff")):
            value = value * scale  # (a sheet's falloff is a fraction of each fibre's length)
        elif isinstance(value, str) and value in groups:
            if not groups[value]:
                continue
            value = groups[value]
        out[key] = value
    return out


def right_name(name: str) -> str:
    """The right-side (table) name of a muscle: the inverse of ``mirror`` on names."""
    return name[:-2] + "_R" if name.endswith("_L") else name


def rig(scale: float, groups: dict[str, list[str]], gaze: bool, frame: np.ndarray | None = None,
        gains: dict[str, float] | None = None) -> list[Spec]:
    """The muscles for a head; ``gains`` (game.rig.calibrate) multiply named muscles' strength and push, and a
    lower lid's angle (its overshoot)."""
    out = []
    for spec in SIDED:
        out.append(scaled(spec, scale, groups, frame))
        left = dict(groups)
        left["EYE_R"] = groups.get("EYE_L", [])
        out.append(scaled(mirror(spec), scale, left, frame))
    out += [scaled(spec, scale, groups, frame) for spec in MIDLINE]
    if gaze:
        for spec in GAZE:
            out.append(scaled(spec, scale, groups, frame))
            out.append(scaled(mirror(spec) | {"objects": "EYE_L"}, scale, groups, frame))
    for spec in out:
        gain = (gains or {}).get(spec["name"])
        if gain is not None:
            for key in ("strength", "protrude", "overshoot"):
                if key in spec:
                    spec[key] = spec[key] * gain
    return out


def to_yaml(specs: list[Spec]) -> str:
    lines = ["muscles:"]
    for spec in specs:
        items = list(spec.items())
        lines.append(f"  - {items[0][0]}: {fmt(items[0][1])}")
        for k, v in items[1:]:
            lines += [f"    {k}:", *(f"      - {fmt(p)}" for p in v)] if k == "pads" else [f"    {k}: {fmt(v)}"]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scale", type=float, default=1.0, help="mesh units per cm (0.1 for decimetres)")
    ap.add_argument("--lids", default="", help="objects forming the eyelids, comma separated")
    ap.add_argument("--eyes", default="", help="right eye objects;left eye objects (each comma separated)")
    ap.add_argument("--jaw-rigid", default="", help="objects that follow the jaw rigidly (lower teeth, tongue)")
    ap.add_argument("--alias", default="", help="landmark renames OLD=NEW,... for heads that name points otherwise")
    args = ap.parse_args(argv)

    def names(text: str) -> list[str]:
        return [t for t in text.split(",") if t]

    eyes = args.eyes.split(";") if args.eyes else ["", ""]
    groups = {"LIDS": names(args.lids), "JAW_RIGID": names(args.jaw_rigid), "EYE_R": names(eyes[0]),
              "EYE_L": names(eyes[1])}
    text = to_yaml(rig(args.scale, groups, bool(args.eyes)))
    for pair in names(args.alias):
        old, new = pair.split("=")
        text = re.sub(rf"\b{re.escape(old)}\b", new, text)
    print(text, end="")


if __name__ == "__main__":
    main()
