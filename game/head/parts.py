"""The separate parts: eyeballs, the mouth interior (cavity, teeth, tongue) and the ears."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from game.head.raycast import first_inside
from game.head.shape import Anatomy, HeadField
from game.head.skin import Detail, Skin, vertex_normals

Array = np.ndarray


@dataclass
class Part:
    """A triangle mesh with per-corner texture coordinates (uv indexes `uvs` per face corner)."""

    name: str
    positions: Array
    faces: Array
    uvs: Array
    face_uvs: Array
    normals: Array


def _wind_outward(positions: Array, faces: Array, centre: Array, inward: bool = False) -> Array:
    a, b, c = (positions[faces[:, k]] for k in range(3))
    n = np.cross(b - a, c - a)
    out = np.einsum("ij,ij->i", n, (a + b + c) / 3.0 - centre) > 0
    if inward:
        out = ~out
    f = faces.copy()
    f[~out] = f[~out][:, [0, 2, 1]]
    return f


def eyeball(centre: Array, radius: float, name: str, n_lat: int = 24, n_lon: int = 36) -> Part:
    """A sphere whose front pole looks along +Z. Its texture is a front view of the eye (azimuthal
    projection from the pupil), so the iris and pupil need no seam and no pole in the texture."""
    lat = np.linspace(0.0, np.pi, n_lat + 1)[1:-1]
    lon = np.linspace(0.0, 2.0 * np.pi, n_lon, endpoint=False)
    la, lo = np.meshgrid(lat, lon, indexing="ij")
    dirs = np.column_stack(
        [(np.sin(la) * np.cos(lo)).ravel(), (np.sin(la) * np.sin(lo)).ravel(), np.cos(la).ravel()]
    )
    dirs = np.vstack([[0.0, 0.0, 1.0], dirs, [0.0, 0.0, -1.0]])
    pos = centre + radius * dirs
    rows = 1 + np.arange(len(lat) * n_lon).reshape(len(lat), n_lon)
    faces = []
    j = np.arange(n_lon)
    jn = (j + 1) % n_lon
    faces.append(np.column_stack([np.zeros(n_lon, int), rows[0, j], rows[0, jn]]))
    for k in range(len(lat) - 1):
        faces.append(np.column_stack([rows[k, j], rows[k + 1, j], rows[k + 1, jn]]))
        faces.append(np.column_stack([rows[k, j], rows[k + 1, jn], rows[k, jn]]))
    back = len(pos) - 1
    faces.append(np.column_stack([rows[-1, j], np.full(n_lon, back), rows[-1, jn]]))
    f = _wind_outward(pos, np.concatenate(faces), centre)
    polar = np.arccos(np.clip(dirs[:, 2], -1.0, 1.0)) / np.pi
    az = np.arctan2(dirs[:, 1], dirs[:, 0])
    uv = np.column_stack([0.5 + 0.5 * polar * np.cos(az), 0.5 + 0.5 * polar * np.sin(az)])
    return Part(name, pos, f, uv, f.copy(), vertex_normals(pos, f))


# Tooth widths in cm from the midline back (central and lateral incisor, canine, two premolars; adult means), the
# upper row's and the lower's. Each row's teeth are scaled together to fill its arch.
UPPER_TEETH = (0.86, 0.66, 0.76, 0.70, 0.66)
LOWER_TEETH = (0.53, 0.59, 0.69, 0.70, 0.71)
TOOTH_ROUND = 0.09  # cm the biting edge rises (falls, below) at a tooth's sides: rounded corners, a notch between
TOOTH_BULGE = 0.04  # cm a tooth's front bulges out between the grooves that part it from its neighbours
TOOTH_SAMPLES = 6  # arch points per tooth
# A crown's front is convex from the biting edge to the gum (cm forward of the flat slab at its middle) and thin
# at the edge (cm set back there): a flat front shaded as one grey band with a straight highlight across it
CROWN_CURVE = 0.05
EDGE_SET_BACK = 0.05
CROWN_ROWS = 4  # rows of the front from the biting edge to the root
# The gums: a band over each row's root, its edge arched over each tooth and dipping between neighbours (cm)
GUM_LINE = 0.72  # from the upper row's biting edge (the lower row's: GUM_LINE_LOWER) to the gum's edge
GUM_LINE_LOWER = 0.5
PAPILLA = 0.16  # how far the gum's edge reaches toward the biting edge between two teeth
GUM_PROUD = 0.03  # cm the gum stands in front of the crown it meets


def _row_profile(widths: Array, span: float) -> tuple[Array, Array, Array]:
    """Arch angles across a row of teeth (midline outward on both sides, scaled to fill ``span`` radians either
    side), and at each the front's bulge and the biting edge's rounding, both 0-1: 1 at a tooth's middle and 0 at
    its sides for the bulge, 0 at its middle and 1 at its sides for the rounding."""
    bounds = np.concatenate([[0.0], np.cumsum(widths)]) * (span / widths.sum())
    bounds = np.concatenate([-bounds[:0:-1], bounds])
    t = np.linspace(0.0, 1.0, TOOTH_SAMPLES, endpoint=False)
    ang = np.concatenate([a0 + (a1 - a0) * t for a0, a1 in zip(bounds[:-1], bounds[1:], strict=True)]
                         + [bounds[-1:]])
    local = np.concatenate([t] * (len(bounds) - 1) + [[1.0]])
    return ang, np.sin(np.pi * local), 1.0 - np.sqrt(np.clip(1.0 - (2.0 * local - 1.0) ** 2, 0.0, 1.0))


def _crown_front(s: Array) -> Array:
    """The crown's front relative to the slab at fraction ``s`` of the way from the biting edge to the root."""
    return CROWN_CURVE * 4.0 * s * (1.0 - s) - EDGE_SET_BACK * (1.0 - s) ** 2


