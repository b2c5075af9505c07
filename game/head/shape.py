"""The head's implicit shape: anatomical key points derived from HeadParams and the skin's signed field.

Axes: +Y up, +Z front, +X the head's left; centimetres; origin between the ears at eye height.
Bilateral features are modelled for the left side and evaluated on |x|, which keeps the head symmetric.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from engine.core.numeric import ramp
from game.head import sdf
from game.head.params import HeadParams

Array = np.ndarray
Vec = tuple[float, float, float]

# Rays for the skin start at this point; every skin vertex is RAY_CENTRE + r * direction, which makes the
# skin star-shaped about it (the validity checks rely on that: no fold can hide behind another).
RAY_CENTRE = np.array([0.0, -1.5, -0.5])
# z of the forehead's front at the widest part of the cranium (the skull is placed from it)
SKULL_FRONT = 9.6
# the lip line curves up toward the mouth corners by this much per cm² (at the default half width): a straight
# line with corner pockets read as corners turned down, i.e. a sad neutral face
LIP_UPTURN = 0.018
# The ears are separate parts set into the skull (see HeadField.ear): tilt of the ear back from vertical, and
# the shear that makes its back rim stand away from the head (cm per cm toward the back)
EAR_TILT = np.radians(14.0)
EAR_FLARE = 0.3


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
    tip_z = 9.0 + 2.15 * p.nose_projection
    tip_y = -3.8 * p.nose_length
    mouth_y = -7.05 * lf
    neck_front_y = -12.6 * lf
    return Anatomy(
        p=p,
        eye=eye,
        eye_radius=p.eye_size,
        lid_radius=p.eye_size + 0.28,
        mouth=(0.0, mouth_y, 10.3 + 0.5 * (p.lip_fullness - 1.0)),
        mouth_half_width=p.mouth_width / 2.0,
        nose_tip=(0.0, tip_y, tip_z + 0.8),
        nasion=(0.0, 0.55, 8.5),
        subnasale=(0.0, tip_y - 1.15 * p.nose_length, 10.4),
        chin=(0.0, -10.7 * lf, 9.7 + p.chin_projection),
        gonion=(p.jaw_width / 2.0, -8.2 * lf, 0.8),
        tmj=(min(5.3, p.head_width * 0.345), -1.3, 0.9),
        ear=(p.head_width * 0.47, -1.5, -0.6),  # x is replaced by HeadField from the skull's side
        neck_centre_z=-0.9,
        neck_front_y=neck_front_y,
        neck_back_y=-8.6,
        neck_bottom_y=neck_front_y - p.neck_length,
    )


class HeadField:
    """Signed field of the skin: negative inside. Call with (N, 3) points."""

    def __init__(self, params: HeadParams) -> None:
        self.params = params
        self.a = anatomy(params)
        # the ears are set into the skull where it actually is (the skin field has no ears, so this is the
        # skull's side at the ear's height), whatever the head's width and the face's parameters; the ear
        # frame's shear buries its front edge and lets the back rim stand free
        _, ey, ez = self.a.ear
        xs = np.linspace(3.0, 11.0, 1601)
        outside = self(np.column_stack([xs, np.full_like(xs, ey), np.full_like(xs, ez)])) > 0.0
        self.a = replace(self.a, ear=(float(xs[np.argmax(outside)]), ey, ez))

    def bounds(self) -> tuple[Array, Array]:
        """A box that holds the whole skin above the neck cut with a wide margin (ray marching starts on it)."""
        p, a = self.params, self.a
        half_x = p.head_width / 2.0 * max(1.0, p.forehead_width) + 2.0  # the ears are separate parts
        top = p.crown_height + 2.0
        front = a.nose_tip[2] + 2.5
        back = SKULL_FRONT - p.head_length - 2.5
        bottom = a.neck_bottom_y - 4.0
        return np.array([-half_x, bottom, back]), np.array([half_x, top, front])

    def _bend(self, pts: Array) -> Array:
        """Lip space: z bent back toward the mouth corners so the lips follow the teeth arch."""
        hw = self.a.mouth_half_width
        k = (2.5 / hw) ** 2
        return np.column_stack([pts[:, 0], pts[:, 1] - LIP_UPTURN * pts[:, 0] ** 2 * k,
                                pts[:, 2] + 0.16 * pts[:, 0] ** 2 * k])

    def lips(self, pts: Array) -> tuple[Array, Array]:
        """Distances to the upper and lower lip bodies (the texture paints the vermilion from these)."""
        # both bodies end at the mouth corners (skin.CORNER_FRACTION of the half width): where they ran past
        # them the valley between them read as a crease continuing the lip line onto the cheek
        p, a = self.params, self.a
        lf, lfull, hw = p.lower_face, p.lip_fullness, a.mouth_half_width
        mx, my, mz = a.mouth
        bend = self._bend(pts)
        upper = sdf.ellipsoid(
            bend, (0.0, my + 0.45 * lf, mz - 0.5), (hw * 0.97, 0.55 * lfull, 0.74 + 0.2 * lfull)
        )
        lower = sdf.ellipsoid(
            bend, (0.0, my - 0.6 * lf, mz - 0.9), (hw * 0.88, 0.58 * lfull, 0.82 + 0.22 * lfull)
        )
        return upper, lower

    def lip_line(self, pts: Array) -> Array:
        """Distance to the groove between the lips (a thin slot following the teeth arch)."""
        _, my, mz = self.a.mouth
        return sdf.slot(self._bend(pts), (0.0, my, mz), self.a.mouth_half_width * 0.92, 1.1, 0.1)

    def nostrils(self, pts: Array) -> Array:
        """Distance to the nostril cavities: teardrops pointing along the rays toward RAY_CENTRE, so the
        star-shaped skin can follow them in (the rays see the nose's underside from below and in front)."""
        p, a = self.params, self.a
        nw = p.nose_width
        ty, tz = a.nose_tip[1], a.nose_tip[2] - 0.8
        nos = np.array([0.46 * nw, ty - 0.62 * p.nose_length - 0.4, tz - 1.25])
        u = (RAY_CENTRE - nos) / np.linalg.norm(RAY_CENTRE - nos)
        u[0] = 0.0
        nq = np.column_stack([(np.abs(pts[:, 0]) - nos[0]) * 1.45 + nos[0], pts[:, 1], pts[:, 2]])
        return sdf.round_cone(nq, tuple(nos - 0.3 * u), tuple(nos + 0.6 * u), 0.19, 0.12)

    def ala(self, m: Array) -> Array:
        """Distance to the left nostril wing (mirrored points; the texture shades its crease from it)."""
        p, (_, ty, tz) = self.params, self.a.nose_tip
        centre = (1.05 * p.nose_width, ty - 0.62 * p.nose_length, tz - 0.8 - 1.3)
        return sdf.ellipsoid(m, centre, (0.55 * p.nose_width, 0.5, 0.72))

    def lid_crease(self, m: Array) -> Array:
        """Distance to the groove of the upper-lid crease (mirrored points; the texture shades it too): a thin
        tube lying on the lid shell along an arch above the lid margin, thinning toward the eye's corners."""
        ex, ey, ez = self.a.eye
        v = m - np.array([ex + 0.1, ey, ez])
        u = v[:, 0] / 1.5
        arch = np.sqrt(np.clip(1.0 - u * u, 0.0, 1.0))
        height = 0.3 + 0.6 * arch
        radial = np.sqrt(np.einsum("ij,ij->i", v, v)) - (self.a.lid_radius + 0.04)
        tube = np.hypot(v[:, 1] - height, radial) - (0.13 * arch - 0.03)  # fades out before the corners
        # nothing past the corners or behind the eye
        return tube + 2.0 * np.maximum(np.abs(u) - 1.0, 0.0) + 2.0 * np.maximum(0.3 - v[:, 2], 0.0)

    def ear_frame(self, m: Array) -> Array:
        """Mirrored points in the left ear's frame: x out of the ear's plane (sheared so the back rim stands
        away from the skull), y up the ear (tilted back), z toward the face."""
        ecx, ecy, ecz = self.a.ear
        er = m - np.array([ecx, ecy, ecz])
        ry = er[:, 1] * np.cos(EAR_TILT) - er[:, 2] * np.sin(EAR_TILT)
        rz = er[:, 1] * np.sin(EAR_TILT) + er[:, 2] * np.cos(EAR_TILT)
        return np.column_stack([er[:, 0] - EAR_FLARE * (1.0 - rz), ry, rz])

    def ear_from_frame(self, el: Array) -> Array:
        """The inverse of ear_frame (points of the left ear)."""
        ry, rz = el[:, 1], el[:, 2]
        er = np.column_stack(
            [
                el[:, 0] + EAR_FLARE * (1.0 - rz),
                ry * np.cos(EAR_TILT) + rz * np.sin(EAR_TILT),
                -ry * np.sin(EAR_TILT) + rz * np.cos(EAR_TILT),
            ]
        )
        return er + np.array(self.a.ear)

    def ear(self, pts: Array) -> Array:
        """Signed distance of the left ear (pinna) alone: a flattened shell with the helix rolled along its
        rim, the bowl (concha) and the groove inside the helix (scapha) pressed in, the antihelix ridge
        between them and the tragus flap in front of the bowl. Evaluated on |x|, so it serves both ears."""
        es = self.params.ear_size
        el = self.ear_frame(np.column_stack([np.abs(pts[:, 0]), pts[:, 1], pts[:, 2]]))
        pinna = sdf.ellipsoid(el, (0.1, 0.1 * es, 0.0), (0.5, 3.0 * es, 1.6 * es))
        # helix: a tube rolled along the shell's rim (stops at the lobe, which stays a soft pad)
        rim_q = np.column_stack([(el[:, 1] - 0.1 * es) / (2.85 * es), el[:, 2] / (1.45 * es)])
        rim_r = np.sqrt(np.einsum("ij,ij->i", rim_q, rim_q))
        rim_d = (rim_r - 1.0) * 1.5 * es
        # the rim fades out toward the lobe (a hard stop would notch the outline there)
        lobe = 1.0 - ramp(el[:, 1], -2.0 * es, -1.0 * es)
        helix = np.sqrt(rim_d**2 + (el[:, 0] - 0.42) ** 2) - 0.27 * es + 0.6 * lobe
        d = sdf.smin(pinna, helix, 0.25)
        d = sdf.ssub(d, sdf.ellipsoid(el, (0.72, -0.35 * es, 0.3 * es), (0.42, 0.95 * es, 0.65 * es)), 0.35)
        d = sdf.ssub(d, sdf.ellipsoid(el, (0.7, 1.35 * es, -0.15 * es), (0.2, 1.0 * es, 0.75 * es)), 0.25)
        # antihelix: a ridge rising from behind the bowl, parallel to the helix, that forks at the top into
        # an upper limb toward the rim and a lower one running forward over the bowl
        stem = ((0.4, -1.15 * es, -0.45 * es), (0.45, -0.2 * es, -0.6 * es), (0.45, 0.7 * es, -0.4 * es))
        ridge = sdf.smin(
            sdf.round_cone(el, stem[0], stem[1], 0.24, 0.24),
            sdf.round_cone(el, stem[1], stem[2], 0.24, 0.22),
            0.3,
        )
        ridge = sdf.smin(ridge, sdf.round_cone(el, stem[2], (0.4, 1.8 * es, -0.3 * es), 0.2, 0.15), 0.3)
        ridge = sdf.smin(ridge, sdf.round_cone(el, stem[2], (0.4, 0.8 * es, 0.55 * es), 0.2, 0.15), 0.3)
        d = sdf.smin(d, ridge, 0.35)
        return sdf.smin(d, sdf.ellipsoid(el, (0.35, -0.55 * es, 1.25 * es), (0.3, 0.42 * es, 0.28)), 0.3)

    def __call__(self, pts: Array) -> Array:
        p, a = self.params, self.a
        x, y, z = pts[:, 0], pts[:, 1], pts[:, 2]
        m = np.column_stack([np.abs(x), y, z])  # mirrored: bilateral features live at +x
        lf = p.lower_face

        # Cranium: an ellipsoid whose front is widened/narrowed (forehead width) and sheared back above the
        # brows (forehead slope), so the forehead can be upright or sloping without moving the face.
        front = ramp(z, -3.0, 7.0)
        cz = SKULL_FRONT - p.head_length / 2.0
        # (the vault also leans back above the brows: the crown sits behind the ears, as ICT's does)
        c = np.column_stack(
            [
                x / (1.0 + (p.forehead_width - 1.0) * front),
                y,
                z + 0.13 * p.forehead_slope * np.maximum(y - 1.0, 0.0) * front + 0.1 * np.maximum(y - 5.0, 0.0),
            ]
        )
        top = p.crown_height
        cy = 2.6  # widest at the parietals, well above the eyes (a lower centre gives an egg-shaped head)
        # squared-off front outline: an ellipsoid's sides fall in too early above the temples and the head
        # then reads as a narrow egg
        d = sdf.squircle_ellipsoid(c, (0.0, cy, cz), (p.head_width / 2.0, top - cy, p.head_length / 2.0), 2.25)

        # Neck: an elliptic column, blended wide so nape and throat flow into skull and jaw.
        nz = a.neck_centre_z
        nr = p.neck_width / 2.0
        # widening toward the neck cut, most at the back and sides (trapezius): a straight column reads as
        # a mannequin's neck
        base = ramp(y, a.neck_front_y - 1.0, a.neck_bottom_y)
        along = z - nz - 0.16 * (y + 12.0)
        back = along < 0.0
        q = np.column_stack(
            [x / (nr * (1.0 + 0.12 * base)), along / (nr * 0.9 * (1.0 + np.where(back, 0.14, 0.04) * base))]
        )
        neck = (np.sqrt(np.einsum("ij,ij->i", q, q)) - 1.0) * nr
        neck = np.maximum(neck, y - 0.0)  # column ends inside the skull
        # sternocleidomastoids: from behind the ear down and forward to the sternum, a hint of the V
        scm_end = (0.13 * nr, a.neck_bottom_y + 0.5, nz + 0.16 * (a.neck_bottom_y + 12.0) + 0.8 * nr)
        scm = sdf.round_cone(m, (0.42 * nr, -3.2, -1.9), scm_end, 1.05, 0.75)
        neck = sdf.smin(neck, scm, 1.2)
        # the larynx (Adam's apple) under the chin
        larynx_y = a.neck_front_y - 2.2
        larynx_z = nz + 0.16 * (larynx_y + 12.0) + 0.9 * nr - 0.45
        neck = sdf.smin(neck, sdf.ellipsoid(pts, (0.0, larynx_y, larynx_z), (0.75, 1.0, 0.6)), 0.7)
        d = sdf.smin(d, neck, 3.0)

        # Face mass below the brows and the mandible.
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, -3.0 * lf, 2.8), (6.75, 6.2 * lf, 6.4)), 1.8)
        gx, gy, gz = a.gonion
        chin_x = 1.5 * p.chin_width
        ment = (chin_x, a.chin[1] + 0.3 * lf, a.chin[2] - 2.0)
        jaw = sdf.round_cone(m, (gx - 0.7, gy + 0.2, gz), ment, 0.85, 0.9)
        ramus = sdf.round_cone(
            m, (gx - 0.8, gy + 0.4, gz), (a.tmj[0] - 0.6, a.tmj[1], a.tmj[2] + 0.3), 1.1, 0.9
        )
        d = sdf.smin(d, sdf.smin(jaw, ramus, 1.0), 2.6)
        # the mandible's body in front of the masseter: a face is broad in front down to the chin, where a
        # bare jaw cone from gonion to chin makes a V-shaped lower face
        d = sdf.smin(
            d, sdf.ellipsoid(m, (2.7 * p.chin_width, a.chin[1] + 1.2 * lf, a.chin[2] - 3.9), (1.9, 1.5 * lf, 2.3)), 1.6
        )
        d = sdf.smin(
            d,
            sdf.ellipsoid(
                pts, (0.0, a.chin[1] + 0.35 * lf, a.chin[2] - 1.7), (2.2 * p.chin_width, 1.5 * lf, 1.75)
            ),
            2.0,
        )
        # muzzle: the convexity of the teeth arches under the lips
        mx, my, mz = a.mouth
        d = sdf.smin(
            d,
            sdf.ellipsoid(
                pts, (0.0, my + 0.3 * lf, mz - 3.85), (4.1 * a.mouth_half_width / 2.5, 3.3 * lf, 3.4)
            ),
            1.6,
        )
        # the skin of the upper lip, sloping forward from under the nose to the red lip
        _, sy, sz = a.subnasale
        # (flattened across: a round tube stood out as a ridge down the middle of the lip)
        lip_skin = sdf.round_cone(
            np.column_stack([x * 0.5, y, z]), (0.0, sy - 0.2, sz - 1.1), (0.0, my + 0.8 * lf, mz - 0.8), 1.1, 1.0
        )
        d = sdf.smin(d, lip_skin, 0.8)

        # Cheekbones (malar eminence) and soft cheeks.
        cb = p.cheekbones
        d = sdf.smin(
            d, sdf.ellipsoid(m, (4.35, -1.75, 5.35 + 0.5 * (cb - 1.0)), (2.0, 1.25, 1.6)), 1.3 * cb + 0.4
        )
        d = sdf.smin(d, sdf.round_cone(m, (4.9, -1.7, 4.9), (6.55, -1.4, 1.2), 0.6, 0.5), 1.4)
        cf = p.cheek_fullness
        d = sdf.smin(
            d, sdf.ellipsoid(m, (3.3, -3.9 * lf, 5.8 + 0.4 * (cf - 1.0)), (2.35, 2.3 * lf, 2.5 * cf)), 2.0
        )

        # buccal fat: fills the hollow between cheekbone and jaw (without it the face reads gaunt)
        d = sdf.smin(d, sdf.ellipsoid(m, (4.3, -6.4 * lf, 4.2), (1.5, 2.4 * lf, 2.6 * cf)), 1.8)

        # Temples: a shallow hollow behind the outer brow.
        d = sdf.ssub(
            d, sdf.ellipsoid(m, (p.head_width * 0.5 * p.forehead_width + 0.05, 1.6, 4.4), (0.9, 1.9, 2.0)), 1.4
        )

        # Brow ridge and glabella above the eyes.
        ex, ey, ez = a.eye
        br = p.brow_ridge
        brow = sdf.ellipsoid(m, (ex - 0.35, 1.65, ez + 0.5 + 0.3 * br), (2.2, 0.85, 1.5))
        d = sdf.smin(d, brow, 1.0)
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, 1.3, 8.55 + 0.25 * br), (1.6, 1.1, 0.9)), 1.0)

        # Eye sockets, then the lid shell: a sphere around the eyeball so a rotation about the eye centre
        # slides the lids over the eye.
        # (a shallow socket and a wide lid blend: a deep socket makes the lids read as rings)
        d = sdf.ssub(d, sdf.ellipsoid(m, (ex + 0.05, ey + 0.25, ez + 1.45), (1.8, 1.2, 1.1)), 0.9)
        d = sdf.smin(d, sdf.sphere(m, np.array(a.eye), a.lid_radius), 0.75)
        d = sdf.smin(d, sdf.ellipsoid(m, (ex - 0.1, ey - 1.4, ez + 0.45), (1.35, 0.7, 0.8)), 0.8)
        d = sdf.smin(d, sdf.ellipsoid(m, (ex + 0.05, ey + 1.0, ez + 0.55), (1.6, 0.45, 0.85)), 0.6)
        # upper-lid crease: a soft groove where the lid skin folds under the brow fat (without it the lid is
        # one smooth ring around the eye and the eye stares)
        d = sdf.ssub(d, self.lid_crease(m), 0.15)

        # Nose: a narrow bridge widening to the tip, a two-lobed tip, alar wings set off from the cheek by
        # their crease, a columella, and nostrils carved as real openings.
        tx, ty, tz = a.nose_tip
        nw = p.nose_width
        tz -= 0.8
        # the bridge's cross-section widens toward the face (a wedge, not a tube): sloped sides face the
        # rays from RAY_CENTRE, vertical sides would be seen edge-on and meshed with slivers
        tn = np.clip((a.nasion[1] - y) / (a.nasion[1] - ty), 0.0, 1.0)
        dorsum_z = a.nasion[2] + tn * (tz - a.nasion[2])
        widen = 1.0 + 0.6 * np.clip(dorsum_z - z, 0.0, 3.0)
        bridge = sdf.round_cone(
            np.column_stack([x * 1.3 / widen, y, z]),
            (0.0, a.nasion[1], a.nasion[2] - 0.3),
            (0.0, ty + 0.45, tz - 0.3),
            0.55,
            0.75,
        )
        d = sdf.smin(d, bridge, 1.0)
        # the nose's side walls down to the cheeks: without them the tip stood free in front of the face
        # at the top of the wings, and rays passing beside it met the face far behind (a step in the mesh)
        # (widening less than the bridge toward the face, so the wings still stand out beside them)
        wall_widen = 1.0 + 0.6 * np.clip(dorsum_z - z, 0.0, 1.5)
        wall = sdf.round_cone(
            np.column_stack([x * 1.5 / wall_widen, y, z]),
            (0.0, a.nasion[1] - 0.8, a.nasion[2] - 1.0),
            (0.0, ty + 0.25, tz - 1.1),
            0.7,
            0.8,
        )
        d = sdf.smin(d, wall, 0.65)
        d = sdf.smin(d, sdf.ellipsoid(m, (0.28, ty + 0.12, tz - 0.05), (0.62, 0.62, 0.72)), 0.5)
        alar_y = ty - 0.62 * p.nose_length
        d = sdf.smin(d, self.ala(m), 0.7)
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, alar_y - 0.05, tz - 1.55), (1.0 * nw, 0.45, 1.1)), 0.6)
        # (no carved alar-facial groove: the rays cannot see under the wing's overhang, so any groove there
        # meshed as stretched slivers on top of the wing; the texture shades the crease instead)
        # nostrils: teardrop cavities pointing along the rays toward RAY_CENTRE, so the star-shaped skin can
        # follow them in (the rays see the nose's underside from below and front)
        d = sdf.ssub(d, self.nostrils(pts), 0.12)

        # Lips: bent ellipsoids following the teeth arch, split by a groove along the lip line.
        bend = self._bend(pts)
        upper, lower = self.lips(pts)
        d = sdf.smin(d, upper, 0.4)
        d = sdf.smin(d, lower, 0.4)
        d = sdf.ssub(d, self.lip_line(pts), 0.18)
        # the chin pad between the lower lip and the chin (the muzzle alone leaves a deep notch there)
        d = sdf.smin(d, sdf.ellipsoid(pts, (0.0, my - 1.9 * lf, mz - 1.9), (1.6, 1.0 * lf, 1.4)), 1.4)
        # philtrum groove and the fold between lower lip and chin
        d = sdf.ssub(d, sdf.ellipsoid(pts, (0.0, my + 1.25 * lf, mz + 0.28), (0.28, 0.6 * lf, 0.2)), 0.3)
        # (only the back of each groove body dips under the skin: one centred on the skin cut right
        # through the chin pad and left a flat-bottomed pit)
        d = sdf.ssub(d, sdf.ellipsoid(bend, (0.0, my - 1.75 * lf, mz - 0.2), (1.7, 0.45, 0.45)), 0.5)

        return d
