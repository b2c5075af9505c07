"""The scene's cache of built bases and the packed influence (engine.scene.basis_cache, issue 16): a warm load
equals a fresh build bit for bit, and any change of what a basis depends on — a muscle's parameter, a landmark,
the code that builds it — or a damaged entry builds again."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

import engine.scene.basis_cache as basis_cache
import engine.scene.build as build
from engine.core.cache import CACHE_FOLDER, read_entry
from engine.core.schema import PointRef
from engine.deform.basis import Basis
from engine.deform.influence import Influence, pack
from engine.deform.registry import MUSCLES, DeformerType
from engine.geometry.mesh import face_normal_sums
from engine.scene.build import build_deformer, load_scene
from tests.conftest import needs_shared
from tests.helpers import grid_scene

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data"
SCENES = ROOT / "tests" / "scenes"
BASIS_FIELDS = ("kind", "index", "delta", "weight", "pivot", "axis", "angle", "arc")
INFLUENCE_FIELDS = ("position", "deformer", "kind", "slot", "weight", "delta", "dnormal", "span")


def default_copy(folder: Path) -> Path:
    """data/default.yaml in ``folder`` (so its cache is there), with its own copy of the landmarks file."""
    head = folder / "head"
    head.mkdir()
    for f in (DATA / "head").iterdir():
        if f.name != "landmarks.yaml":
            (head / f.name).symlink_to(f)
    shutil.copy(DATA / "head" / "landmarks.yaml", head / "landmarks.yaml")
    shutil.copy(DATA / "facs.yaml", folder / "facs.yaml")
    shutil.copy(DATA / "default.yaml", folder / "default.yaml")
    return folder / "default.yaml"


def ict_copy(folder: Path) -> Path:
    obj = (SCENES / "../../../shared/data/ict_facekit/generic_neutral_mesh.obj").resolve()
    needs_shared(obj)
    for name in ("ict_landmarks.yaml", "ict_eye.png"):
        shutil.copy(SCENES / name, folder / name)
    text = (SCENES / "ict.yaml").read_text().replace("../../../shared/data/ict_facekit/generic_neutral_mesh.obj",
                                                     str(obj)).replace("../../data/", f"{DATA}/")
    (folder / "ict.yaml").write_text(text)
    return folder / "ict.yaml"


def same_basis(a: Basis, b: Basis) -> bool:
    for name in BASIS_FIELDS:
        x, y = getattr(a, name), getattr(b, name)
        if (x is None) != (y is None):
            return False
        if x is not None and not (type(x) is type(y) and np.asarray(x).dtype == np.asarray(y).dtype
                                  and np.array_equal(x, y)):
            return False
    return True


def same_influence(a: Influence, b: Influence) -> bool:
    arrays = all(getattr(a, n).dtype == getattr(b, n).dtype and np.array_equal(getattr(a, n), getattr(b, n))
                 for n in INFLUENCE_FIELDS)
    rotations = len(a.rotations) == len(b.rotations) and all(
        p.deformer == q.deformer and np.array_equal(p.pivot, q.pivot) and np.array_equal(p.axis, q.axis)
        and p.angle == q.angle for p, q in zip(a.rotations, b.rotations, strict=True))
    return arrays and rotations and a.deformers == b.deformers


@pytest.fixture
def builds(monkeypatch) -> list[str]:
    """The names of the deformers build_scene really built (not served from the cache)."""
    built: list[str] = []

    def counting(spec, ctx):
        built.append(spec.name)
        return build_deformer(spec, ctx)

    monkeypatch.setattr(build, "build_deformer", counting)
    return built


def packed(scene, folder: Path | None) -> Influence:
    mesh = scene.mesh
    return basis_cache.pack_cached(scene.bases, mesh.rest, mesh.triangles,
                                   lambda: face_normal_sums(mesh.rest, mesh.triangles), folder)


@pytest.mark.parametrize("which", ["default", "ict"])
def test_warm_load_equals_a_fresh_build_bit_for_bit(tmp_path, builds, which):
    path = default_copy(tmp_path) if which == "default" else ict_copy(tmp_path)
    cold = load_scene(path)
    assert len(builds) == len(cold.spec.deformers) > 0
    builds.clear()
    warm = load_scene(path)
    assert builds == []  # every basis came from the cache
    fresh = [build_deformer(d, warm.context) for d in warm.spec.deformers]
    assert all(same_basis(w, f) and same_basis(c, f) for w, c, f in zip(warm.bases, cold.bases, fresh, strict=True))

    mesh, folder = warm.mesh, tmp_path / CACHE_FOLDER
    reference = pack(fresh, mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))
    first = packed(cold, folder)
    calls = []
    second = basis_cache.pack_cached(warm.bases, mesh.rest, mesh.triangles, lambda: calls.append(1), folder)
    assert calls == []  # served: the normal sums were not even computed
    assert same_influence(first, reference) and same_influence(second, reference)


def test_a_changed_parameter_landmark_or_code_builds_again(tmp_path, builds, monkeypatch):
    path = default_copy(tmp_path)
    first = load_scene(path)
    count = len(builds)
    names = [d.name for d in first.spec.deformers]
    at = names.index("risorius_R")

    text = path.read_text()
    block = text.index("- name: risorius_R")
    strength = re.compile(r"strength: ([0-9.]+)\n").search(text, block)
    assert strength and first.spec.deformers[at].spread == 0.0  # unspread: the basis scales with the strength
    old = float(strength.group(1))
    path.write_text(text[:strength.start(1)] + f"{2 * old}" + text[strength.end(1):])  # this muscle only
    builds.clear()
    stronger = load_scene(path)
    assert len(builds) == count
    assert np.allclose(stronger.bases[at].delta, first.bases[at].delta * 2)
    path.write_text(text)
    builds.clear()
    load_scene(path)
    assert builds == []  # the original entry is still there

    landmarks = tmp_path / "head" / "landmarks.yaml"
    original = landmarks.read_text()
    assert original.count("\nlip_corner_R: [") == 1
    landmarks.write_text(re.sub(r"(?m)^lip_corner_R: \[([-0-9.]+),",  # 1 mm sideways
                                lambda m: f"lip_corner_R: [{float(m.group(1)) + 0.1},", original))
    builds.clear()
    moved = load_scene(path)
    assert len(builds) == count
    assert not same_basis(moved.bases[at], first.bases[at])  # its insertion is at lip_corner_R
    landmarks.write_text(original)

    monkeypatch.setattr(basis_cache, "engine_digest", lambda: "the kinds' source changed")
    builds.clear()
    again = load_scene(path)
    assert len(builds) == count
    assert all(same_basis(a, b) for a, b in zip(again.bases, first.bases, strict=True))


def test_a_damaged_entry_is_built_again(tmp_path, builds):
    path = default_copy(tmp_path)
    first = load_scene(path)
    packed(first, tmp_path / CACHE_FOLDER)
    for entry in (tmp_path / CACHE_FOLDER).glob("*.npz"):  # bases, influence, spreads, textures: all truncated
        entry.write_bytes(entry.read_bytes()[: entry.stat().st_size // 2])
    builds.clear()
    again = load_scene(path)
    assert len(builds) == len(first.spec.deformers)
    assert all(same_basis(a, b) for a, b in zip(again.bases, first.bases, strict=True))
    calls = []
    mesh = again.mesh
    influence = basis_cache.pack_cached(again.bases, mesh.rest, mesh.triangles,
                                        lambda: calls.append(1) or face_normal_sums(mesh.rest, mesh.triangles),
                                        tmp_path / CACHE_FOLDER)
    assert calls == [1]
    assert same_influence(influence, pack(again.bases, mesh.rest, mesh.triangles,
                                          face_normal_sums(mesh.rest, mesh.triangles)))
    builds.clear()
    load_scene(path)
    assert builds == []  # rewritten whole


def test_the_influence_key_follows_the_bases(tmp_path):
    rest = np.random.default_rng(0).normal(size=(20, 3))
    triangles = np.array([[0, 1, 2], [2, 3, 4], [5, 6, 7]])
    one = Basis.linear(np.array([1, 3]), np.array([[0.1, 0, 0], [0, 0.2, 0]]))
    two = Basis.linear(np.array([1, 3]), np.array([[0.1, 0, 0], [0, 0.3, 0]]))
    sums = face_normal_sums(rest, triangles)
    a = basis_cache.pack_cached([one, None], rest, triangles, lambda: sums, tmp_path)
    b = basis_cache.pack_cached([two, None], rest, triangles, lambda: sums, tmp_path)
    assert same_influence(a, pack([one, None], rest, triangles, sums))
    assert same_influence(b, pack([two, None], rest, triangles, sums))
    assert len(list(tmp_path.glob("*.npz"))) == 2


def _plugin_build(params, ctx):  # pragma: no cover - never built here
    raise AssertionError


def test_what_cannot_be_keyed_is_not_cached():
    kind = DeformerType("sourceless", MUSCLES, {}, _plugin_build, "a kind whose module file is unknown")
    assert basis_cache.kind_digest(kind) is not None  # this test module is readable: its source is hashed
    _plugin_build.__module__ = "no_such_module_anywhere"
    try:
        assert basis_cache.kind_digest(kind) is None
    finally:
        _plugin_build.__module__ = __name__
    with pytest.raises(basis_cache._Uncacheable):
        basis_cache._canon({"corners": [PointRef(landmark="nasion")], "weird": object()})
    # lines are messages, not inputs: a moved line keeps the key
    assert basis_cache._canon({"p": PointRef(landmark="a", line=3), "__line__": 3}) == \
        basis_cache._canon({"p": PointRef(landmark="a", line=9), "__line__": 9})


def test_without_the_engine_source_nothing_is_cached(tmp_path, builds, monkeypatch):
    monkeypatch.setattr(basis_cache, "engine_digest", lambda: None)  # a frozen build: versions cannot be told
    path = grid_scene(tmp_path)
    for _ in range(2):
        scene = load_scene(path)
        assert len(builds) == len(scene.spec.deformers)
        packed(scene, tmp_path / CACHE_FOLDER)
        builds.clear()
    entries = [read_entry(p) for p in (tmp_path / CACHE_FOLDER).glob("*.npz")]
    assert entries and all(e is not None for e in entries)  # what is cached (the parsed OBJ) is there
    assert not any("has_delta" in e or "rot_axis" in e for e in entries)


def test_basis_fields_are_all_stored():
    """_join/_split and _basis_arrays name Basis's fields one by one: a new field must be added to them."""
    from dataclasses import fields

    assert tuple(f.name for f in fields(Basis)) == BASIS_FIELDS


