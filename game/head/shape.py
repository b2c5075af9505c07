"""The head's implicit shape: anatomical key points derived from HeadParams and the skin's signed field.

Axes: +Y up, +Z front, +X the head's left; centimetres; origin between the ears at eye height.
Bilateral features are modelled for the left side and evaluated on |x|, which keeps the head symmetric.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from game.head import sdf
from game.head.params import HeadParams

Array = np.ndarray
Vec = tuple[float, float, float]

# Rays for the skin start at this point; every skin vertex is RAY_CENTRE + r * direction, which makes the
# skin star-shaped about it (the validity checks rely on that: no fold can hide behind another).
RAY_CENTRE = np.array([0.0, -1.5, -0.5])


@dataclass(frozen=True)
class Anatomy:
    """Key points of one parameter set (left side where bilateral; mirror x for the right)."""

    p: HeadParams
    eye: Vec  # left eyeball centre
    eye_radius: float
    lid_radius: float  # radius of the lid shell around the eyeball centre
    mouth: Vec  # stomion (centre of the lip line)
    mouth_half_width: float
    nose_tip: Vec
    nasion: Vec
    subnasale: Vec
    chin: Vec
    gonion: Vec  # left jaw angle
    tmj: Vec  # left temporomandibular joint
    ear: Vec  # centre of the left ear
    neck_centre_z: float
    neck_front_y: float  # where the neck tube leaves the jaw at the front
    neck_back_y: float
    neck_bottom_y: float


def anatomy(p: HeadParams) -> Anatomy:
    lf = p.lower_face
    eye = (p.eye_separation / 2.0, 0.0, 7.25 - p.eye_depth - (p.eye_size - 1.2) * 0.6)
    tip_z = 8.55 + 2.15 * p.nose_projection
    tip_y = -4.2 * p.nose_length
    mouth_y = -7.35 * lf
    neck_front_y = -12.2 * lf
    return Anatomy(
        p=p,
        eye=eye,
        eye_radius=p.eye_size,
        lid_radius=p.eye_size + 0.28,
        mouth=(0.0, mouth_y, 9.35 + 0.5 * (p.lip_fullness - 1.0)),
        mouth_half_width=p.mouth_width / 2.0,
        nose_tip=(0.0, tip_y, tip_z + 0.8),
        nasion=(0.0, 0.55, 8.5),
        subnasale=(0.0, tip_y - 1.3 * p.nose_length, 9.15),
        chin=(0.0, -10.4 * lf, 8.7 + p.chin_projection),
        gonion=(p.jaw_width / 2.0, -8.2 * lf, 0.3),
        tmj=(min(5.3, p.head_width * 0.345), -1.3, 0.4),
        ear=(p.head_width * 0.47, -0.9, -1.1),
        neck_centre_z=-1.3,
        neck_front_y=neck_front_y,
        neck_back_y=-8.6,
        neck_bottom_y=neck_front_y - p.neck_length,
    )


class HeadField:
    """Signed field of the skin: negative inside. Call with (N, 3) points."""

    def __init__(self, params: HeadParams) -> None:
        self.params = params
        self.a = anatomy(params)

    def _bend(self, pts: Array) -> Array:
        """Lip space: z bent back toward the mouth corners so the lips follow the teeth arch."""
        hw = self.a.mouth_half_width
        return np.column_stack([pts[:, 0], pts[:, 1], pts[:, 2] + 0.16 * pts[:, 0] ** 2 * (2.5 / hw) ** 2])

    def lips(self, pts: Array) -> tuple[Array, Array]:
        """Distances to the upper and lower lip bodies (the texture paints the vermilion from these)."""
        p, a = self.params, self.a
        lf, lfull, hw = p.lower_face, p.lip_fullness, a.mouth_half_width
        mx, my, mz = a.mouth
        bend = self._bend(pts)
        upper = sdf.ellipsoid(bend, (0.0, my + 0.38 * lf, mz - 0.6), (hw * 0.98, 0.5 * lfull, 0.55 + 0.12 * lfull))
        lower = sdf.ellipsoid(bend, (0.0, my - 0.5 * lf, mz - 0.72), (hw * 0.86, 0.58 * lfull, 0.6 + 0.14 * lfull))
        return upper, lower

    def __call__(self, pts: Array) -> Array:
        p, a = self.params, self.a
        x, y, z = pts[:, 0], pts[:, 1], pts[:, 2]
        m = np.column_stack([np.abs(x), y, z])  # mirrored: bilateral features live at +x
        lf = p.lower_face

        # Cranium: an ellipsoid whose front is widened/narrowed (forehead width) and sheared back above the
        # brows (forehead slope), so the forehead can be upright or sloping without moving the face.
        front = sdf.smoothstep(-3.0, 7.0, z)
        cz = 8.9 - p.head_length / 2.0
        c = np.column_stack([x / (1.0 + (p.forehead_width - 1.0) * front), y,
                             z + 0.13 * p.forehead_slope * np.maximum(y - 1.0, 0.0) * front])
        top = p.crown_height
        cy = 1.6
        d = sdf.ellipsoid(c, (0.0, cy, cz), (p.head_width / 2.0, top - cy, p.head_length / 2.0))

        # Neck: an elliptic column, blended wide so nape and throat flow into skull and jaw.
        nz = a.neck_centre_z
        nr = p.neck_width / 2.0
        q = np.column_stack([x / nr, (z - nz - 0.06 * (y + 12.0)) / (nr * 0.93)])
        neck = (np.sqrt(np.einsum("ij,ij->i", q, q)) - 1.0) * nr
        neck = np.maximum(neck, y - 0.0)  # column ends inside the skull
        d = sdf.smin(d, neck, 3.0)

        # Face mass below the brows and the mandible.
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, -3.2 * lf, 2.3), (6.5, 6.2 * lf, 6.4)), 1.5)
        gx, gy, gz = a.gonion
        chin_x = 1.9 * p.chin_width
        ment = (chin_x, a.chin[1] - 0.3 * lf, a.chin[2] - 1.7)
        jaw = sdf.round_cone(m, (gx - 0.9, gy, gz), ment, 1.1, 1.25)
        ramus = sdf.round_cone(m, (gx - 0.8, gy + 0.4, gz), (a.tmj[0] - 0.6, a.tmj[1], a.tmj[2] + 0.3), 1.1, 0.9)
        d = sdf.smin(d, sdf.smin(jaw, ramus, 1.0), 2.2)
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, a.chin[1] + 0.25 * lf, a.chin[2] - 1.75),
                                      (2.4 * p.chin_width, 1.55 * lf, 1.8)), 1.3)
        # muzzle: the convexity of the teeth arches under the lips
        mx, my, mz = a.mouth
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, my + 0.6 * lf, mz - 3.6),
                                      (3.3 * a.mouth_half_width / 2.5, 3.3 * lf, 3.7)), 1.6)

        # Cheekbones (malar eminence) and soft cheeks.
        cb = p.cheekbones
        d = sdf.smin(d, sdf.ellipsoid(m, (4.35, -1.7, 5.9 + 0.5 * (cb - 1.0)), (1.9, 1.15, 1.6)), 1.1 * cb + 0.3)
        d = sdf.smin(d, sdf.round_cone(m, (4.7, -1.7, 5.0), (6.3, -1.4, 1.2), 0.75, 0.7), 1.0)
        cf = p.cheek_fullness
        d = sdf.smin(d, sdf.ellipsoid(m, (3.6, -5.2 * lf, 5.3 + 0.4 * (cf - 1.0)), (2.3, 2.4 * lf, 2.2 * cf)), 1.6)

        # Temples: a shallow hollow behind the outer brow.
        d = sdf.ssub(d, sdf.ellipsoid(m, (p.head_width * 0.5 * p.forehead_width - 0.2, 1.6, 4.0),
                                      (0.9, 1.9, 2.0)), 1.4)

        # Brow ridge and glabella above the eyes.
        ex, ey, ez = a.eye
        br = p.brow_ridge
        brow = sdf.ellipsoid(m, (ex - 0.35, 1.55, ez + 0.5 + 0.3 * br), (2.2, 0.85, 1.5))
        d = sdf.smin(d, brow, 1.0)
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, 1.3, 8.2 + 0.25 * br), (1.6, 1.1, 0.9)), 1.0)

        # Eye sockets, then the lid shell: a sphere around the eyeball so a rotation about the eye centre
        # slides the lids over the eye.
        d = sdf.ssub(d, sdf.ellipsoid(m, (ex + 0.05, ey + 0.05, ez + 1.35), (1.85, 1.4, 1.25)), 0.9)
        d = sdf.smin(d, sdf.sphere(m, np.array(a.eye), a.lid_radius), 0.45)

        # Nose: bridge, tip, wings, columella; nostrils carved from below.
        tx, ty, tz = a.nose_tip
        nw = p.nose_width
        tz -= 0.8
        bridge = sdf.round_cone(np.column_stack([x * 1.25, y, z]), a.nasion, (0.0, ty + 0.3, tz - 0.1), 0.55, 0.8)
        d = sdf.smin(d, bridge, 0.7)
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, ty, tz), (0.95, 0.85, 0.82)), 0.5)
        alar_y = ty - 0.65 * p.nose_length
        d = sdf.smin(d, sdf.ellipsoid(m, (1.3 * nw, alar_y, tz - 1.3), (0.72, 0.62, 0.9)), 0.55)
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, alar_y - 0.05, tz - 1.5), (1.3 * nw, 0.55, 1.3)), 0.5)
        d = sdf.ssub(d, sdf.ellipsoid(m, (0.62 * nw, alar_y - 0.42, tz - 0.75), (0.38 * nw, 0.2, 0.55)), 0.25)

        # Lips: bent ellipsoids following the teeth arch, split by a groove along the lip line.
        hw = a.mouth_half_width
        bend = self._bend(pts)
        upper, lower = self.lips(pts)
        d = sdf.smin(d, upper, 0.4)
        d = sdf.smin(d, lower, 0.4)
        d = sdf.ssub(d, sdf.ellipsoid(bend, (0.0, my, mz), (hw * 1.02, 0.1, 1.3)), 0.18)
        # philtrum groove and the fold between lower lip and chin
        d = sdf.ssub(d, sdf.ellipsoid(pts, (0.0, my + 1.25 * lf, mz - 0.1), (0.28, 0.6 * lf, 0.2)), 0.3)
        d = sdf.ssub(d, sdf.ellipsoid(bend, (0.0, my - 1.45 * lf, mz - 0.35), (1.7, 0.35, 0.45)), 0.5)

        # Ears: a flattened shell tilted back, with the bowl (concha) pressed in.
        es = p.ear_size
        ecx, ecy, ecz = a.ear
        er = np.column_stack([m[:, 0] - ecx, m[:, 1] - ecy, m[:, 2] - ecz])
        tilt = np.radians(14.0)
        ry = er[:, 1] * np.cos(tilt) + er[:, 2] * np.sin(tilt)
        rz = -er[:, 1] * np.sin(tilt) + er[:, 2] * np.cos(tilt)
        flare = er[:, 0] - 0.35 * (rz + 1.0)  # back edge stands away from the skull
        el = np.column_stack([flare, ry, rz])
        pinna = sdf.ellipsoid(el, (0.35, 0.0, 0.0), (0.55, 3.1 * es, 1.75 * es))
        d = sdf.smin(d, pinna, 0.5)
        d = sdf.ssub(d, sdf.ellipsoid(el, (0.95, -0.45 * es, 0.15), (0.45, 1.2 * es, 0.8 * es)), 0.35)
        d = sdf.ssub(d, sdf.ellipsoid(el, (0.95, 1.35 * es, -0.05), (0.3, 0.7 * es, 0.85 * es)), 0.3)
        return d
