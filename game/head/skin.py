"""Meshing the skin: one welded, star-shaped triangle mesh with openings for the eyes, mouth and neck.

Layout of the mesh (all vertices are RAY_CENTRE + r * direction, except the neck tube, which is still
star-shaped about that point):
- around each eye and the mouth an O-grid: rings of vertices from the opening's margin out to an ellipse;
  the innermost rings are pulled in along their rays, which rolls the lid margins over the eyeball and the
  lips into the mouth;
- the rest of the head: directions spread over the sphere and triangulated by the convex hull of the unit
  vectors (that is the spherical Delaunay triangulation); the holes it would cover are removed;
- the neck: a tube of rings cut by planes from the jaw line down to the neck cut.
Triangles are wound so their normals point away from RAY_CENTRE; no triangle can fold over another because
every ray from RAY_CENTRE meets the skin once.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from game.head.params import HeadParams
from game.head.raycast import bisect_outward, trace_inward
from game.head.shape import LIP_UPTURN, RAY_CENTRE, Anatomy, HeadField

Array = np.ndarray

EYE_RING_STEPS = np.array(
    [0.0, 0.02, 0.05, 0.09, 0.14, 0.2, 0.27, 0.35, 0.44, 0.54, 0.62, 0.7, 0.77, 0.84, 0.9, 0.95, 1.0]
)
EYE_TUCK = (1.0, 0.62, 0.24, 0.06)  # fraction of the pull toward the eyeball for the inner rings
MOUTH_RING_STEPS = np.array(
    [0.0, 0.015, 0.04, 0.075, 0.12, 0.17, 0.23, 0.29, 0.35, 0.41, 0.47, 0.53, 0.6, 0.68, 0.76, 0.84, 0.92, 1.0]
)
MOUTH_TUCK = (1.0, 0.78, 0.5, 0.24, 0.08)
MOUTH_DEPTH = 1.0  # how far the lip margin rolls into the mouth (cm along its ray)
# the opening's corners, as a fraction of mouth_half_width: at the lip bodies' ends, so no slit of the opening
# shows past the vermilion
CORNER_FRACTION = 0.95


@dataclass
class Opening:
    """An O-grid around an opening: rings[k, i] are vertex indices, ring 0 is the opening's boundary."""

    name: str
    rings: Array
    t: Array  # parameter of each ring column (angle around the opening)


@dataclass
class Skin:
    positions: Array
    directions: Array  # unit ray direction of each vertex (texture coordinates are derived from it)
    faces: Array
    openings: dict[str, Opening] = field(default_factory=dict)
    neck_rows: Array | None = None  # (rows, n) vertex indices, row 0 at the jaw, last row is the neck cut


@dataclass(frozen=True)
class Detail:
    """Mesh density: 1.0 is the shipped head; tests sweep parameters at a lower density. ``surface``: the
    density of the skin's even spread between the eyes', mouth's and neck's rings (None: ``scale``), where a
    small image needs fewer triangles than the outlines of lips and lids do; the nose's and mouth's dense patches
    keep ``scale``'s density."""

    scale: float = 1.0
    surface: float | None = None

    def count(self, n: int, minimum: int = 8) -> int:
        return max(minimum, int(round(n * self.scale)))

    def count_surface(self, n: int, minimum: int = 8) -> int:
        return max(minimum, int(round(n * (self.scale if self.surface is None else self.surface))))


def _plane_dir(q: Array, z_plane: float) -> Array:
    """Unit ray directions through points (x, y) of the plane z = z_plane."""
    pts = np.column_stack([q[:, 0], q[:, 1], np.full(len(q), z_plane)]) - RAY_CENTRE
    return pts / np.linalg.norm(pts, axis=1, keepdims=True)


def _to_plane(pts: Array, z_plane: float) -> Array:
    v = pts - RAY_CENTRE
    t = (z_plane - RAY_CENTRE[2]) / v[:, 2]
    return (RAY_CENTRE + t[:, None] * v)[:, :2]