def _arch_slab(ang: Array, centre: Array, rows: list[tuple[Array, Array]]) -> tuple[Array, Array]:
    """A closed slab along the arch, its faces wound outward: ``rows`` are its cross-section's corners in order
    round it, each (radius from ``centre``, height) per arch angle; consecutive rows are joined, the last to the
    first, and both ends capped."""
    m, n = len(ang), len(rows)
    radii = np.stack([np.broadcast_to(r, ang.shape) for r, _ in rows])
    heights = np.stack([np.broadcast_to(y, ang.shape) for _, y in rows])
    sin, cos = np.sin(ang), np.cos(ang)
    p = np.column_stack([(centre[0] + radii * sin).ravel(), heights.ravel(), (centre[2] + radii * cos).ravel()])
    i = np.arange(m - 1)
    side = []
    for s in range(n):
        a0, a1 = s * m, ((s + 1) % n) * m
        side.append(np.column_stack([a0 + i, a1 + i, a1 + i + 1]))
        side.append(np.column_stack([a0 + i, a1 + i + 1, a0 + i + 1]))
    caps = [np.array([[e, k * m + e, (k + 1) * m + e] for k in range(1, n - 1)]) for e in (0, m - 1)]
    f = np.concatenate(side + caps)
    a, b, c = (p[f[:, k]] for k in range(3))
    normal = np.cross(b - a, c - a)
    # outward: a side face away from its cross-section's middle, an end cap along the arch away from the slab
    col = f[:, 0] % m
    r_mid, y_mid = radii[:, col].mean(axis=0), heights[:, col].mean(axis=0)
    out = (a + b + c) / 3.0 - np.column_stack([centre[0] + r_mid * sin[col], y_mid, centre[2] + r_mid * cos[col]])
    ends = sum(len(x) for x in side)
    tangent = np.column_stack([cos[col], np.zeros(len(f)), -sin[col]])
    out[ends:] = tangent[ends:] * np.where(col[ends:] == 0, -1.0, 1.0)[:, None]
    flip = np.einsum("ij,ij->i", normal, out) < 0.0
    f[flip] = f[flip][:, [0, 2, 1]]
    return p, f