def same_obj(a, b) -> bool:
    parts = list(a.parts) == list(b.parts) and all(
        (p.line, p.corners_v, p.corners_vt, p.materials) == (q.line, q.corners_v, q.corners_vt, q.materials)
        for p, q in zip(a.parts.values(), b.parts.values(), strict=True))
    arrays = all(x.dtype == y.dtype and np.array_equal(x, y) for x, y in ((a.positions, b.positions), (a.uvs, b.uvs)))
    return parts and arrays and a.materials == b.materials and a.warnings == b.warnings


def test_the_obj_parse_is_kept_by_content_and_never_trusted_when_damaged(tmp_path):
    from engine.geometry.objfile import read_obj

    source = DATA / "head" / "head.obj"
    obj = tmp_path / "head.obj"
    obj.write_bytes(source.read_bytes().replace(b"\n", b"\r\n"))  # CRLF: the cache sees what read_text sees
    for f in (DATA / "head").glob("*.[mp][tn][lg]"):  # the MTL and its textures
        (tmp_path / f.name).symlink_to(f)
    cache = tmp_path / CACHE_FOLDER
    reference = read_obj(obj)
    assert np.array_equal(reference.positions, read_obj(source).positions)
    assert same_obj(read_obj(obj, cache), reference) and len(list(cache.glob("*.npz"))) == 1
    assert same_obj(read_obj(obj, cache), reference)  # served
    entry = next(cache.glob("*.npz"))
    entry.write_bytes(entry.read_bytes()[:1000])
    assert same_obj(read_obj(obj, cache), reference)  # truncated: parsed again and rewritten
    assert entry.stat().st_size > 1000
    text = source.read_text()
    first_v = text.index("\nv ") + 1
    line = text[first_v:text.index("\n", first_v)]
    obj.write_text(text.replace(line, line.replace(line.split()[1], "0.125", 1), 1))
    moved = read_obj(obj, cache)  # one coordinate edited: a new entry
    assert len(list(cache.glob("*.npz"))) == 2 and same_obj(moved, read_obj(obj))
    assert moved.positions[0, 0] == 0.125 and np.array_equal(moved.positions[1:], reference.positions[1:])


