"""Generated textures: skin colour and tangent-space normal map (in the skin's UV space), eye and mouth.

Skin features are painted from 3D positions: every texel is mapped back to the skin point it shows
(interpolated from the mesh vertices in UV space), so cheeks, lips and brows land where the shape put them
for any parameter set.
"""

from __future__ import annotations

import numpy as np
from PIL import Image
from scipy import ndimage

from game.head.noise import fractal
from game.head.raster import rasterize
from game.head.shape import RAY_CENTRE, HeadField
from game.head.skin import lid_margin

Array = np.ndarray
SKIN_SIZE = 1024
SEED = 20240613
# the skin's base tone and the flush of its redder parts (lips, cheeks, nose, ears share them)
SKIN_TONE = (0.86, 0.66, 0.55)
FLUSH = (0.84, 0.49, 0.46)
# the mouth texture's teeth, gums (gingiva: a paler, pinker red than the tongue) and tongue
TEETH, GUMS, TONGUE = (0.9, 0.87, 0.78), (0.74, 0.40, 0.40), (0.68, 0.33, 0.33)


def _gauss(p: Array, centre: tuple[float, float, float] | Array, sigma: float | Array) -> Array:
    d = (p - np.asarray(centre)) / np.asarray(sigma)
    return np.exp(-0.5 * np.einsum("...j,...j->...", d, d))


def _bytes(col: Array) -> Array:
    return np.clip(np.asarray(col) * 255.0 + 0.5, 0, 255).astype(np.uint8)


def texel(col: tuple[float, float, float]) -> tuple[float, ...]:
    """A colour as a texture made here stores it (8 bits a channel)."""
    return tuple(float(c) / 255.0 for c in _bytes(col))


def _rgb(col: Array) -> Image.Image:
    return Image.fromarray(_bytes(col), "RGB")