def dental(mouth: Array, hw: float, lf: float, front_z: float, lower_top: float = 0.08) -> list[tuple[Array, Array]]:
    """The upper and lower teeth rows (curved slabs along the dental arch, their fronts and biting edges shaped
    into incisors, canines and premolars, each crown's front convex from its biting edge to the gum), the tongue
    (a flattened ellipsoid on the cavity's floor), and the upper and lower gums (bands over the rows' roots, their
    edges arched over each tooth), each (positions, faces wound outward), in a head frame of centimetres (x
    right, y up, z front): ``mouth`` the mouth's centre on the lip line, ``hw`` its half width, ``lf`` the lower
    face's height factor, ``front_z`` the depth of the teeth's front, ``lower_top`` how far below the lip line
    the lower row's edge lies. The generated head's mouth holds them, and `mimika rig` gives them to a head that
    has none (game/rig/teeth.py)."""
    _, my, _ = mouth
    out, gums = [], []
    s = np.linspace(0.0, 1.0, CROWN_ROWS)
    for upper in (True, False):
        radius = 2.35 * hw / 2.5 if upper else 2.2 * hw / 2.5
        arc_c = np.array([0.0, 0.0, front_z - radius - (0.0 if upper else 0.12)])
        ang, bulge, rounding = _row_profile(np.array(UPPER_TEETH if upper else LOWER_TEETH), 1.15)
        if upper:
            y0, y1 = my - 0.05, my + 0.95
            bite, root = y0 + TOOTH_ROUND * rounding, np.full_like(ang, y1)
        else:
            y0, y1 = my - 0.9, my - lower_top
            bite, root = y1 - TOOTH_ROUND * rounding, np.full_like(ang, y0)
        front = radius + TOOTH_BULGE * bulge
        back = radius - 0.55
        # the front from the biting edge to the root, then the back from the root to the edge
        rows = [(front + _crown_front(f), bite + f * (root - bite)) for f in s]
        rows += [(np.full_like(ang, back), root), (np.full_like(ang, back), bite)]
        out.append(_arch_slab(ang, arc_c, rows))
        # the gum over the root: its edge where the crown meets it, nearer the biting edge between the teeth
        line = GUM_LINE if upper else GUM_LINE_LOWER
        toward = -1.0 if upper else 1.0  # from the root toward the biting edge
        edge = bite - toward * line + toward * PAPILLA * rounding
        at = np.clip((edge - bite) / (root - bite), 0.0, 1.0)
        gum_front = front + _crown_front(at) + GUM_PROUD
        top = root - toward * 0.02  # just past the slab's root, so no crown shows above it
        gum_rows = [(gum_front, edge), (gum_front, top), (np.full_like(ang, back + 0.1), top),
                    (np.full_like(ang, back + 0.1), edge)]
        gums.append(_arch_slab(ang, arc_c, gum_rows))

    tl = np.linspace(0.0, np.pi, 11)[1:-1]
    tlo = np.linspace(0.0, 2.0 * np.pi, 20, endpoint=False)
    la, lo = np.meshgrid(tl, tlo, indexing="ij")
    td = np.column_stack(
        [(np.sin(la) * np.cos(lo)).ravel(), (np.sin(la) * np.sin(lo)).ravel(), np.cos(la).ravel()]
    )
    td = np.vstack([[0.0, 0.0, 1.0], td, [0.0, 0.0, -1.0]])
    tc = np.array([0.0, my - 1.05 * lf, front_z - 2.2])
    tp = tc + td * np.array([1.65 * hw / 2.5, 0.55, 1.9])
    trows = 1 + np.arange(len(tl) * len(tlo)).reshape(len(tl), len(tlo))
    jj = np.arange(len(tlo))
    jn2 = (jj + 1) % len(tlo)
    tf = [np.column_stack([np.zeros(len(tlo), int), trows[0, jj], trows[0, jn2]])]
    for k in range(len(tl) - 1):
        tf.append(np.column_stack([trows[k, jj], trows[k + 1, jj], trows[k + 1, jn2]]))
        tf.append(np.column_stack([trows[k, jj], trows[k + 1, jn2], trows[k, jn2]]))
    tf.append(np.column_stack([trows[-1, jj], np.full(len(tlo), len(tp) - 1), trows[-1, jn2]]))
    out.append((tp, _wind_outward(tp, np.concatenate(tf), tc)))
    return out + gums


