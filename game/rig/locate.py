"""Finding the landmarks of a new head: the generated default head is the template (it knows its landmarks), its
front view is registered onto the new head's (``register``), and every landmark is carried across — points on
the skin land on the new head's skin, inner points (eye centres, the jaw hinge) keep their depth below it. Eye
corners, lip corners and brows are then refined on the new head itself: from the eye openings (or a closed eye's
lid line) and eyeball objects, the lip line, the brow hair of the texture, and where no brow hair shows, the
brow's outer end from the skin's depth; brows are kept within what real brows do, relative to the eyes."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
from scipy import ndimage

from engine.core.yamlio import load_yaml
from engine.geometry.mesh import MeshData, build_mesh, frame_matrix
from engine.geometry.objfile import ObjData, read_obj
from game import ROOT
from game.rig.heightmap import HeightMap, render
from game.rig.mouth import midline_lips
from game.rig.register import demons, filled, relief

Array = np.ndarray
TEMPLATE_OBJ = ROOT / "data" / "head" / "head.obj"
TEMPLATE_LANDMARKS = ROOT / "data" / "head" / "landmarks.yaml"
# The front view compared, in template centimetres around the nose tip (x right, y up): brows to chin.
BOX_X, BOX_Y = (-8.0, 8.0), (-10.5, 8.0)
STEP = 0.1  # cm per pixel
RELIEF_SIGMA = 1.0  # cm: features smaller than this are kept, the skull's curvature goes
SURFACE = 0.3  # cm: template landmarks closer than this to the frontmost surface are on the skin
OPEN_CREASE = 0.3  # cm: how deep an open slit (a hole in the skin) counts as a crease
BALL_SEEN = 0.02  # cm: an eyeball this far in front of the skin shows through the eye opening
CORNER_BAND = 0.3  # of an eye opening's height: how far from its long axis its corners may lie
SLIT_SHIFT = 1.5  # cm: the furthest the lip slit found on the midline may lie from where the registration put it
HOLE_DEPTH = 1.6  # cm: seen through a hole, the skin is this far behind its rim (a nose side wall is not)
# cm: how far behind the outer eye corner a brow without hair ends (measured: ICT-FaceKit's artist landmarks 0.69,
# the Lee Perry-Smith scan's brow hair 0.47, the generated head 0.65)
BROW_TAIL_DEPTH = 0.6
# Where real brows are, in outer-eye-corner distances, on the Lee Perry-Smith scan's hair, the generated head,
# ICT-FaceKit's artist landmarks and the mean iBUG-68 face of OpenFace's align_dlib; a brow found without hair,
# or a head whose hair fades out, is kept a little inside what they all do:
BROW_HEAD_FLOOR = 0.15  # the head above the inner eye corner (they: 0.16, 0.22, 0.30, 0.20)
BROW_HEAD_INSIDE = 0.06  # the head medial of the inner eye corner (0.08 and 0.13, 0.067, 0.075, 0.067 and 0.085)
BROW_TAIL_FLOOR = 0.12  # the tail above the outer eye corner (0.12-0.13, 0.13, 0.20, 0.15-0.16)
BROW_TAIL_DROP = 0.10  # the tail below the head (0.065-0.068, 0.085, 0.080, 0.014-0.030)
# cm: RMS depth difference of a brow region from its mirror image below which a head is symmetric (ICT-FaceKit and
# MakeHuman 0.002 and 0.000, ICT turned 10° and straightened 0.09, the scan of a real face 0.17)
MIRROR_TOLERANCE = 0.05
CLOSED_LID_CREASE = 0.03  # cm: a closed eye's lid line is a groove at least this deep (the scan's: 0.1-0.3)

Progress = Callable[[str], None]


@dataclass
class Head:
    """A mesh in the scene frame (x the viewer's right, y up, z front), with each triangle's part."""

    obj: ObjData
    mesh: MeshData
    frame: Array  # rows right, up, front in OBJ coordinates
    coords: Array  # (P, 3) frame coordinates of the OBJ's v lines
    triangle_part: Array  # (F,) index into ``parts``
    parts: list[str]
    drawn: Array  # position indices some triangle uses (a v line no face names is not part of the head)

    def turned(self, up: str, front: str) -> Head:
        """The same mesh seen with other axes."""
        return self.seen(frame_matrix(up, front))

    def rotated(self, turn: Array) -> Head:
        """The same mesh seen in a frame turned by ``turn`` (a rotation of frame coordinates)."""
        return self.seen(turn @ self.frame)

    def seen(self, frame: Array) -> Head:
        return replace(self, frame=frame, coords=self.mesh.rest @ frame.T)


def load_head(path: Path | str | ObjData, up: str = "+y", front: str = "+z") -> Head:
    obj = path if isinstance(path, ObjData) else read_obj(path)
    parts = [name for name, part in obj.parts.items() if part.materials]
    mesh = build_mesh(obj, parts, "+y", "+z")
    groups = sorted(mesh.groups, key=lambda g: g.first)  # triangles are stored group after group
    triangle_part = np.concatenate([np.full(g.count // 3, parts.index(g.part), dtype=np.int64) for g in groups])
    return Head(obj, mesh, np.eye(3), mesh.rest, triangle_part, parts, np.unique(mesh.triangles)).turned(up, front)


def nose_tip(head: Head) -> Array:
    """The frontmost point near the symmetry plane: in profile, the nose stands out in front of everything."""
    pts = head.coords[head.drawn]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    middle = 0.5 * (lo[0] + hi[0])
    near = pts[np.abs(pts[:, 0] - middle) <= 0.04 * (hi[0] - lo[0])]
    if len(near) == 0:  # a mesh with nothing near its middle plane
        near = pts
    return near[np.argmax(near[:, 2])]


def front_view(head: Head, origin: Array, scale: float, step: float = STEP) -> HeightMap:
    """The head's height map in template centimetres: frame coordinates minus ``origin``, divided by ``scale``."""
    coords = (head.coords - origin) / scale
    width = int(round((BOX_X[1] - BOX_X[0]) / step)) + 1
    height = int(round((BOX_Y[1] - BOX_Y[0]) / step)) + 1
    return render(coords, head.mesh.triangles, BOX_X[0], BOX_Y[1], step, width, height)


def sagittal_profile(head: Head, origin: Array, extent: float) -> tuple[Array, Array]:
    """(y, z) of the frontmost surface along the midline, relative to ``origin``, over ±``extent`` in y."""
    coords = head.coords - origin
    step = extent / 200.0
    hm = render(coords, head.mesh.triangles, -3 * step, extent, step, 7, 401)
    with warnings.catch_warnings():  # rows above the head or below the neck are empty: NaN, on purpose
        warnings.simplefilter("ignore", RuntimeWarning)
        z = np.nanmedian(hm.depth, axis=1)
    y = extent - np.arange(401) * step
    return y[::-1], z[::-1]


@dataclass
class Template:
    head: Head
    landmarks: dict[str, Array | float]  # frame coordinates (cm) relative to the nose tip; eye_radius a float
    view: HeightMap
    relief: Array
    profile: tuple[Array, Array]


def load_template() -> Template:
    head = load_head(TEMPLATE_OBJ, "+y", "+z")
    tip = nose_tip(head)
    marks: dict[str, Array | float] = {}
    for name, value in load_yaml(TEMPLATE_LANDMARKS).items():
        marks[name] = float(value) if not isinstance(value, list) else np.asarray(value, float) @ head.frame.T - tip
    view = front_view(head, tip, 1.0)
    y, z = sagittal_profile(head, tip, 12.0)
    return Template(head, marks, view, relief(view.depth, RELIEF_SIGMA / STEP), (y, z))


@dataclass
class Located:
    landmarks: dict[str, Array | float]  # OBJ coordinates (and eye_radius in OBJ units)
    scale: float  # OBJ units per template centimetre
    origin: Array  # the nose tip, frame coordinates
    view: HeightMap  # the head's front view in template centimetres
    displacement: Array  # (2, H, W) template pixel -> head pixel
    fit: float  # correlation of the template's relief with the head's, registered: a face scores > 0.6
    frame: Array  # the head's frame (Head.frame): OBJ coordinates @ frame.T are frame coordinates
    features: list[str] = field(default_factory=list)  # what was found on the head itself: "eye R", "mouth"…

    def seen(self, name: str) -> Array:
        """A landmark in the view's coordinates: template centimetres from the nose tip, the face along +z."""
        return (np.asarray(self.landmarks[name]) @ self.frame.T - self.origin) / self.scale

    def placed(self, point: Array) -> Array:
        """A point in the view's coordinates back in the OBJ's."""
        return (self.origin + np.asarray(point) * self.scale) @ self.frame

    def put_on_skin(self, name: str, skin_view: HeightMap, x: float, y: float, fallback_z: float) -> None:
        """Landmark ``name`` at (x, y) of the view, at the skin's depth there (``fallback_z`` where none shows)."""
        z = skin_view.sample(np.array([[x, y]]))[0]
        self.landmarks[name] = self.placed(np.array([x, y, z if np.isfinite(z) else fallback_z]))


def locate(head: Head, template: Template, scale: float, progress: Progress = lambda _: None) -> Located:
    """Every template landmark on ``head`` (turned so that its face looks along +z), ``scale`` OBJ units per
    template centimetre (from ``orient.profile_fit``)."""
    tip = nose_tip(head)
    scale = refine_scale(head, template, tip, scale)
    progress(f"scale {scale:.4g} OBJ units per cm of the template (profile, then front view)")
    view = front_view(head, tip, scale)
    moving = relief(view.depth, RELIEF_SIGMA / STEP)
    weight = (~np.isnan(view.depth) & ~np.isnan(template.view.depth)).astype(np.float64)
    u = demons(template.relief, moving, weight)
    progress("front views registered")
    fit = registration_fit(template, moving, u)
    marks: dict[str, Array | float] = {}
    frame = head.frame
    for name, value in template.landmarks.items():
        if isinstance(value, float):
            marks[name] = value * scale
            continue
        rel = transfer(value, template, view, u)
        marks[name] = (tip + rel * scale) @ frame
    located = Located(marks, scale, tip, view, u, fit, frame)
    hole, skin_view = openings(head, located, skin_parts(head, view))
    closed = []
    for side in ("R", "L"):
        if refine_eye(head, located, side, hole, skin_view):
            located.features.append(f"eye {side}")
            progress(f"eye {side}: corners and lids from the eye opening")
        elif refine_closed_eye(head, located, side, skin_view):
            closed.append(side)
            located.features.append(f"eye {side}")
            progress(f"eye {side}: closed, corners from the lid line")
    if refine_mouth(head, located, hole, skin_view):
        located.features.append("mouth")
        progress("mouth: corners from the lip line")
    texture = front_texture(head, view)
    hair = refine_brows(head, located, texture, closed) if texture is not None else []
    if hair:
        progress(f"brows {'/'.join(hair)}: ends from the texture")
    bare = [side for side in ("R", "L") if side not in hair]
    bound_brow_heads(located, skin_view)
    if bare:
        floor_brow_heads(located, bare, skin_view)
    shaped = [side for side in bare if brow_tail(head, located, side, skin_view)]
    if shaped:
        progress(f"brows {'/'.join(shaped)}: no brow hair, outer ends where the brow ridge turns back")
    if bare == ["R", "L"] and mirror_brows(located, skin_view):
        progress("brows: a mirror-symmetric head, both sides averaged")
    return located


def refine_scale(head: Head, template: Template, tip: Array, scale: float) -> float:
    """The profile's scale corrected by the front view: the factor (±35 %) whose relief correlates best with the
    template's, on coarse views (a chin or a forehead can fool the profile; the eyes and mouth cannot)."""
    coarse = 4
    small = template.relief[::coarse, ::coarse]
    face = ~np.isnan(template.view.depth[::coarse, ::coarse])
    best = (-2.0, scale)
    for factor in np.exp(np.linspace(-0.3, 0.3, 13)):
        view = front_view(head, tip, scale * factor, STEP * coarse)
        rel = relief(view.depth, RELIEF_SIGMA / (STEP * coarse))
        rel = rel[: small.shape[0], : small.shape[1]]
        if rel.shape != small.shape or rel[face].std() == 0.0:
            continue
        corr = float(np.corrcoef(rel[face], small[face])[0, 1])
        if corr > best[0]:
            best = (corr, scale * factor)
    return best[1]


def registration_fit(template: Template, moving: Array, u: Array) -> float:
    rows, cols = np.mgrid[0:moving.shape[0], 0:moving.shape[1]].astype(np.float64)
    warped = ndimage.map_coordinates(moving, [rows + u[0], cols + u[1]], order=1, mode="nearest")
    face = ~np.isnan(template.view.depth)
    if warped[face].std() == 0.0:
        return 0.0
    return float(np.corrcoef(warped[face], template.relief[face])[0, 1])


def transfer(point: Array, template: Template, view: HeightMap, u: Array) -> Array:
    """A template landmark (cm, relative to the nose tip) on the head (template cm, relative to its nose tip)."""
    col, row = template.view.pixel(point[:2])[0]
    du = [ndimage.map_coordinates(u[k], [[row], [col]], order=1, mode="nearest")[0] for k in (0, 1)]
    xy = view.xy(np.array([row + du[0]]), np.array([col + du[1]]))[0]
    surface_template = template.view.sample(point[None, :2])[0]
    surface_head = view.sample(xy[None])[0]
    below = surface_template - point[2] if np.isfinite(surface_template) else 0.0
    if not np.isfinite(surface_head):
        surface_head = point[2] + below
    z = surface_head - below if below > SURFACE else surface_head
    return np.array([xy[0], xy[1], z])


def eye_parts(head: Head, center: Array, scale: float) -> list[str]:
    """Parts that are an eyeball near ``center`` (frame coordinates): compact, about the template eye's size,
    centred within a centimetre of it."""
    out = []
    for name in head.parts:
        index = head.mesh.part_positions[name]
        if len(index) < 8:
            continue
        pts = head.coords[index]
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        size = float(np.max(hi - lo)) / scale
        if 1.2 < size < 3.6 and np.linalg.norm(0.5 * (lo + hi) - center) / scale < 1.0:
            out.append(name)
    return out


def skin_parts(head: Head, view: HeightMap) -> list[str]:
    """The parts that make the face's surface — each shows in at least a tenth of the front view — and the parts
    welded to them (a back of the head that shares the face's boundary vertices)."""
    shown = view.triangle[view.triangle >= 0]
    counts = np.bincount(head.triangle_part[shown], minlength=len(head.parts))
    skin = [name for name, n in zip(head.parts, counts, strict=True) if n >= 0.1 * max(len(shown), 1)]
    welded = True
    while welded:
        welded = False
        joined = np.concatenate([head.mesh.part_positions[p] for p in skin])
        for name in head.parts:
            if name not in skin and np.isin(head.mesh.part_positions[name], joined).sum() >= 8:
                skin.append(name)
                welded = True
    return [name for name in head.parts if name in skin]


def openings(head: Head, located: Located, skin: list[str]) -> tuple[Array, HeightMap]:
    """Where the skin parts alone leave a hole in the front view (an open eye or mouth): a boolean image, and
    the skin-only view it was found on."""
    ids = [head.parts.index(p) for p in skin]
    triangles = head.mesh.triangles[np.isin(head.triangle_part, ids)]
    coords = (head.coords - located.origin) / located.scale
    view = located.view
    skin_view = render(coords, triangles, view.x0, view.y0, view.step, view.depth.shape[1], view.depth.shape[0])
    depth = skin_view.depth
    around = ndimage.grey_dilation(np.nan_to_num(depth, nan=-1e9), size=int(round(1.2 / view.step)))
    hole = np.isnan(depth) | (depth < around - HOLE_DEPTH)  # through the hole: far behind the rim around it
    return hole, skin_view


def refine_eye(head: Head, located: Located, side: str, hole: Array, skin_view: HeightMap) -> bool:
    """Corners and lid margins from the eye opening in the skin, eye centre and radius from an eyeball object,
    where the head has them. Returns whether the opening was found."""
    frame = head.frame
    marks = located.landmarks
    view = located.view
    center = located.seen(f"eye_{side}_center")
    balls = eye_parts(head, center * located.scale + located.origin, located.scale)
    if balls:
        pts = head.coords[head.mesh.positions_of(balls)]
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        marks[f"eye_{side}_center"] = 0.5 * (lo + hi) @ frame
        marks["eye_radius"] = 0.5 * float(np.median(hi - lo))
        center = (0.5 * (lo + hi) - located.origin) / located.scale
        # with an eyeball the opening is where it shows in front of the skin, or where the skin seen lies behind
        # the ball (the inside of the skull through a gap at the lid): a deep-set eye's orbit beside the nose
        # bridge lies far behind the rim around it but is skin in front of the ball, and joined the opening as
        # a spur
        back = center[2] - marks["eye_radius"] / located.scale
        skin = skin_view.depth
        with np.errstate(invalid="ignore"):
            hole = hole & (np.isnan(skin) | (view.depth > skin + BALL_SEEN) | (skin < back))
    labels, count = ndimage.label(hole)
    if count == 0:
        return False
    c, r = view.pixel(center[:2])[0]
    rows, cols = np.nonzero(labels)
    near = np.hypot(rows - r, cols - c) < 1.2 / view.step  # an opening within 1.2 cm of the eye centre
    if not near.any():
        return False
    label = np.bincount(labels[rows[near], cols[near]]).argmax()
    rows, cols = np.nonzero(labels == label)
    xy = view.xy(rows, cols)
    if np.ptp(xy[:, 0]) > 5.0 or np.ptp(xy[:, 0]) < 1.0:  # not an eye-sized opening
        return False
    inner_sign = 1.0 if side == "R" else -1.0  # the inner corner is toward the midline (x = 0)
    outer, inner = eye_corners(xy, inner_sign)
    top, bottom = lid_margins(xy, center[0], view.step)
    edge = view.step

    def on_skin(point: Array) -> Array:
        # the lid margin or corner: the skin just beyond the opening's edge
        z = skin_view.sample(point[None])[0]
        if not np.isfinite(z):
            z = view.sample(point[None])[0]
        return located.placed(np.array([point[0], point[1], z]))

    marks[f"eye_{side}_outer"] = on_skin(outer + [-inner_sign * edge, 0.0])
    marks[f"eye_{side}_inner"] = on_skin(inner + [inner_sign * edge, 0.0])
    marks[f"lid_{side}_upper"] = on_skin(top + [0.0, edge])
    marks[f"lid_{side}_lower"] = on_skin(bottom - [0.0, edge])
    return True


def lid_margins(xy: Array, x: float, step: float) -> tuple[Array, Array]:
    """The top and bottom of an eye opening (its pixels' view coordinates) in its pixel column nearest the eye
    centre ``x``. The highest pixel of the five columns around it lay off the centre to one side on one eye and
    to the other on the other (a lid's arc is flat there), which made a symmetric head's lids turn by different
    angles."""
    keys = np.round((xy[:, 0] - x) / step).astype(np.int64)
    column = xy[keys == keys[np.argmin(np.abs(keys))]]
    return column[np.argmax(column[:, 1])], column[np.argmin(column[:, 1])]


def eye_corners(xy: Array, inner_sign: float) -> tuple[Array, Array]:
    """The outer and inner ends of an eye opening (its pixels' view coordinates): the extremes along the
    opening's long axis among the pixels near that axis, where the lids meet. A deep-set eye's orbit beside the
    nose bridge can join the opening as a spur above the inner corner; the plain extreme x was its tip."""
    centre = xy.mean(axis=0)
    _, vectors = np.linalg.eigh(np.cov((xy - centre).T))
    axis = vectors[:, 1] * np.sign(vectors[0, 1] or 1.0)  # the long axis, pointing to +x
    across = np.array([-axis[1], axis[0]])
    along, off = (xy - centre) @ axis, (xy - centre) @ across
    low, high = np.percentile(off, [5, 95])
    near = np.abs(off - 0.5 * (low + high)) <= max(CORNER_BAND * (high - low), 0.15)
    ends = xy[near]
    along = along[near] * inner_sign
    return ends[np.argmin(along)], ends[np.argmax(along)]


def line_ends(strong: Array, mid: int, gap: int) -> tuple[int, int]:
    """How far a crease (``strong`` per column) runs either way from column ``mid``: to the last strong column
    before more than ``gap`` weak ones in a row."""
    def end(direction: int) -> int:
        i, weak = mid, 0
        while 0 <= i + direction < len(strong) and weak <= gap:
            i += direction
            weak = 0 if strong[i] else weak + 1
        return i - direction * weak

    return end(-1), end(1)


def refine_closed_eye(head: Head, located: Located, side: str, skin_view: HeightMap) -> bool:
    """Eye corners of a closed eye (no opening in the skin): the ends of the lid line, the crease where the lids
    meet, followed out from the eye's middle column by column until it fades. Returns whether a lid line was
    found."""
    marks = located.landmarks
    view = located.view

    inner, outer, centre = (located.seen(f"eye_{side}_{name}") for name in ("inner", "outer", "center"))
    top, bottom = located.seen(f"lid_{side}_upper")[1], located.seen(f"lid_{side}_lower")[1]
    depth = ndimage.gaussian_filter(filled(skin_view.depth), 0.5)
    crease = 0.5 * (np.roll(depth, 1, axis=0) + np.roll(depth, -1, axis=0)) - depth  # a groove one pixel wide
    toward_middle = 1.0 if side == "R" else -1.0
    width = abs(inner[0] - outer[0])
    x_lo, x_hi = sorted((inner[0] + toward_middle * 0.5 * width, outer[0] - toward_middle * 0.5 * width))
    cols = np.arange(int(view.pixel([[x_lo, 0.0]])[0, 0]), int(view.pixel([[x_hi, 0.0]])[0, 0]) + 1)
    cols = cols[(cols >= 0) & (cols < depth.shape[1])]
    # the closed lids meet low: the lid line sags below where an open eye's lower lid is carried to
    row_top = int(round(view.pixel([[0.0, top + 0.3]])[0, 1]))
    row_bottom = int(round(view.pixel([[0.0, bottom - 1.0]])[0, 1]))
    if len(cols) < 10 or row_bottom - row_top < 3 or row_top < 1 or row_bottom >= depth.shape[0] - 1:
        return False
    x = view.x0 + cols * view.step
    mid = int(np.argmin(np.abs(x - centre[0])))
    band = crease[row_top:row_bottom + 1, cols]
    rows = np.zeros(len(cols), dtype=int)
    strength = np.zeros(len(cols))
    central = np.abs(x - centre[0]) < 0.25 * width
    if not central.any():
        return False
    rows[mid] = int(np.argmax(band[:, central].sum(axis=1)))  # the long groove across the eye's middle
    strength[mid] = band[rows[mid], mid]

    def track(direction: int) -> None:
        # the lid line is continuous: each column's crease within a pixel of its neighbour's
        i = mid
        while 0 <= i + direction < len(cols):
            i += direction
            lo, hi = max(rows[i - direction] - 1, 0), min(rows[i - direction] + 2, band.shape[0])
            rows[i] = lo + int(np.argmax(band[lo:hi, i]))
            strength[i] = band[rows[i], i]

    track(-1)
    track(1)
    level = float(np.median(strength[central]))
    if level < CLOSED_LID_CREASE:
        return False
    threshold = 0.3 * level

    ends = line_ends(strength >= threshold, mid, int(0.2 / view.step))
    found = (ends[1] - ends[0]) * view.step
    if not 0.6 * width < found < 1.5 * width:
        return False

    def on_skin(i: int) -> Array:
        point = np.array([x[i], view.y0 - (row_top + rows[i]) * view.step])
        z = skin_view.sample(point[None])[0]
        if not np.isfinite(z):
            z = view.sample(point[None])[0]
        return located.placed(np.array([point[0], point[1], z]))

    # R: the inner corner is toward the midline, +x; L: toward -x
    first, last = on_skin(ends[0]), on_skin(ends[1])
    marks[f"eye_{side}_inner"], marks[f"eye_{side}_outer"] = (last, first) if side == "R" else (first, last)
    return True


def refine_mouth(head: Head, located: Located, hole: Array, skin_view: HeightMap) -> bool:
    """Lip corners and mouth centre from the mouth slit found on the head: the horizontal crease (or opening)
    between the lips, followed out from the middle until it fades. Returns whether a slit was found."""
    marks = located.landmarks
    view = located.view

    right, left = located.seen("lip_corner_R")[:2], located.seen("lip_corner_L")[:2]
    middle = 0.5 * (located.seen("upper_lip_center")[:2] + located.seen("lower_lip_center")[:2])
    depth = ndimage.gaussian_filter(filled(skin_view.depth), 0.5)
    lips = midline_lips(skin_view, hole, depth)
    if lips is not None and abs(lips.slit - middle[1]) >= SLIT_SHIFT:
        lips = None
    if lips is not None:  # the registration's lips moved onto the slit found on the midline
        shift = np.array([0.0, lips.slit - middle[1]])
        right, left, middle = right + shift, left + shift, middle + shift
    k = max(int(round(0.25 / view.step)), 1)
    crease = 0.5 * (np.roll(depth, k, axis=0) + np.roll(depth, -k, axis=0)) - depth
    crease = np.minimum(crease, OPEN_CREASE)  # a deep slit and an open one count alike
    crease[hole] = OPEN_CREASE
    half = 0.5 * (left[0] - right[0])
    cols = np.arange(int(view.pixel([[middle[0] - 1.6 * half, 0.0]])[0, 0]),
                     int(view.pixel([[middle[0] + 1.6 * half, 0.0]])[0, 0]) + 1)
    cols = cols[(cols >= 0) & (cols < depth.shape[1])]
    if len(cols) < 10:
        return False
    x = view.x0 + cols * view.step
    line_y = np.interp(x, [right[0], middle[0], left[0]], [right[1], middle[1], left[1]])
    band = int(round(0.6 / view.step))
    rows0 = ((view.y0 - line_y) / view.step).round().astype(int)
    strength = np.zeros(len(cols))
    best = np.zeros(len(cols), dtype=int)
    for i, (c, r0) in enumerate(zip(cols, rows0, strict=True)):
        rows = np.arange(max(r0 - band, 0), min(r0 + band + 1, depth.shape[0]))
        if len(rows) == 0:
            continue
        j = int(np.argmax(crease[rows, c]))
        strength[i], best[i] = crease[rows[j], c], rows[j]
    centre = np.abs(x - middle[0]) < 0.8 * half
    if not centre.any() or np.median(strength[centre]) <= 0.02:
        return False
    threshold = 0.3 * float(np.median(strength[centre]))
    mid = int(np.argmin(np.abs(x - middle[0])))

    ends = line_ends(strength >= threshold, mid, int(0.3 / view.step))
    width = (ends[1] - ends[0]) * view.step
    if not 0.5 * (left[0] - right[0]) < width < 2.0 * (left[0] - right[0]):
        return False

    def on_skin(i: int, height: float | None = None) -> Array:
        # on the lip line: the lips' surface just above and below the slit (an open slit has no skin itself)
        point = np.array([x[i], view.y0 - best[i] * view.step if height is None else height])
        around = skin_view.sample(np.array([point + [0.0, 0.2], point - [0.0, 0.2]]))
        z = float(np.nanmean(around)) if np.isfinite(around).any() else view.sample(point[None])[0]
        return located.placed(np.array([point[0], point[1], z]))

    marks["lip_corner_R"], marks["lip_corner_L"] = on_skin(ends[0]), on_skin(ends[1])
    # the middle of the slit on the midline (of the opening, where the mouth is open: the crease search keeps
    # to its upper rim)
    marks["mouth_center"] = on_skin(mid, lips.slit if lips is not None else None)
    for name, height in (("upper_lip_center", lips and lips.upper), ("lower_lip_center", lips and lips.lower)):
        if height is not None:  # the lip's most forward point on the midline: where its red begins
            point = np.array([x[mid], height])
            z = skin_view.sample(point[None])[0]
            if np.isfinite(z):
                marks[name] = located.placed(np.array([point[0], point[1], z]))
    return True


def front_texture(head: Head, view: HeightMap) -> Array | None:
    """Luminance of the diffuse texture each pixel of the front view shows (NaN where untextured), or None
    when the head has no texture at all."""
    from PIL import Image

    shown = view.triangle >= 0
    corners = head.mesh.indices.reshape(-1, 3)
    groups = sorted(head.mesh.groups, key=lambda g: g.first)
    out = np.full(view.depth.shape, np.nan)
    found = False
    for g in groups:
        path = g.material.diffuse_map
        if path is None:
            continue
        try:
            image = np.asarray(Image.open(path).convert("L"), dtype=np.float64) / 255.0
        except OSError:
            continue
        first, last = g.first // 3, (g.first + g.count) // 3
        mask = shown & (view.triangle >= first) & (view.triangle < last)
        if not mask.any():
            continue
        found = True
        tri = view.triangle[mask]
        l1, l2 = view.bary[mask, 0], view.bary[mask, 1]
        uv = head.mesh.vertex_uv[corners[tri]].astype(np.float64)  # (n, 3, 2)
        u = (1 - l1 - l2) * uv[:, 0, 0] + l1 * uv[:, 1, 0] + l2 * uv[:, 2, 0]
        v = (1 - l1 - l2) * uv[:, 0, 1] + l1 * uv[:, 1, 1] + l2 * uv[:, 2, 1]
        h, w = image.shape
        col = np.clip(((u % 1.0) * w).astype(int), 0, w - 1)
        row = np.clip(((1.0 - v % 1.0) * h).astype(int), 0, h - 1)
        out[mask] = image[row, col]
    return out if found else None


def refine_brows(head: Head, located: Located, texture: Array, closed: list[str] | None = None) -> list[str]:
    """Brow ends and middles from the dark band of brow hair the texture shows above each eye (the sides in
    ``closed`` have closed eyes: the band starts above the eye corners, as the carried upper lid is not on the
    head there). Returns the sides refined."""
    marks = located.landmarks
    view = located.view

    if not np.isfinite(texture).any():
        return []
    skin_tone = float(np.nanmedian(texture))  # most of a face is skin
    if skin_tone <= 0.05:
        return []
    dark = ndimage.gaussian_filter(np.nan_to_num((skin_tone - texture) / skin_tone, nan=0.0), 1.5)
    done = []
    for side, toward_middle in (("R", 1.0), ("L", -1.0)):
        inner, outer = located.seen(f"eye_{side}_inner"), located.seen(f"eye_{side}_outer")
        lid = located.seen(f"lid_{side}_upper")
        # from 1.5 cm inside the inner eye corner (a brow's head can start that far in, as the scan's right one
        # does), but never past the midline's 0.2 cm (the other brow), to 1.8 cm beyond the outer corner
        start = inner[0] + toward_middle * 1.5
        start = min(start, -0.2) if side == "R" else max(start, 0.2)
        xs = np.arange(min(start, outer[0] - toward_middle * 1.8), max(start, outer[0] - toward_middle * 1.8),
                       view.step)
        # above the lashes of an open eye's upper lid; a closed eye has no lid margin up there, and its brow's
        # tail may come down to 1 cm above the corners
        floor = max(inner[1], outer[1]) if side in (closed or []) else lid[1]
        ys = floor + np.arange(0.5, 3.5, view.step)
        cols = view.pixel(np.column_stack([xs, np.zeros_like(xs)]))[:, 0].round().astype(int)
        rows = view.pixel(np.column_stack([np.zeros_like(ys), ys]))[:, 1].round().astype(int)
        ok_c = (cols >= 0) & (cols < dark.shape[1])
        ok_r = (rows >= 0) & (rows < dark.shape[0])
        if ok_c.sum() < 10 or ok_r.sum() < 10:
            continue
        xs, cols, ys, rows = xs[ok_c], cols[ok_c], ys[ok_r], rows[ok_r]
        patch = dark[np.ix_(rows, cols)]
        strength = patch.max(axis=0)
        centre_y = ys[patch.argmax(axis=0)]
        peak = float(strength.max())
        if peak < 0.3:  # no brow hair drawn: shading alone stays under 0.2, real brows reach 0.5-0.6
            continue
        # out to where the hair thins: the tail's scattered hairs down to a fifth of the brow's darkness, the
        # head's to a quarter (cut at 0.4, the scan's brow ends were 0.06-0.14 eye distances short; with the head
        # at a fifth too, its right brow head moved the frontalis sheet just past what calibrate.py corrects)
        brow = strength > 0.2 * peak
        labels, count = ndimage.label(brow)
        if count == 0:
            continue
        sizes = np.bincount(labels)[1:]
        run = np.nonzero(labels == 1 + int(np.argmax(sizes)))[0]
        if (xs[run[-1]] - xs[run[0]]) < 2.0:  # a brow is 4-6 cm long
            continue
        head_end = run[strength[run] > 0.25 * peak]
        head_end = head_end if len(head_end) else run
        ends = (head_end[0], run[-1]) if toward_middle < 0 else (head_end[-1], run[0])  # (inner, outer)

        for name, i in (("inner", ends[0]), ("outer", ends[1]), ("mid", run[len(run) // 2])):
            xy = np.array([xs[i], centre_y[i]])
            z = view.sample(xy[None])[0]
            marks[f"brow_{side}_{name}"] = located.placed(np.array([xy[0], xy[1], z]))
        done.append(side)
    return done


def brow_eye_distance(located: Located) -> float:
    return float(np.linalg.norm(located.seen("eye_R_outer")[:2] - located.seen("eye_L_outer")[:2]))


def bound_brow_heads(located: Located, skin_view: HeightMap) -> None:
    """A brow's head found or carried less than ``BROW_HEAD_INSIDE`` medial of the inner eye corner is moved
    level to that line, on the skin. The last hairs of a brow's head are sparse and barely darken a texture (the
    scan's right brow: its last 0.6 cm are as light as the skin between the brows, and the darkness found it
    0.02 eye distances medial of the corner)."""
    eyes = brow_eye_distance(located)
    for side, toward_middle in (("R", 1.0), ("L", -1.0)):
        name = f"brow_{side}_inner"
        point = located.seen(name)
        line = located.seen(f"eye_{side}_inner")[0] + toward_middle * BROW_HEAD_INSIDE * eyes
        if (line - point[0]) * toward_middle > 0.0:
            located.put_on_skin(name, skin_view, line, point[1], point[2])


def floor_brow_heads(located: Located, sides: list[str], skin_view: HeightMap) -> None:
    """A brow head carried from the template that sits lower above the inner eye corner found on the head than
    any real brow's does (``BROW_HEAD_FLOOR``) is raised to that height, on the skin: where a head's brow ridge
    is weak the registration can carry the template's brows down toward the orbit."""
    eyes = brow_eye_distance(located)
    for side in sides:
        name = f"brow_{side}_inner"
        point = located.seen(name)
        floor = located.seen(f"eye_{side}_inner")[1] + BROW_HEAD_FLOOR * eyes
        if point[1] < floor:
            located.put_on_skin(name, skin_view, point[0], floor, point[2])


def brow_tail(head: Head, located: Located, side: str, skin_view: HeightMap) -> bool:
    """The outer end of a brow the texture does not show (no brow hair, or no texture): followed out along the
    brow (the line from its middle through its end, carried from the template) until the skin lies
    ``BROW_TAIL_DEPTH`` behind the outer eye corner, where the brow ridge turns back toward the temple. Returns
    whether the end was moved.

    Why depth: the brow's height stays the template's, because the brow ridge's crest lies 0.5-0.9 cm above or
    below the brow hair on the heads that have hair, so the skin's shape does not say at which height a brow is
    drawn. But it says where the brow ends: on the heads with brows the tail sits 0.47-0.69 cm (of a
    template-sized head) behind the outer eye corner, at the side of the forehead where the skin turns back
    steeply (1-2 cm of depth per cm across), so a depth there pins the tail to about a millimetre along the brow,
    whatever the face's width or flatness.

    The line is kept within what real brows do (``BROW_TAIL_FLOOR``, ``BROW_TAIL_DROP``): where it runs lower,
    the path goes on level at the lowest height allowed. The registration carries a template brow's line, and
    on a head whose brow ridge differs from the template's it can tilt down (ICT-FaceKit's tails ended 0.11 and
    0.14 eye distances below the brows' heads, MakeHuman's 0.05 above the outer eye corners)."""
    marks = located.landmarks

    corner = located.seen(f"eye_{side}_outer")
    middle, tail = located.seen(f"brow_{side}_mid")[:2], located.seen(f"brow_{side}_outer")[:2]
    along = tail - middle
    if not np.linalg.norm(along) > 0.0:
        return False
    eyes = brow_eye_distance(located)
    lowest = max(corner[1] + BROW_TAIL_FLOOR * eyes, located.seen(f"brow_{side}_inner")[1] - BROW_TAIL_DROP * eyes)
    s = np.arange(0.5, 2.0, 0.01)  # up to twice the template's brow half-length, from its middle out
    points = middle + s[:, None] * along
    points[:, 1] = np.maximum(points[:, 1], lowest)
    depth = skin_view.sample(points)
    behind = np.nonzero(depth <= corner[2] - BROW_TAIL_DEPTH)[0]
    if len(behind) == 0 or not np.isfinite(depth[: behind[0] + 1]).all():
        return False
    point = points[behind[0]]
    marks[f"brow_{side}_outer"] = located.placed(np.array([*point, depth[behind[0]]]))
    return True


def mirror_brows(located: Located, skin_view: HeightMap) -> bool:
    """On a head whose brow region is its own mirror image about the eyes' midline (within
    ``MIRROR_TOLERANCE``), each brow point becomes the mean of itself and its mirrored twin: the registration
    is not symmetric (ICT-FaceKit's outer brow ends were carried 0.13 and 0.30 cm below the artist's), so a
    symmetric head's brows are placed from both sides at once. Returns whether the head was symmetric."""
    corners = [located.seen(f"eye_{s}_{e}") for s in ("R", "L") for e in ("inner", "outer")]
    middle = float(np.mean([c[0] for c in corners]))
    top = max(c[1] for c in corners)
    xs, ys = np.meshgrid(np.arange(0.5, 7.0, 0.1), np.arange(top - 1.0, top + 4.0, 0.1))
    right = skin_view.sample(np.column_stack([middle - xs.ravel(), ys.ravel()]))
    left = skin_view.sample(np.column_stack([middle + xs.ravel(), ys.ravel()]))
    both = np.isfinite(right) & np.isfinite(left)
    if both.mean() < 0.5 or float(np.sqrt(np.mean((right[both] - left[both]) ** 2))) > MIRROR_TOLERANCE:
        return False
    for end in ("inner", "mid", "outer"):
        r, l = located.seen(f"brow_R_{end}"), located.seen(f"brow_L_{end}")
        mean = 0.5 * (r + np.array([2.0 * middle - l[0], l[1], l[2]]))
        located.put_on_skin(f"brow_R_{end}", skin_view, mean[0], mean[1], mean[2])
        located.put_on_skin(f"brow_L_{end}", skin_view, 2.0 * middle - mean[0], mean[1], mean[2])
    return True
