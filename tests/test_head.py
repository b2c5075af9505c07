"""Tests of the generated default head (game.head): cache, mesh validity, landmarks, parameter sweep."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import cKDTree

import game.head as head
from game.head.landmarks import INNER_POINTS
from game.head.params import SPECS, HeadParams, load_params
from game.head.shape import RAY_CENTRE
from game.head.skin import Detail

DATA = Path(__file__).resolve().parents[1] / "data" / "head"
REQUIRED_LANDMARKS = [
    "brow_R_outer",
    "brow_R_mid",
    "brow_R_inner",
    "brow_L_inner",
    "brow_L_mid",
    "brow_L_outer",
    "glabella",
    "forehead_center",
    "eye_R_center",
    "eye_L_center",
    "eye_radius",
    "lid_R_upper",
    "lid_R_lower",
    "lid_L_upper",
    "lid_L_lower",
    "eye_R_inner",
    "eye_R_outer",
    "eye_L_inner",
    "eye_L_outer",
    "nose_tip",
    "nose_bridge",
    "nostril_R",
    "nostril_L",
    "subnasale",
    "lip_corner_R",
    "lip_corner_L",
    "upper_lip_center",
    "lower_lip_center",
    "mouth_center",
    "chin",
    "jaw_pivot_R",
    "jaw_pivot_L",
    "jaw_hinge",
    "jaw_angle_R",
    "jaw_angle_L",
    "cheekbone_R",
    "cheekbone_L",
    "cheek_R",
    "cheek_L",
    "zygomatic_origin_R",
    "zygomatic_origin_L",
    "temple_R",
    "temple_L",
    "ear_R",
    "ear_L",
    "neck_base",
]


@pytest.fixture(scope="module")
def asset() -> head.HeadAsset:
    return head.generate(HeadParams())


@pytest.fixture(scope="module")
def files(asset: head.HeadAsset) -> dict[str, bytes]:
    """The file bytes of the fresh generation, encoded once (PNG encoding is the slow part)."""
    return head.file_contents(asset)


# ---------------------------------------------------------------- mesh checks shared with the sweep


def boundary_loops(faces: np.ndarray) -> list[list[int]]:
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    key = np.sort(edges, axis=1)
    _, inv, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    assert counts.max() <= 2, "an edge is shared by more than two triangles"
    directed = {tuple(e) for e in edges}
    assert len(directed) == len(edges), "inconsistent winding: a directed edge appears twice"
    border = edges[counts[inv.ravel()] == 1]
    nxt = {int(a): int(b) for a, b in border}
    assert len(nxt) == len(border), "boundary is not a set of simple loops"
    loops, seen = [], set()
    for start in nxt:
        if start in seen:
            continue
        loop, v = [], start
        while v not in seen:
            seen.add(v)
            loop.append(v)
            v = nxt[v]
        loops.append(loop)
    return loops


def solid_angle_sum(p: np.ndarray, faces: np.ndarray) -> float:
    a, b, c = (p[faces[:, k]] - RAY_CENTRE for k in range(3))
    la, lb, lc = (np.linalg.norm(v, axis=1) for v in (a, b, c))
    det = np.einsum("ij,ij->i", a, np.cross(b, c))
    den = (
        la * lb * lc
        + np.einsum("ij,ij->i", a, b) * lc
        + np.einsum("ij,ij->i", a, c) * lb
        + np.einsum("ij,ij->i", b, c) * la
    )
    return float(np.sum(2.0 * np.arctan2(det, den)))


def check_skin(skin_obj: head.obj_writer.ObjObject, eye_centres: list[np.ndarray], eye_radius: float) -> None:
    p, f = skin_obj.positions, skin_obj.faces
    loops = boundary_loops(f)
    assert len(loops) == 4, f"expected neck, mouth and two eye openings, got {len(loops)} boundary loops"
    # every triangle faces away from the ray centre (no flips) and is not degenerate
    a, b, c = (p[f[:, k]] - RAY_CENTRE for k in range(3))
    det = np.einsum("ij,ij->i", a, np.cross(b, c))
    assert det.min() > 0.0, "a skin triangle is flipped"
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    assert area.min() > 1e-7, "degenerate skin triangle"
    # closing the openings with fans must cover the sphere of directions exactly once: together with the
    # positive orientation this proves no part of the skin (lids, lips) passes through another
    caps = []
    extra = []
    for loop in loops:
        centre = p[loop].mean(axis=0)
        ci = len(p) + len(extra)
        extra.append(centre)
        for i in range(len(loop)):
            caps.append([loop[(i + 1) % len(loop)], loop[i], ci])
    pp = np.vstack([p, np.array(extra)])
    total = solid_angle_sum(pp, np.vstack([f, np.array(caps)]))
    assert abs(total - 4.0 * np.pi) < 1e-6, f"skin covers {total / np.pi:.4f} pi of directions, not 4 pi"
    # closed-up volume is positive (outward normals)
    ff = np.vstack([f, np.array(caps)])
    vol = np.einsum("ij,ij->i", pp[ff[:, 0]], np.cross(pp[ff[:, 1]], pp[ff[:, 2]])).sum() / 6.0
    assert vol > 0.0
    # lids never reach into the eyeballs
    for e in eye_centres:
        assert np.linalg.norm(p - e, axis=1).min() > eye_radius + 0.02


def check_ear(ear_obj: head.obj_writer.ObjObject, fld) -> None:
    """An ear is a closed, consistently wound, outward-facing mesh whose front edge is sunk into the skull
    (no gap at the root) while its back rim stands away from the head (the gap the skin cannot have)."""
    p, f = ear_obj.positions, ear_obj.faces
    assert boundary_loops(f) == [], f"{ear_obj.name} has holes"
    vol = np.einsum("ij,ij->i", p[f[:, 0]], np.cross(p[f[:, 1]], p[f[:, 2]])).sum() / 6.0
    assert vol > 0.5, f"{ear_obj.name} faces inward or is flat ({vol:.3f} cm^3)"
    a, b, c = (p[f[:, k]] for k in range(3))
    assert (0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)).min() > 1e-9, "degenerate ear triangle"
    skin_d = fld(p)
    assert (skin_d < -0.05).any(), f"{ear_obj.name} is not set into the skull"
    assert (skin_d > 0.3).mean() > 0.5, f"{ear_obj.name} is mostly buried"
    outward = np.abs(p[:, 0])
    assert outward.max() - outward.min() > 1.0, f"{ear_obj.name} does not stand out from the head"


def eye_centres(asset_or_field) -> list[np.ndarray]:
    ex, ey, ez = asset_or_field.a.eye
    return [np.array([ex, ey, ez]), np.array([-ex, ey, ez])]


# ---------------------------------------------------------------- tests on the shipped head


def test_cache_is_up_to_date(files: dict[str, bytes]) -> None:
    for name, data in files.items():
        path = DATA / name
        assert path.exists(), f"{path} missing: run `mimika head`"
        assert path.read_bytes() == data, f"{path} differs from a fresh generation: run `mimika head`"


def test_default_params_file_matches_defaults() -> None:
    assert load_params(DATA / "params.yaml") == HeadParams()


def test_data_size_is_modest() -> None:
    assert sum(p.stat().st_size for p in DATA.iterdir()) < 9.0e6  # ~8.96 MB with the ear parts and the gums


def test_obj_structure() -> None:
    text = (DATA / "head.obj").read_text()
    objects = [line.split()[1] for line in text.splitlines() if line.startswith("o ")]
    assert objects == ["skin", "eye_L", "eye_R", "mouth", "ear_R", "ear_L"]
    mats = [line.split()[1] for line in text.splitlines() if line.startswith("usemtl ")]
    assert mats == ["skin", "eye", "eye", "mouth", "ear", "ear"]
    faces = [line for line in text.splitlines() if line.startswith("f ")]
    assert all(len(line.split()) == 4 for line in faces), "triangles only"
    mtl = (DATA / "head.mtl").read_text()
    assert "map_Kd skin_diffuse.png" in mtl and "map_Bump skin_normal.png" in mtl


def test_vertex_count_and_welding(asset: head.HeadAsset) -> None:
    skin = asset.object("skin")
    assert 10_000 <= len(skin.positions) <= 60_000
    d, _ = cKDTree(skin.positions).query(skin.positions, k=2)
    assert d[:, 1].min() > 1e-4, "two skin vertices share a position (a seam that could tear)"
    used = np.zeros(len(skin.positions), bool)
    used[skin.faces.ravel()] = True
    assert used.all()


def test_skin_is_valid(asset: head.HeadAsset) -> None:
    check_skin(asset.object("skin"), eye_centres(asset.field), asset.field.a.eye_radius)


def test_proportions(asset: head.HeadAsset) -> None:
    m = asset.landmarks
    p = asset.object("skin").positions
    crown = p[:, 1].max()
    assert 21.0 < crown - m["chin"][1] + 1.2 < 25.5  # chin landmark sits ~1 cm above the menton
    width = p[:, 0].max() - p[:, 0].min()
    assert 14.0 < width < 19.0  # including ears


def test_eyes_sit_in_their_openings(asset: head.HeadAsset) -> None:
    skin = asset.skin
    for name, centre in zip(("eye_L", "eye_R"), eye_centres(asset.field), strict=True):
        loop = skin.positions[skin.openings[name].rings[0]]
        pole = centre + [0.0, 0.0, asset.field.a.eye_radius]
        # the opening, seen from straight ahead, surrounds the pupil
        assert loop[:, 0].min() < pole[0] < loop[:, 0].max()
        assert loop[:, 1].min() < pole[1] < loop[:, 1].max()
        # and its rim hugs the eyeball (no gap into the head)
        dist = np.linalg.norm(loop - centre, axis=1)
        assert dist.max() < asset.field.a.eye_radius + 0.45
        eye = asset.object(name)
        assert np.allclose(eye.positions.mean(axis=0), centre, atol=1e-6)


def test_ears(asset: head.HeadAsset) -> None:
    for name in ("ear_R", "ear_L"):
        check_ear(asset.object(name), asset.field)
    left, right = asset.object("ear_L").positions, asset.object("ear_R").positions
    assert np.allclose(left * [-1.0, 1.0, 1.0], right)  # mirror images
    assert left[:, 0].min() > 0.0


def test_mouth_interior_is_inside_the_head(asset: head.HeadAsset) -> None:
    mouth = asset.object("mouth")
    assert (asset.field(mouth.positions) < 0.02).all()
    rim = asset.skin.positions[asset.skin.openings["mouth"].rings[0]]
    assert np.allclose(mouth.positions[: len(rim)], rim)


def test_landmarks(asset: head.HeadAsset) -> None:
    marks = head.landmarks.__dict__  # noqa: F841  (module is importable)
    text = (DATA / "landmarks.yaml").read_text()
    import yaml

    loaded = yaml.safe_load(text)
    for name in REQUIRED_LANDMARKS:
        assert name in loaded, name
    # on the skin, or for the ears on the ear parts
    tree = cKDTree(np.vstack([asset.object(n).positions for n in ("skin", "ear_R", "ear_L")]))
    for name, value in loaded.items():
        if name == "eye_radius" or name in INNER_POINTS:
            continue
        d, _ = tree.query(value)
        assert d < 0.35, f"landmark {name} is {d:.2f} cm from the skin"
    # R is the person's right, at -X
    for name, value in loaded.items():
        if name.endswith("_R") or "_R_" in name:
            assert value[0] < 0.0, name
        if name.endswith("_L") or "_L_" in name:
            assert value[0] > 0.0, name
    assert loaded["lid_L_upper"][1] > loaded["lid_L_lower"][1]
    assert loaded["nose_tip"][2] > loaded["subnasale"][2] > loaded["mouth_center"][2] - 1.0


def test_cli_check(
    tmp_path: Path, asset: head.HeadAsset, files: dict[str, bytes], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(head, "generate", lambda params: asset)  # the module fixture is a fresh generation
    monkeypatch.setattr(head, "file_contents", lambda a: files)
    assert head.main(["--check"]) == 0
    assert head.main(["--check", "--out", str(tmp_path)]) == 1


# ---------------------------------------------------------------- parameter sweep and parameter errors


# Parameters grouped by the part of the head they shape. A sweep run sets one parameter of every group to an
# end of its range at once, so each parameter is checked at both ends with the rest of its own region at the
# default (as a one-at-a-time sweep would) while other regions are at extremes too; 12 coarse generations
# instead of 50.
SWEEP_GROUPS: tuple[tuple[str, ...], ...] = (
    ("head_width", "head_length", "crown_height", "forehead_slope", "forehead_width"),
    ("brow_ridge", "eye_size", "eye_separation", "eye_opening", "eye_depth", "canthal_tilt"),
    ("nose_length", "nose_width", "nose_projection"),
    ("mouth_width", "lip_fullness"),
    ("cheekbones", "cheek_fullness", "lower_face", "jaw_width", "chin_projection", "chin_width"),
    ("neck_width", "neck_length", "ear_size"),
)
SWEEP_ROUNDS = max(len(g) for g in SWEEP_GROUPS)


def sweep_params(round_index: int, high: bool) -> dict[str, float]:
    values = {}
    for g, group in enumerate(SWEEP_GROUPS):
        spec = SPECS[[s.name for s in SPECS].index(group[(round_index + g) % len(group)])]
        # alternate which end neighbouring groups take, so low/high combinations across regions vary
        at_high = high if g % 2 == 0 else not high
        values[spec.name] = spec.high if at_high else spec.low
    return values


def test_sweep_covers_every_parameter_end() -> None:
    assert sorted(n for g in SWEEP_GROUPS for n in g) == sorted(s.name for s in SPECS)
    seen = {
        (name, v) for r in range(SWEEP_ROUNDS) for high in (False, True) for name, v in sweep_params(r, high).items()
    }
    for spec in SPECS:
        assert (spec.name, spec.low) in seen and (spec.name, spec.high) in seen, spec.name


@pytest.mark.parametrize("high", [False, True], ids=["a", "b"])
@pytest.mark.parametrize("round_index", range(SWEEP_ROUNDS))
def test_parameter_sweep_keeps_mesh_valid(round_index: int, high: bool) -> None:
    values = sweep_params(round_index, high)
    skin, fld, objects = head.generate_geometry(HeadParams().replace(**values), Detail(0.25))
    check_skin(objects[0], eye_centres(fld), fld.a.eye_radius)
    assert (fld(objects[3].positions) < 0.05).all(), f"mouth interior pokes through the skin ({values})"
    for ear_obj in objects[4:]:
        check_ear(ear_obj, fld)


def test_load_params_errors(tmp_path: Path) -> None:
    f = tmp_path / "p.yaml"
    f.write_text("jaw_width: 10.0\nnose_length: 1.1\n")
    p = load_params(f)
    assert p.jaw_width == 10.0 and p.nose_length == 1.1 and p.eye_size == HeadParams().eye_size
    f.write_text("jaw_widht: 10\n")
    with pytest.raises(ValueError, match="jaw_widht"):
        load_params(f)
    f.write_text("jaw_width: 30\n")
    with pytest.raises(ValueError, match=r"jaw_width.*\[9\.4, 11\.6\]"):
        load_params(f)
    f.write_text("jaw_width: wide\n")
    with pytest.raises(ValueError, match="jaw_width"):
        load_params(f)
    f.write_text("- 1\n- 2\n")
    with pytest.raises(ValueError):
        load_params(f)


def test_a_coarser_surface_keeps_the_rings_and_a_valid_skin() -> None:
    """Detail.surface thins only the skin's spread between the rings (datasets' identities): the skin stays
    closed, consistently wound and in its openings, with the eyes', mouth's and neck's rings as they were."""
    _, fld, full = head.generate_geometry(HeadParams(), Detail(0.5))
    _, _, coarse = head.generate_geometry(HeadParams(), Detail(0.5, 0.25))
    check_skin(coarse[0], eye_centres(fld), fld.a.eye_radius)
    assert len(coarse[0].faces) < 0.85 * len(full[0].faces)
    rings = {len(loop) for loop in boundary_loops(full[0].faces)}
    assert {len(loop) for loop in boundary_loops(coarse[0].faces)} == rings  # the openings' outlines
    for a, b in zip(full[1:], coarse[1:], strict=True):  # eyes, mouth, ears: untouched
        assert np.array_equal(a.positions, b.positions)