def mouth_interior(an: Anatomy, skin: Skin) -> Part:
    """A dark sack hung from the lips' inner margin, with teeth rows and a tongue inside.

    The sack's rim is a copy of the skin's mouth boundary, so an opened jaw shows the cavity, not the inside
    of the head. Its faces look into the cavity (it is seen from inside). Texture: mouth_diffuse.png,
    left half the cavity (darker to the back), top right teeth over gums, bottom right tongue.
    """
    mx, my, mz = an.mouth
    hw = an.mouth_half_width
    op = skin.openings["mouth"]
    rim = skin.positions[op.rings[0]]
    t = op.t
    n = len(t)
    lf = an.p.lower_face
    centre = np.array([0.0, my - 0.45 * lf, mz - 3.7])
    radii = np.array([2.25 * hw / 2.5, 1.75 * lf, 2.7])
    betas = np.radians([38.0, 60.0, 85.0, 110.0, 135.0, 158.0])
    rows = [rim]
    for b in betas:
        rows.append(
            centre
            + np.column_stack(
                [
                    radii[0] * np.sin(b) * np.cos(t),
                    radii[1] * np.sin(b) * np.sin(t),
                    np.full(n, radii[2] * np.cos(b)),
                ]
            )
        )
    pos = np.vstack(rows + [centre + [0.0, 0.0, -radii[2]]])
    idx = np.arange(len(rows) * n).reshape(len(rows), n)
    j = np.arange(n)
    jn = (j + 1) % n
    faces = []
    for k in range(len(rows) - 1):
        faces.append(np.column_stack([idx[k, j], idx[k + 1, j], idx[k + 1, jn]]))
        faces.append(np.column_stack([idx[k, j], idx[k + 1, jn], idx[k, jn]]))
    faces.append(np.column_stack([idx[-1, j], np.full(n, len(pos) - 1), idx[-1, jn]]))
    sack_f = _wind_outward(pos, np.concatenate(faces), centre, inward=True)
    depth = np.concatenate([np.repeat(np.linspace(0.0, 1.0, len(rows)), n), [1.0]])
    sack_uv = np.column_stack([0.05 + 0.4 * depth, np.full(len(pos), 0.5)])

    parts_pos = [pos]
    parts_f = [sack_f]
    parts_uv = [sack_uv]
    base = len(pos)

    def add(p: Array, f: Array, uv: Array) -> None:
        nonlocal base
        parts_pos.append(p)
        parts_f.append(f + base)
        parts_uv.append(uv)
        base += len(p)

    # behind the lip line's groove (full lips roll the rim forward, the teeth must not follow into the gap)
    front_z = min(float(rim[:, 2].max()) - 0.35, mz - 1.25)
    for (p, f), v in zip(dental(an.mouth, hw, lf, front_z), (0.85, 0.85, 0.25, 0.6, 0.6), strict=True):
        add(p, f, np.tile([[0.75, v]], (len(p), 1)))

    allp = np.vstack(parts_pos)
    allf = np.vstack(parts_f)
    alluv = np.vstack(parts_uv)
    return Part("mouth", allp, allf, alluv, allf.copy(), vertex_normals(allp, allf))