@dataclass
class _RingSpec:
    name: str
    z_plane: float
    ring0: Array  # (n, 2) plane coordinates of the margin
    centre: Array  # (2,)
    axes: tuple[float, float, float]  # outer ellipse half width, half height above, below
    steps: Array
    t: Array
    side: float = 1.0  # -1 mirrors the outer ellipse's parameter so it matches a mirrored margin

    def ring(self, k: int) -> Array:
        a, bu, bd = self.axes
        outer = np.column_stack(
            [self.side * a * np.cos(self.t), np.where(np.sin(self.t) > 0, bu, bd) * np.sin(self.t)]
        )
        outer = outer + self.centre
        s = self.steps[k]
        return self.ring0 * (1.0 - s) + outer * s

    def inside_outer(self, dirs: Array, margin: float) -> Array:
        ok = dirs[:, 2] > 0.05
        v = dirs[:, 2].copy()
        v[~ok] = 1.0
        t = (self.z_plane - RAY_CENTRE[2]) / v
        q = (RAY_CENTRE[:2] + t[:, None] * dirs[:, :2]) - self.centre
        a, bu, bd = self.axes
        b = np.where(q[:, 1] > 0, bu, bd)
        return ok & ((q[:, 0] / (a + margin)) ** 2 + (q[:, 1] / (b + margin)) ** 2 < 1.0)


def lid_margin(an: Anatomy, c: Array, s: Array) -> tuple[float, Array]:
    """The lid margin in eye-local (lateral, up) coordinates at the angle (cos, sin) around the opening:
    half the opening's width and the margin's height. An almond whose corners are pointed and whose outer
    corner sits `canthal_tilt` higher than the inner one (the texture paints the lash line along it)."""
    p = an.p
    half_w = 1.28 * an.eye_radius / 1.2
    up = 0.41 * p.eye_opening  # the upper lid covers the top of the iris a little, as in a relaxed gaze
    down = 0.4 * p.eye_opening
    h = np.where(
        s > 0, up * s * np.abs(s) ** 0.35 * (1.0 - 0.06 * c), down * s * np.abs(s) ** 0.6 * (1.0 + 0.1 * c)
    )
    return half_w, h + 0.5 * p.canthal_tilt * c + 0.03


def _eye_spec(an: Anatomy, side: float, n: int) -> _RingSpec:
    ex, ey, ez = an.eye
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    c, s = np.cos(t), np.sin(t)
    half_w, h = lid_margin(an, c, s)
    lat = half_w * c
    rs = an.lid_radius
    zl = np.sqrt(np.maximum(rs * rs - lat * lat - h * h, 0.05))
    margin = np.column_stack([ex + lat, ey + h, ez + zl])
    margin[:, 0] *= side
    zp = ez + 1.2
    ring0 = _to_plane(margin, zp)
    centre = _to_plane(np.array([[side * (ex + 0.1), ey + 0.1, ez + rs]]), zp)[0]
    return _RingSpec(
        f"eye_{'L' if side > 0 else 'R'}", zp, ring0, centre, (2.2, 1.55, 1.75), EYE_RING_STEPS, t, side
    )


def _mouth_spec(an: Anatomy, n: int) -> _RingSpec:
    """The lip line is built straight in the projection plane and bent by a shared midline curve, so all
    rings stay nested (a bent 3D lip line projected from behind would make the rings cross)."""
    mx, my, mz = an.mouth
    hw = an.mouth_half_width
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    zp = mz + 0.4
    centre = _to_plane(np.array([[0.0, my, mz]]), zp)[0]
    cx = CORNER_FRACTION * hw
    k = (2.5 / hw) ** 2
    corner = _to_plane(np.array([[cx, my + 0.05 + LIP_UPTURN * cx**2 * k, mz - 0.16 * cx**2 * k - 0.05]]), zp)[0]
    a0 = corner[0] - centre[0]
    bend = (corner[1] - centre[1]) / a0**2
    lf = an.p.lower_face
    gap = 0.09 * np.sin(t) * np.abs(np.sin(t)) ** 0.2 * (1.0 - np.cos(t) ** 2) ** 0.5
    ring0 = np.column_stack([a0 * np.cos(t), gap])
    return _BentRingSpec(
        "mouth", zp, ring0, centre, (a0 + 1.35, 1.45 * lf, 3.2 * lf), MOUTH_RING_STEPS, t, 1.0, bend
    )