def test_the_mesh_split_is_kept_and_equals_a_fresh_build(tmp_path):
    from dataclasses import fields

    from engine.geometry.mesh import build_mesh
    from engine.geometry.objfile import read_obj

    obj = read_obj(DATA / "head" / "head.obj")
    draw = [name for name in obj.parts if name != "mouth"]
    cache = tmp_path / CACHE_FOLDER
    fresh = build_mesh(obj, draw, "+y", "+z")
    for _ in range(2):  # stored, then served
        kept = build_mesh(obj, draw, "+y", "+z", cache)
        assert len(list(cache.glob("*.npz"))) == 1
        for f in fields(fresh):
            a, b = getattr(fresh, f.name), getattr(kept, f.name)
            if isinstance(a, np.ndarray):
                assert a.dtype == b.dtype and np.array_equal(a, b), f.name
            elif isinstance(a, dict):
                assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a), f.name
            else:
                assert a == b, f.name
    build_mesh(obj, list(obj.parts), "+y", "+z", cache)  # other parts drawn: another entry
    assert len(list(cache.glob("*.npz"))) == 2


def test_an_obj_the_block_reader_declines_is_read_by_lines_uncached(tmp_path):
    from engine.geometry.objfile import read_obj

    obj = tmp_path / "odd.obj"
    obj.write_text("v 0 0 0\n  v 1 0 0\nv 0 1 0\nf 1 2 3\n")  # an indented line: the line reader's job
    cache = tmp_path / CACHE_FOLDER
    assert read_obj(obj, cache).positions.shape == (3, 3)
    assert not cache.exists() or not list(cache.glob("*.npz"))