def ear(fld: HeadField, side: float, detail: Detail) -> Part:
    """One ear (pinna): its own closed mesh, its front edge sunk into the side of the skull.

    The skin is star-shaped about one point, which cannot have the gap behind the ear, so each ear is a
    separate part. It is meshed as two height fields over the ear's plane (the field is found along lines
    across the ear, which in the ear frame are world x lines): the outer face marched from outside, the inner
    face from the head's side, joined at the outline where the shell ends. Rings crowd toward the outline,
    where the helix rolls over. Texture coordinates are the position in the ear's plane (both faces share the
    texels of ear_diffuse.png).
    """
    n_ang, n_ring = detail.count(112, 24), detail.count(22, 8)
    es = fld.params.ear_size
    y0, z0 = 0.1 * es, 0.0
    t = np.linspace(0.0, 2.0 * np.pi, n_ang, endpoint=False)
    cy, sz = np.cos(t), np.sin(t)
    xs = np.linspace(-1.0, 1.4, 49)
    aspect = 0.55  # the outline is searched on ellipses this much narrower (front to back) than tall

    def inside_any(radius: Array) -> Array:
        """Whether the line across the ear at in-plane radius `radius` (per angle) meets the ear."""
        pts = np.column_stack(
            [
                np.tile(xs, n_ang),
                np.repeat(y0 + radius * cy, len(xs)),
                np.repeat(z0 + radius * sz * aspect, len(xs)),
            ]
        )
        return (fld.ear(fld.ear_from_frame(pts)).reshape(n_ang, len(xs)) < 0.0).any(axis=1)

    lo, hi = np.zeros(n_ang), np.full(n_ang, 4.5 * es)
    for _ in range(22):  # the outline: the largest radius at each angle whose line still meets the ear
        mid = 0.5 * (lo + hi)
        ok = inside_any(mid)
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    outline = lo
    u = np.arange(1, n_ring) / n_ring
    # rows from the centre out to just inside the outline, denser toward it
    fracs = np.concatenate([[0.0], 1.0 - (1.0 - u) ** 1.6, [0.999]])
    fy = y0 + np.outer(fracs, outline * cy)
    fz = z0 + np.outer(fracs, outline * sz * aspect)
    grid = np.column_stack([np.zeros(fy.size), fy.ravel(), fz.ravel()])
    xdir = np.array([1.0, 0.0, 0.0])

    # lines across the ear are world x lines (the ear frame only shears x): each face is the first crossing
    # seen from its own side
    outer_o = fld.ear_from_frame(grid - np.array([1.2, 0.0, 0.0]))
    inner_o = fld.ear_from_frame(grid + np.array([1.4, 0.0, 0.0]))
    r_out = first_inside(fld.ear, outer_o, xdir, 2.8)
    r_in = first_inside(fld.ear, inner_o, -xdir, 2.8)
    outer = outer_o + r_out[:, None] * xdir
    inner = inner_o - r_in[:, None] * xdir
    rows = len(fracs)
    outer = outer.reshape(rows, n_ang, 3)
    inner = inner.reshape(rows, n_ang, 3)
    rim = 0.5 * (outer[-1] + inner[-1])
    # vertices: outer centre, outer rings, rim, inner rings (reversed), inner centre
    pos = np.vstack([outer[0, :1], outer[1:-1].reshape(-1, 3), rim, inner[-2:0:-1].reshape(-1, 3), inner[0, :1]])
    n_r = rows - 2
    ring = [1 + np.arange(n_ang) + k * n_ang for k in range(n_r)]  # outer rings, centre outward
    rim_idx = 1 + n_r * n_ang + np.arange(n_ang)
    inner_start = rim_idx[-1] + 1
    inner_rings = [inner_start + np.arange(n_ang) + k * n_ang for k in range(n_r)]  # outline inward
    centre_in = len(pos) - 1
    seq = [np.zeros(n_ang, int)] + ring + [rim_idx] + inner_rings + [np.full(n_ang, centre_in)]
    j = np.arange(n_ang)
    jn = (j + 1) % n_ang
    faces = []
    for a_, b_ in zip(seq[:-1], seq[1:], strict=True):
        faces.append(np.column_stack([a_[j], b_[j], b_[jn]]))
        faces.append(np.column_stack([a_[j], b_[jn], a_[jn]]))
    f = np.concatenate(faces)
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
    # one consistent winding by construction; outward when the enclosed (signed) volume is positive
    a, b, c = (pos[f[:, k]] for k in range(3))
    if np.einsum("ij,ij->i", np.cross(b - a, c - a), a).sum() < 0:
        f = f[:, [0, 2, 1]]
    el = fld.ear_frame(pos)
    uv = np.column_stack([0.5 + 0.45 * el[:, 2] / (1.7 * es), 0.5 + 0.45 * (el[:, 1] - y0) / (3.2 * es)])
    if side < 0:
        pos = pos * np.array([-1.0, 1.0, 1.0])
        f = f[:, [0, 2, 1]]
    return Part(f"ear_{'L' if side > 0 else 'R'}", pos, f, uv, f.copy(), vertex_normals(pos, f))