@dataclass
class _BentRingSpec(_RingSpec):
    bend: float = 0.0  # y += bend * x^2 (the smile/frown of the lip line in the projection plane)

    def ring(self, k: int) -> Array:
        a, bu, bd = self.axes
        outer = np.column_stack([a * np.cos(self.t), np.where(np.sin(self.t) > 0, bu, bd) * np.sin(self.t)])
        s = self.steps[k]
        q = self.ring0 * (1.0 - s) + outer * s
        return self.centre + np.column_stack([q[:, 0], q[:, 1] + self.bend * q[:, 0] ** 2])

    def inside_outer(self, dirs: Array, margin: float) -> Array:
        ok = dirs[:, 2] > 0.05
        v = np.where(ok, dirs[:, 2], 1.0)
        t = (self.z_plane - RAY_CENTRE[2]) / v
        q = (RAY_CENTRE[:2] + t[:, None] * dirs[:, :2]) - self.centre
        q[:, 1] -= self.bend * q[:, 0] ** 2
        a, bu, bd = self.axes
        b = np.where(q[:, 1] > 0, bu, bd)
        return ok & ((q[:, 0] / (a + margin)) ** 2 + (q[:, 1] / (b + margin)) ** 2 < 1.0)


def _fibonacci_dirs(n: int, towards: Array, squeeze: float) -> Array:
    """Evenly spread directions, packed toward `towards` (the face) by a smooth radial remap."""
    i = np.arange(n) + 0.5
    zc = 1.0 - 2.0 * i / n
    ang = np.pi * (1.0 + 5.0**0.5) * i
    rr = np.sqrt(1.0 - zc * zc)
    d = np.column_stack([rr * np.cos(ang), rr * np.sin(ang), zc])
    # rotate so the lattice pole is `towards`, then remap the angle from it: alpha' = alpha - a sin(alpha)
    w = towards / np.linalg.norm(towards)
    u = np.cross(w, [1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(w, u)
    alpha = np.arccos(np.clip(d[:, 2], -1.0, 1.0))
    az = np.arctan2(d[:, 1], d[:, 0])
    alpha2 = alpha - squeeze * np.sin(alpha)
    sa = np.sin(alpha2)
    return np.cos(alpha2)[:, None] * w + (sa * np.cos(az))[:, None] * u + (sa * np.sin(az))[:, None] * v


def _dense_patches(an: Anatomy) -> list[tuple[Callable[[Array], Array], float]]:
    """(inside(dirs) -> mask, density factor) for the nose, and a band around the mouth's O-grid: its outer
    ring is much denser than the spread, and fans of long triangles between the two shaded as a serrated edge
    across the chin."""

    def ellipse(centre: tuple[float, float], axes: tuple[float, float]) -> Callable[[Array], Array]:
        c, a = np.array(centre), np.array(axes)

        def inside(d: Array) -> Array:
            ok = d[:, 2] > 0.3
            t = (9.0 - RAY_CENTRE[2]) / np.where(ok, d[:, 2], 1.0)
            q = (RAY_CENTRE[:2] + t[:, None] * d[:, :2] - c) / a
            return ok & (np.einsum("ij,ij->i", q, q) < 1.0)

        return inside

    nose = ellipse(
        (0.0, 0.5 * (an.nasion[1] + an.subnasale[1]) - 0.3),
        (1.9 * an.p.nose_width + 0.4, 0.5 * (an.nasion[1] - an.subnasale[1]) + 0.9),
    )
    mouth = ellipse((0.0, an.mouth[1] - 0.6), (an.mouth_half_width + 2.2, 3.2 * an.p.lower_face))
    return [(nose, 6.0), (mouth, 3.5)]


def _eyeball_hit(dirs: Array, centre: Array, radius: float) -> tuple[Array, Array]:
    oc = RAY_CENTRE - centre
    b = dirs @ oc
    c = float(oc @ oc) - radius * radius
    disc = b * b - c
    hit = disc > 0
    # rays start behind the eye, so the front of the eyeball is the far intersection
    return -b + np.sqrt(np.maximum(disc, 0.0)), hit


def _grid_faces(rows: Array, closed: bool = True) -> Array:
    """Two triangles per quad between consecutive rows of vertex indices (columns wrap around)."""
    tris = []
    n = rows.shape[1]
    cols = n if closed else n - 1
    for k in range(rows.shape[0] - 1):
        a = rows[k]
        b = rows[k + 1]
        i = np.arange(cols)
        j = (i + 1) % n
        tris.append(np.column_stack([a[i], a[j], b[j]]))
        tris.append(np.column_stack([a[i], b[j], b[i]]))
    return np.concatenate(tris)


def _orient(faces: Array, dirs: Array) -> Array:
    det = np.einsum("ij,ij->i", dirs[faces[:, 0]], np.cross(dirs[faces[:, 1]], dirs[faces[:, 2]]))
    flip = det < 0
    out = faces.copy()
    out[flip] = out[flip][:, [0, 2, 1]]
    return out


def _neck_frame(an: Anatomy, frac: float) -> tuple[Array, Array, Array, Array]:
    """Plane of neck row `frac` (0 jaw line .. 1 neck cut): axis point and in-plane unit axes."""
    nz = an.neck_centre_z
    yf = an.neck_front_y + (an.neck_bottom_y - an.neck_front_y) * frac
    yb = an.neck_back_y + (an.neck_bottom_y - an.neck_back_y) * frac
    front = np.array([0.0, yf, nz + 6.0])
    back = np.array([0.0, yb, nz - 6.0])
    e2 = front - back
    e2 /= np.linalg.norm(e2)
    e1 = np.array([1.0, 0.0, 0.0])
    normal = np.cross(e2, e1)  # points up
    origin = np.array([0.0, 0.5 * (yf + yb), nz])
    return origin, e1, e2, normal


def build_skin(params: HeadParams, detail: Detail | None = None) -> tuple[Skin, HeadField]:
    detail = detail or Detail()
    fld = HeadField(params)
    an = fld.a
    n_eye = detail.count(112, 24)
    n_mouth = detail.count(144, 32)
    n_neck = detail.count(84, 24)

    specs = [_eye_spec(an, -1.0, n_eye), _eye_spec(an, 1.0, n_eye), _mouth_spec(an, n_mouth)]

    # --- neck ring on the jaw-line plane, found from the neck axis outward
    th = np.linspace(0.0, 2.0 * np.pi, n_neck, endpoint=False)

    def neck_rows_at(fracs: Array) -> Array:
        starts, dirs = [], []
        for frac in fracs:
            o, e1, e2, _ = _neck_frame(an, float(frac))
            dirs.append(np.cos(th)[:, None] * e1 + np.sin(th)[:, None] * e2)
            starts.append(np.tile(o, (n_neck, 1)))
        st, di = np.concatenate(starts), np.concatenate(dirs)
        r = bisect_outward(fld, st, di)
        return (st + r[:, None] * di).reshape(len(fracs), n_neck, 3)

    neck0 = neck_rows_at(np.array([0.0]))[0]
    neck_spacing = float(np.mean(np.linalg.norm(neck0 - np.roll(neck0, 1, axis=0), axis=1)))

    # --- background directions
    face_dir = np.array([0.0, -2.0, 9.0]) - RAY_CENTRE
    n_bg = detail.count_surface(11000, 800)
    n_patch = detail.count(11000, 800)  # the patches' lattices: as dense as without a coarser surface
    bg = _fibonacci_dirs(n_bg, face_dir, 0.5)
    # The nose's sides stand almost parallel to the rays, so an even spread of directions samples them with
    # long slivers (stair-stepped shading); around the mouth's O-grid the spread is too sparse for its outer
    # ring. Denser lattices replace the spread there (see _dense_patches).
    patches = _dense_patches(an)
    dense = [bg[~np.any([inside(bg) for inside, _ in patches], axis=0)]]
    for k, (inside, factor) in enumerate(patches):
        fine = _fibonacci_dirs(int(n_patch * factor), face_dir, 0.5)
        # where patches overlap, the first one's lattice is kept
        taken = np.any([earlier(fine) for earlier, _ in patches[:k]], axis=0) if k else np.zeros(len(fine), bool)
        dense.append(fine[inside(fine) & ~taken])
    bg = np.concatenate(dense)
    keep = np.ones(len(bg), bool)
    for sp in specs:
        outer = sp.ring(len(sp.steps) - 1)
        spacing = float(np.mean(np.linalg.norm(outer - np.roll(outer, 1, axis=0), axis=1)))
        keep &= ~sp.inside_outer(bg, 0.75 * spacing)
    bg = bg[keep]
    # the O-grid rings' rays are traced in the same batch as the background (fewer, larger field calls)
    ring_dirs = [[_plane_dir(sp.ring(k), sp.z_plane) for k in range(len(sp.steps))] for sp in specs]
    flat = np.concatenate([bg] + [d for per in ring_dirs for d in per])
    r_all = trace_inward(fld, RAY_CENTRE, flat, box=fld.bounds())
    r_bg, r_flat = r_all[: len(bg)], r_all[len(bg) :]
    p_bg = RAY_CENTRE + r_bg[:, None] * bg
    o, _, _, normal = _neck_frame(an, 0.0)
    above = (p_bg - o) @ normal > 0.8 * neck_spacing
    bg, p_bg = bg[above], p_bg[above]

    dir_list: list[Array] = [bg]
    pos_list: list[Array] = [p_bg]
    count = len(bg)

    def add(d: Array, pos: Array) -> Array:
        nonlocal count
        dir_list.append(d)
        pos_list.append(pos)
        idx = np.arange(count, count + len(d))
        count += len(d)
        return idx

    # --- O-grid rings (outermost ring first, it joins the hull); all rays traced in one batch
    ring_idx: dict[str, list[Array]] = {}
    at = 0
    for sp, per in zip(specs, ring_dirs, strict=True):
        K = len(sp.steps) - 1
        rows: list[Array] = [np.empty(0, int)] * (K + 1)
        rs = []
        for d in per:
            rs.append(r_flat[at : at + len(d)])
            at += len(d)
        for k in range(K, -1, -1):
            d = per[k]
            r = rs[k]
            tuck_table = EYE_TUCK if sp.name.startswith("eye") else MOUTH_TUCK
            if k < len(tuck_table):
                if sp.name.startswith("eye"):
                    centre = np.array(an.eye) * np.array([1.0 if sp.name == "eye_L" else -1.0, 1.0, 1.0])
                    # the margin rests on a sphere just outside the eyeball (a film of tear fluid)
                    t_hit, hit = _eyeball_hit(d, centre, an.eye_radius + 0.07)
                    target = np.where(hit, t_hit, r - 0.3)
                    target = np.minimum(target, r - 0.04)
                else:
                    # shallower toward the corners: a full-depth fold there reads as a cut past the lips
                    target = r - MOUTH_DEPTH * (1.0 - 0.92 * np.abs(np.cos(sp.t)) ** 4)
                r = r - tuck_table[k] * (r - target)
            rows[k] = add(d, RAY_CENTRE + r[:, None] * d)
        ring_idx[sp.name] = rows
    neck_dirs = (neck0 - RAY_CENTRE) / np.linalg.norm(neck0 - RAY_CENTRE, axis=1, keepdims=True)
    neck_ring = add(neck_dirs, neck0)

    dirs = np.concatenate(dir_list)
    pos = np.concatenate(pos_list)

    # --- hull of everything that is not inside an O-grid
    n_hull = len(bg)
    hull_members = [np.arange(n_hull)] + [ring_idx[sp.name][-1] for sp in specs] + [neck_ring]
    hull_ids = np.concatenate(hull_members)
    from scipy.spatial import ConvexHull  # here: importing scipy.spatial costs ≈ 0.35 s, and only generating needs it

    hull = ConvexHull(dirs[hull_ids])
    tri = hull_ids[hull.simplices]
    group = np.full(len(dirs), -1)
    for gi, members in enumerate(hull_members[1:]):
        group[members] = gi
    g = group[tri]
    inside_hole = (g[:, 0] >= 0) & (g[:, 0] == g[:, 1]) & (g[:, 1] == g[:, 2])
    faces = [tri[~inside_hole]]

    openings: dict[str, Opening] = {}
    for sp in specs:
        rows = np.array(ring_idx[sp.name])
        faces.append(_grid_faces(rows))
        openings[sp.name] = Opening(sp.name, rows, sp.t)

    # --- neck tube below the jaw-line ring
    length = max(an.neck_back_y, an.neck_front_y) - an.neck_bottom_y
    n_rows = max(3, int(round(length / (neck_spacing * 1.1))))
    neck_rows = [neck_ring]
    tube = neck_rows_at(np.arange(1, n_rows + 1) / n_rows)
    for pts in tube:
        d = (pts - RAY_CENTRE) / np.linalg.norm(pts - RAY_CENTRE, axis=1, keepdims=True)
        neck_rows.append(add(d, pts))
    dirs = np.concatenate(dir_list)
    pos = np.concatenate(pos_list)
    neck_arr = np.array(neck_rows)
    faces.append(_grid_faces(neck_arr))

    all_faces = _orient(np.concatenate(faces), dirs)
    skin = Skin(positions=pos, directions=dirs, faces=all_faces, openings=openings, neck_rows=neck_arr)
    return skin, fld


def vertex_normals(positions: Array, faces: Array) -> Array:
    fn = np.cross(
        positions[faces[:, 1]] - positions[faces[:, 0]], positions[faces[:, 2]] - positions[faces[:, 0]]
    )
    vn = np.zeros_like(positions)
    for k in range(3):
        np.add.at(vn, faces[:, k], fn)
    return vn / np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-12)