def test_live_edits_are_seen_at_once_and_not_stored(tmp_path):
    """The editor's reload builds and packs what changed directly: the edit shows in the next frame, and saving a
    scene fifty times does not leave fifty multi-MB influence entries behind."""
    from engine.ecs.components import DeformState
    from engine.ecs.reload import ReloadStatus, SceneWatcher
    from engine.ecs.runtime import make_app
    from tests.helpers import GRID_SCENE
    from tests.test_reload import save

    path = grid_scene(tmp_path)
    app = make_app(load_scene(path))
    app.add_system(SceneWatcher(interval=0.0))
    try:
        app.step(1 / 60)
        entries = sorted((tmp_path / CACHE_FOLDER).glob("*.npz"))
        assert len(entries) == 4  # the OBJ, the mesh's split, the bases, the influence
        save(path, GRID_SCENE.replace("[0.8, -0.7, -0.2]]", "[0.9, -0.8, -0.2]]"))
        app.step(1 / 60)
        assert app.get(ReloadStatus).last_changed == ["tri"]
        live = app.get(DeformState).influence
        fresh = load_scene(path)  # a new start: built again (its key changed), then stored
        mesh = fresh.mesh
        assert same_influence(live, pack(fresh.bases, mesh.rest, mesh.triangles,
                                         face_normal_sums(mesh.rest, mesh.triangles)))
        assert len(sorted((tmp_path / CACHE_FOLDER).glob("*.npz"))) == 5  # + the new bases; no influence
    finally:
        app.stop()