def _normal_map(h: Array, strength: float = 0.35) -> Image.Image:
    """Tangent-space normal map of a height field (image rows point down, along -v)."""
    gy, gx = np.gradient(h)
    n = np.stack([-strength * gx, strength * gy, np.ones(h.shape)], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return _rgb(n * 0.5 + 0.5)


def texel_positions(corner_uv: Array, corner_pos: Array, size: int) -> Array:
    """Skin position seen by each texel (size x size x 3, row 0 = top = v 1), from the mesh triangles."""
    return rasterize(corner_uv, corner_pos, size)


def _mix(base: Array, colour: tuple[float, float, float], w: Array) -> Array:
    return base * (1.0 - w[..., None]) + np.asarray(colour) * w[..., None]


def skin_textures(
    fld: HeadField, corner_uv: Array, corner_pos: Array, size: int = SKIN_SIZE
) -> tuple[Image.Image, Image.Image]:
    """corner_uv (F, 3, 2) and corner_pos (F, 3, 3): the skin triangles in texture and model space."""
    an = fld.a
    P = texel_positions(corner_uv, corner_pos, size)
    flat = P.reshape(-1, 3)
    mirror = np.column_stack([np.abs(flat[:, 0]), flat[:, 1], flat[:, 2]]).reshape(P.shape)
    shape = (size, size)
    # world size of a texel along u and v: where one texel spans much more skin than usual (the nose's sides,
    # seen edge-on by the spherical map) fine detail would smear into streaks, so it is faded out there
    du = np.linalg.norm(np.gradient(P, axis=1), axis=-1)
    dv = np.linalg.norm(np.gradient(P, axis=0), axis=-1)
    stretch = np.maximum(du, dv) / (np.median(np.minimum(du, dv)) + 1e-9)
    detail = ndimage.gaussian_filter(np.clip((4.0 - stretch) / 2.5, 0.0, 1.0), 2.0, mode="nearest")
    blotch = fractal(shape, 6, 4, SEED)
    fine = fractal(shape, 96, 3, SEED + 1, gain=0.6)
    pores = fractal(shape, 384, 2, SEED + 2, gain=0.7)

    col = np.empty(P.shape)
    col[...] = SKIN_TONE
    col *= (1.0 + 0.035 * blotch + 0.015 * fine)[..., None]

    ex, ey, ez = an.eye
    mx, my, mz = an.mouth
    tx, ty, tz = an.nose_tip
    # redness: cheeks, nose, ears, chin, around the eyes
    red = (
        0.55 * _gauss(mirror, (3.7, -3.6, 7.0), (1.5, 1.5, 2.0))
        + 0.45 * _gauss(P, (0.0, ty - 0.3, tz - 0.6), (1.1, 0.9, 1.2))
        + 0.35 * _gauss(mirror, an.ear, (1.4, 2.6, 2.0))
        + 0.2 * _gauss(P, an.chin, (1.6, 1.0, 1.5))
        + 0.25 * _gauss(mirror, (ex, ey, ez + 1.3), (1.5, 1.0, 1.0))
    )
    red = np.clip(red * (1.0 + 0.3 * blotch), 0.0, 1.0)
    col = _mix(col, FLUSH, 0.42 * red)
    # the thin skin below the eyes and at their inner corners is darker and cooler (veins show through)
    under_eye = _gauss(mirror, (ex - 0.2, ey - 1.0, ez + 1.0), (1.1, 0.45, 0.9)) + 0.6 * _gauss(
        mirror, (ex - 1.3, ey - 0.2, ez + 0.6), (0.35, 0.35, 0.6)
    )
    col = _mix(col, (0.62, 0.46, 0.45), 0.3 * np.clip(under_eye, 0.0, 1.0))

    # short-cropped scalp hair above a hairline
    hairline = (
        6.3 + 0.6 * np.clip(np.abs(P[..., 0]) - 2.0, 0.0, 3.0) - 0.15 * np.clip(P[..., 2], 0.0, 9.0) * 0.0
    )
    scalp = np.clip((P[..., 1] - hairline) / 0.8, 0.0, 1.0) * np.clip(
        (P[..., 1] - 1.5 + 0.25 * np.maximum(P[..., 2] + 2.0, 0.0)) / 1.5, 0.0, 1.0
    )
    behind_ear = np.clip((-P[..., 2] - 1.0) / 1.5, 0.0, 1.0) * np.clip((P[..., 1] + 5.5) / 2.0, 0.0, 1.0)
    scalp = np.maximum(scalp, behind_ear * np.clip((np.abs(P[..., 0]) - 3.0), 0, 1))
    scalp = ndimage.gaussian_filter(scalp, 6.0, mode="nearest")
    col = _mix(col, (0.36, 0.27, 0.22), 0.45 * scalp * (0.75 + 0.25 * pores))
    # a few small moles and freckles: an even skin reads as painted
    rng_spots = np.random.default_rng(SEED + 4)
    spots = ndimage.gaussian_filter((rng_spots.random(shape) > 0.999992).astype(float), 1.2, mode="wrap")
    col = _mix(col, (0.5, 0.33, 0.26), np.clip(spots * 8.0, 0.0, 0.45) * (1.0 - scalp))

    # brows: a tapered arch above each eye, with stroke-like streaks
    bx = mirror[..., 0]
    s = np.clip((bx - (ex - 1.9)) / 3.9, 0.0, 1.0)
    # the arch peaks lateral of the pupil (s ≈ 0.6) and the inner end sits below it: an arch peaking over the
    # inner half, sloping down to a low tail, reads as the raised inner brows of sadness
    brow_y = 1.8 - 0.3 * s + 0.45 * np.sin(np.pi * s**1.7)
    thick = 0.5 - 0.28 * s
    # soft edges (0.3 cm feather) and density falling off toward the tail: no painted outline
    inside = np.clip((thick - np.abs(P[..., 1] - brow_y)) / 0.3 + 0.5, 0.0, 1.0) ** 1.5
    inside *= np.clip((bx - (ex - 2.05)) / 0.6, 0.0, 1.0) * np.clip((ex + 2.1 - bx) / 0.9, 0.0, 1.0)
    inside = ndimage.gaussian_filter(inside * (P[..., 2] > 4.0), 1.0, mode="nearest")
    rng = np.random.default_rng(SEED + 3)
    # hairs: thin strokes a few texels long, lying along the brow (u), sparse enough to show skin between
    hairs = ndimage.gaussian_filter(rng.random(shape), (0.5, 2.2), mode="wrap")
    hairs = (hairs - hairs.mean()) / (hairs.std() + 1e-9)
    streak = np.clip(hairs, -2.0, 2.0) / 2.0
    brow = inside * np.clip(0.45 + 0.75 * streak, 0.0, 1.0)
    col = _mix(col, (0.27, 0.19, 0.14), 0.8 * brow)

    # shaved beard shadow: the grey-blue cast of stubble below the cheek line, which runs from the
    # sideburns down and forward to the mouth corners (the upper cheek stays bare), plus the moustache
    # over the upper lip; in front of the ears, fading down the neck (the lips are painted over it below)
    side_line = -1.5 + (my + 1.2 + 1.5) * np.clip((P[..., 2] - 2.0) / 6.5, 0.0, 1.0)
    moustache = an.subnasale[1] + 0.2 - 2.0 * np.clip(mirror[..., 0] - 1.8, 0.0, 1.0)
    beard = np.clip((np.maximum(side_line, moustache) - P[..., 1]) / 1.4, 0.0, 1.0)
    beard *= np.clip((P[..., 2] - (an.ear[2] + 1.0)) / 1.2, 0.0, 1.0)
    beard *= np.clip((P[..., 1] - (an.chin[1] - 2.5)) / 1.5, 0.0, 1.0)
    beard = ndimage.gaussian_filter(beard, 5.0, mode="nearest") * (0.75 + 0.25 * np.clip(pores + 0.5, 0, 1))
    col = _mix(col, (0.5, 0.44, 0.43), 0.2 * beard)

    # lips: vermilion from the lip bodies; the rolled-in margins darker
    upper, lower = fld.lips(flat)
    hw = an.mouth_half_width
    # Cupid's bow: the upper vermilion border rises to two peaks either side of the philtrum and dips at
    # the middle (the lip body alone gives a flat arc)
    ax = np.abs(flat[:, 0])
    top = np.clip((flat[:, 1] - (my + 0.3)) / 0.3, 0.0, 1.0)
    bow = 0.13 * np.exp(-(((ax - 0.5) / 0.38) ** 2)) - 0.1 * np.exp(-((ax / 0.2) ** 2))
    # the rolled margins next to the lip line are red too, however the lip bodies blend into the skin there
    line = fld.lip_line(flat)
    lipd = np.minimum(np.minimum(upper - top * bow, lower), line - 0.3).reshape(shape)
    corners = np.clip((hw * 0.98 - np.abs(P[..., 0])) / 0.35, 0.0, 1.0)  # vermilion ends at the corners
    lip = np.clip((0.1 - lipd) / 0.14, 0.0, 1.0) * (P[..., 2] > mz - 2.5) * corners
    lip = ndimage.gaussian_filter(lip, 1.0, mode="nearest")
    col = _mix(col, (0.7, 0.36, 0.35), 0.62 * lip * (0.92 + 0.08 * fine))
    inner = np.clip((mz - 0.3 - P[..., 2]) / 0.3, 0.0, 1.0) * _gauss(P, (0.0, my, mz - 1.0), (hw * 0.8, 0.9, 1.5))
    col = _mix(col, (0.36, 0.13, 0.13), 0.9 * inner * corners)
    # the commissures: the lip line ends in a little shadowed fold, not in a lit pocket
    at_corner = np.exp(-(((np.abs(P[..., 0]) - hw * 0.95) / (0.18 * hw)) ** 2))
    fold = np.exp(-((line.reshape(shape) / 0.12) ** 2)) * at_corner
    col *= (1.0 - 0.35 * ndimage.gaussian_filter(fold, 1.0, mode="nearest"))[..., None]

    # lid margins and the inner corners pinker; nostrils dark inside
    eye_d = np.linalg.norm(mirror - np.asarray(an.eye), axis=-1)
    margin = np.clip((an.lid_radius - 0.02 - eye_d) / 0.12, 0.0, 1.0)
    col = _mix(col, (0.78, 0.45, 0.45), 0.7 * margin)
    # the cavity's wall lies on the nostril shape's boundary (distance ~0), darkening deeper in
    # The rays see the cavity's walls edge-on, so they get almost no texels: the darkness is painted over
    # the cavity's footprint along the rays (what the eye sees when looking into the nostril from below).
    ray = flat - RAY_CENTRE
    ray /= np.linalg.norm(ray, axis=1, keepdims=True) + 1e-12
    nd = np.min([fld.nostrils(flat - k * ray) for k in (0.0, 0.1, 0.25, 0.45)], axis=0).reshape(shape)
    nost = np.clip((0.3 - nd) / 0.25, 0.0, 1.0) ** 1.5
    col = _mix(col, (0.28, 0.14, 0.12), 0.85 * nost)
    col = _mix(col, (0.08, 0.03, 0.03), 0.9 * np.clip(-nd / 0.15, 0.0, 1.0))
    # lash lines: dark along the upper lid margin (lashes seen from the front), fainter along the lower one
    lat = mirror[..., 0] - ex
    half_w, _ = lid_margin(an, np.zeros(1), np.ones(1))
    c = np.clip(lat / half_w, -1.0, 1.0)
    sn = np.sqrt(1.0 - c * c)
    _, h_up = lid_margin(an, c, sn)
    _, h_low = lid_margin(an, c, -sn)
    hy = P[..., 1] - ey
    front = (P[..., 2] > ez) & (np.abs(lat) < half_w + 0.1)
    taper = np.clip((half_w + 0.05 - np.abs(lat)) / 0.35, 0.0, 1.0)
    lash_up = np.clip(1.0 - np.abs(hy - h_up - 0.02) / 0.07, 0.0, 1.0) * front * taper
    lash_up = np.maximum(lash_up, margin * (hy > 0.1) * taper)
    lash_low = np.clip(1.0 - np.abs(hy - h_low + 0.01) / 0.04, 0.0, 1.0) * front * taper
    lashes = ndimage.gaussian_filter(np.maximum(lash_up, 0.3 * lash_low), 0.9, mode="nearest")
    col = _mix(col, (0.13, 0.09, 0.08), 0.75 * lashes)
    # a little shade in the alar crease and the nasolabial fold
    nw = an.p.nose_width
    alar_y = ty - 0.62 * an.p.nose_length
    crease = _gauss(mirror, (1.6 * nw, alar_y + 0.1, tz - 2.4), (0.25, 0.55, 0.6))
    col *= (1.0 - 0.22 * crease)[..., None]
    # the alar groove: where the wing's top and back edge meet the nose's side wall and the cheek (the rays
    # cannot see under the wing's overhang, so the groove is painted, not carved)
    ala_d = fld.ala(mirror.reshape(-1, 3)).reshape(shape)
    above_back = np.clip((P[..., 1] - alar_y + 0.25) / 0.3, 0.0, 1.0) + np.clip((tz - 2.0 - P[..., 2]) / 0.3, 0.0, 1.0)
    groove = np.exp(-(((ala_d - 0.06) / 0.09) ** 2)) * np.clip(above_back, 0.0, 1.0) * (mirror[..., 0] > 0.45)
    col *= (1.0 - 0.2 * ndimage.gaussian_filter(groove, 1.0, mode="nearest"))[..., None]
    # shade in the upper-lid crease (the groove alone is shallow at this mesh density)
    lid_fold = np.exp(-((fld.lid_crease(mirror.reshape(-1, 3)).reshape(shape) / 0.1) ** 2))
    col *= (1.0 - 0.18 * lid_fold)[..., None]

    col *= (1.0 + 0.02 * pores * detail)[..., None]
    diffuse = _rgb(col)

    # normal map from a height field: pores, brow hair, vertical lip lines, faint forehead lines
    h = 0.3 * pores + 0.15 * fine
    h += 0.3 * brow * streak
    lip_lines = np.sin(P[..., 0] * 2 * np.pi / 0.12 + 2.0 * fine)
    h += 0.4 * lip * lip_lines
    forehead = (
        np.clip((P[..., 1] - 3.0) / 1.0, 0, 1) * np.clip((5.8 - P[..., 1]) / 1.0, 0, 1) * (P[..., 2] > 5.0)
    )
    h += 0.5 * forehead * np.sin(P[..., 1] * 2 * np.pi / 0.9 + 1.5 * blotch)
    h = h * (1.0 - scalp) + scalp * 0.6 * pores
    h = h * detail
    return diffuse, _normal_map(h)


def eye_texture(eye_radius: float, size: int = 256) -> Image.Image:
    """Front view of an eyeball: radius 0.5 of the image is the back pole (see parts.eyeball)."""
    g = (np.arange(size) + 0.5) / size
    uu, vv = np.meshgrid(g, 1.0 - g)
    dx, dy = uu - 0.5, vv - 0.5
    r = 2.0 * np.hypot(dx, dy)  # 0 at the pupil, 1 at the back
    ang = np.arctan2(dy, dx)
    iris_r = np.arcsin(0.6 / eye_radius) / np.pi
    pupil_r = np.arcsin(0.2 / eye_radius) / np.pi
    rng = np.random.default_rng(SEED + 10)
    streaks = ndimage.gaussian_filter1d(rng.standard_normal(720), 1.5, mode="wrap")
    st = np.interp(ang, np.linspace(-np.pi, np.pi, 720, endpoint=False), streaks, period=2 * np.pi)
    col = np.empty((size, size, 3))
    # sclera: off-white, greying toward the corners and the back (a pure white eye reads as staring)
    col[...] = (0.88, 0.85, 0.81)
    col *= (1.0 - 0.22 * np.clip((r - 0.18) / 0.35, 0.0, 1.0))[..., None]
    vein = np.clip((r - iris_r * 1.3) / 0.4, 0, 1) * np.clip(0.5 + 0.5 * st, 0, 1)
    col = _mix(col, (0.85, 0.6, 0.58), 0.35 * vein)
    t = np.clip((r - pupil_r) / (iris_r - pupil_r), 0.0, 1.0)
    iris = np.array([0.36, 0.25, 0.14]) * (1.0 - t[..., None] * 0.2) + np.array([0.2, 0.22, 0.1]) * (
        t[..., None] ** 2
    )
    iris = iris * (1.0 + 0.25 * st[..., None])
    ring = np.clip((t - 0.82) / 0.18, 0, 1)
    iris = iris * (1.0 - 0.6 * ring[..., None])
    w_iris = np.clip((iris_r - r) / 0.006, 0, 1)
    col = col * (1.0 - w_iris[..., None]) + iris * w_iris[..., None]
    w_pupil = np.clip((pupil_r - r) / 0.005, 0, 1)
    col = _mix(col, (0.02, 0.02, 0.02), w_pupil)
    col = _mix(col, (0.3, 0.2, 0.2), np.clip((r - 0.62) / 0.1, 0, 1))
    # the upper lid's shadow on the eye in a level gaze (r is the angle from the front pole over pi, so the
    # lid margin ~20 degrees above the pole is at 2 dy ~ 0.11)
    col *= (1.0 - 0.3 * np.clip((2.0 * dy - 0.03) / 0.08, 0.0, 1.0))[..., None]
    return _rgb(col)


def mouth_texture(size: int = 64) -> Image.Image:
    """Left half: cavity, red at the lips (u 0.05) to near black at the back (u 0.45); right: teeth on top
    (v above 0.7), gums (v 0.5-0.7), tongue below."""
    g = (np.arange(size) + 0.5) / size
    uu, vv = np.meshgrid(g, 1.0 - g)
    depth = np.clip((uu - 0.05) / 0.4, 0, 1)
    col = np.empty((size, size, 3))
    col[...] = np.array([0.45, 0.16, 0.16]) * (1.0 - 0.8 * depth[..., None])
    teeth = (uu > 0.5) & (vv > 0.7)
    gums = (uu > 0.5) & (vv > 0.5) & (vv <= 0.7)
    tongue = (uu > 0.5) & (vv <= 0.5)
    col[teeth] = TEETH
    col[gums] = GUMS
    col[tongue] = TONGUE
    return _rgb(col)


def ear_textures(size: int = 256) -> tuple[Image.Image, Image.Image]:
    """The ears' colour and normal map: the skin's tone, a little redder toward the rim (ears are thin and
    well supplied with blood), with the skin's mottling and pores. Both faces of an ear share them (see
    parts.ear). The ear's UV square spans about 3.8 x 7 cm, so the pores are ~40 cells across."""
    g = (np.arange(size) + 0.5) / size
    uu, vv = np.meshgrid(g, 1.0 - g)
    rim = np.clip((np.hypot((uu - 0.5) / 0.48, (vv - 0.5) / 0.48) - 0.55) / 0.45, 0.0, 1.0)
    shape = (size, size)
    col = np.empty((size, size, 3))
    col[...] = SKIN_TONE
    col *= (1.0 + 0.035 * fractal(shape, 4, 3, SEED + 20) + 0.015 * fractal(shape, 24, 2, SEED + 21))[..., None]
    col = _mix(col, FLUSH, 0.1 + 0.2 * rim)
    return _rgb(col), _normal_map(0.3 * fractal(shape, 40, 2, SEED + 22, gain=0.7))
