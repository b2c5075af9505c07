"""Property-based tests: the loaders never fail with anything but engine.core.errors.MimikaError, and the deformation
keeps its promises (rest pose at zero, exact reset, order independence, no NaN) on whatever passed validation.

CI runs a bounded number of examples (profile "ci"); a long run:
    HYPOTHESIS_PROFILE=long .venv/bin/python -m pytest tests/test_fuzz.py
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, assume, event, given, settings
from hypothesis import strategies as st

from engine.core.errors import MimikaError
from engine.deform.evaluate import evaluate
from engine.deform.influence import pack
from engine.deform.registry import REGISTRY
from engine.geometry.mesh import face_normal_sums
from engine.geometry.objfile import read_obj
from engine.scene.build import Scene, load_scene
from tests.helpers import GRID_SCENE, grid_obj

settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("long", max_examples=3000, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
SCALE = 25 if os.environ.get("HYPOTHESIS_PROFILE") == "long" else 1  # for tests that set their own count

# One folder for every example (function-scoped fixtures do not mix with @given); the grid is 11x11 so a
# build takes milliseconds.
FOLDER = Path(tempfile.mkdtemp(prefix="mimika-fuzz-"))
grid_obj(FOLDER / "grid.obj", n=11)
(FOLDER / "marks.yaml").write_text("top: [0.0, 0.5, 0.3]\nleft: [-0.5, 0.0, 0.3]\nradius: 0.2\n")


def check_scene(scene: Scene) -> None:
    """What a loaded scene promises: finite geometry and bases, one basis per deformer."""
    assert np.all(np.isfinite(scene.mesh.rest)) and np.all(np.isfinite(scene.mesh.normals))
    assert len(scene.bases) == len(scene.spec.deformers)
    for basis in scene.bases:
        assert basis.count > 0
        for array in (basis.delta, basis.weight, basis.pivot, basis.axis):
            assert array is None or np.all(np.isfinite(array))


def load_or_error(text: str | bytes, name: str = "scene.yaml") -> Scene | None:
    path = FOLDER / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8", "surrogatepass"))
    try:
        scene = load_scene(path, {"X": "the editor (reset)"})
    except MimikaError as exc:
        assert str(exc) and "Traceback" not in str(exc)
        event(f"{name}: error")  # --hypothesis-show-statistics shows how many examples were valid
        return None
    check_scene(scene)
    event(f"{name}: valid")
    return scene


# --- scene documents --------------------------------------------------------------------------------------

numbers = st.one_of(st.floats(-2, 2), st.integers(-3, 3),
                    st.sampled_from([0.0, 1e-12, 1e9, float("nan"), float("inf"), -float("inf")]))
junk = st.one_of(st.none(), st.booleans(), st.text(max_size=4), numbers, st.just([]), st.just({}))
vec3 = st.lists(numbers, min_size=3, max_size=3)
point = st.one_of(vec3, st.sampled_from(["top", "left", "radius", "nowhere"]),
                  st.fixed_dictionaries({"at": st.sampled_from(["top", "left", "x"]), "offset": vec3}),
                  st.lists(numbers, max_size=4), junk)
names = st.sampled_from(["rect", "tri", "jaw", "m1", "m2", "top", ""])
keys = st.sampled_from(["Q", "A", "x", "F1", "up", "QQ", "", "HOME"])


def value_for(kind: str, extra: dict[str, Any]) -> st.SearchStrategy:
    """A mostly plausible value for a schema field kind (engine.core.schema.CHECKERS), sometimes nonsense."""
    good = {
        "float": numbers, "int": st.integers(-2, 70), "vec3": vec3, "point": point,
        "points": st.lists(point, min_size=1, max_size=5), "range": st.lists(numbers, min_size=2, max_size=2),
        "str": st.sampled_from(list(extra.get("choices", ())) + ["front", "back", "top", "zz"]),
        "str_list": st.lists(st.sampled_from(["front", "back", "nope"]), max_size=2), "bool": st.booleans(),
        "scalar": st.one_of(numbers, st.sampled_from(["radius", "top", "nope"])),
    }.get(kind, junk)
    return st.one_of(good, good, good, junk)


@st.composite
def deformer(draw: st.DrawFn, section: str) -> dict[str, Any]:
    kinds = [k for k, v in REGISTRY.items() if v.section == section]
    kind = draw(st.sampled_from([*kinds, "bogus"]))
    fields = REGISTRY[kind].fields if kind in REGISTRY else {}
    out: dict[str, Any] = {"name": draw(names), "shape" if section == "zones" else "type": kind}
    chosen = draw(st.lists(st.sampled_from(sorted(fields) or ["none"]), unique=True, max_size=len(fields)))
    for key in chosen:
        if key in fields:
            out[key] = draw(value_for(fields[key].kind, fields[key].extra))
    if draw(st.booleans()):
        out["keys"] = {"increase": draw(keys), "decrease": draw(keys)}
    if draw(st.integers(0, 5)) == 0:
        out["range"] = draw(value_for("range", {}))
    if draw(st.integers(0, 5)) == 0:
        out[draw(st.sampled_from(["colour", "rate", "value", "nmae"]))] = draw(junk)
    return out


@st.composite
def scene_doc(draw: st.DrawFn) -> dict[str, Any]:
    doc: dict[str, Any] = {"mesh": {"obj": draw(st.sampled_from(["grid.obj"] * 4 + ["missing.obj", "."]))}}
    for key, strategy in (("select", st.lists(st.sampled_from(["front", "back", "nope"]), max_size=2)),
                          ("draw", st.lists(st.sampled_from(["front", "back"]), max_size=2)),
                          ("up", st.sampled_from(["+y", "-y", "+z", "y"])), ("front", st.sampled_from(["+z", "+y"]))):
        if draw(st.integers(0, 3)) == 0:
            doc["mesh"][key] = draw(strategy)
    if draw(st.booleans()):
        doc["landmarks"] = draw(st.sampled_from(["marks.yaml", "marks.yaml", "none.yaml"]))
    doc["zones"] = draw(st.lists(deformer("zones"), max_size=3))
    doc["muscles"] = draw(st.lists(deformer("muscles"), max_size=2))
    if draw(st.integers(0, 3)) == 0:
        doc["camera"] = {"yaw": draw(numbers), "pitch": draw(numbers), "target": draw(point)}
    if draw(st.integers(0, 3)) == 0:
        doc["action_units"] = {"AU1": {"muscles": {draw(names) or "rect": draw(numbers)}}}
        doc["expressions"] = {"e": {draw(st.sampled_from(["AU1", "e", "rect", "x"])): draw(numbers)}}
    return doc


@given(scene_doc())
def test_scene_documents_load_or_fail_cleanly(doc):
    load_or_error(yaml.safe_dump(doc, sort_keys=False))


@st.composite
def corrupted(draw: st.DrawFn, text: str) -> bytes:
    data = bytearray(text.encode())
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(data)))
        op = draw(st.sampled_from(["delete", "insert", "replace", "truncate"]))
        byte = draw(st.sampled_from(list(b"{}[]:,-!&*|>'\"#\t\n 0.9eaX") + [0, 7, 0xFF, 0xC3]))
        if op == "delete" and at < len(data):
            del data[at:at + draw(st.integers(1, 8))]
        elif op == "insert":
            data.insert(at, byte)
        elif op == "replace" and at < len(data):
            data[at] = byte
        elif op == "truncate":
            del data[at:]
    return bytes(data)


@given(corrupted(GRID_SCENE.replace("zones:", "landmarks: marks.yaml\ncamera: {yaw: 10, target: top}\nzones:")
                 + "muscles:\n  - {name: m, type: sphincter, center: top, width: 1, height: 1, depth: 1}\n"
                 + "action_units:\n  AU1: {muscles: {m: 1}}\nexpressions:\n  e: {AU1: 0.5}\n"))
def test_corrupted_scene_text_loads_or_fails_cleanly(data):
    load_or_error(data)


# --- OBJ text ---------------------------------------------------------------------------------------------

# Mostly well-formed values (so many files get past the reader and deform), some broken ones.
good_coordinate = st.floats(-1, 1).map(lambda v: f"{v:.3f}")
coordinate = st.one_of(good_coordinate, good_coordinate, good_coordinate,
                       st.sampled_from(["0", "1", "-1", "nan", "inf", "1e300", "x", "", "1e-300", "0.5/2"]))
good_index = st.integers(1, 6).map(str)
index = st.one_of(good_index, good_index, good_index, st.integers(-6, 12).map(str),
                  st.sampled_from(["1/1", "2/2/2", "3//1", "1/9", "/", "a", "1/"]))
obj_line = st.one_of(
    st.tuples(st.just("v"), st.lists(coordinate, min_size=2, max_size=4)).map(lambda t: " ".join([t[0], *t[1]])),
    st.lists(coordinate, min_size=0, max_size=3).map(lambda c: " ".join(["vt", *c])),
    st.lists(index, min_size=1, max_size=5).map(lambda i: " ".join(["f", *i])),
    st.sampled_from(["o a", "o b", "g grp", "usemtl m", "usemtl", "mtllib m.mtl", "mtllib", "# c", "", "vn 0 0 1",
                     "s off", "o", "\x00", "v\t0\t0\t0"]),
)
VALID_TRIANGLE = ["v 0 0 0", "v 1 0 0", "v 0 1 0", "v 1 1 0.2", "vt 0 0", "vt 1 1", "f 1 2 3", "f 2 4 3"]


@given(st.lists(obj_line, max_size=25), st.booleans(), st.randoms(use_true_random=False))
def test_obj_text_loads_or_fails_cleanly(lines, start_valid, rng):
    text = "\n".join((VALID_TRIANGLE if start_valid else []) + lines)
    (FOLDER / "m.mtl").write_text("newmtl m\nKd 0.5 0.5 0.5\nmap_Kd missing.png\n")
    (FOLDER / "fuzz.obj").write_text(text)
    try:
        obj = read_obj(FOLDER / "fuzz.obj")
    except MimikaError:
        event("fuzz.obj: error")
        return
    assert np.all(np.isfinite(obj.positions)) and np.all(np.isfinite(obj.uvs))
    scene = load_or_error("mesh: {obj: fuzz.obj}\nzones:\n  - {name: z, shape: rectangle, depth_pad: 10,\n"
                          "     corners: [[-9, -9, -9], [9, -9, -9], [9, 9, 9], [-9, 9, 9]]}\n"
                          "muscles:\n  - {name: s, type: sphincter, center: [0.3, 0.3, 0], width: 3, height: 3,"
                          " depth: 5, protrude: 0.1}\n", "obj_scene.yaml")
    if scene is None:
        return
    influence = pack(scene.bases, scene.mesh.rest, scene.mesh.triangles,
                     face_normal_sums(scene.mesh.rest, scene.mesh.triangles))
    c = np.array([rng.uniform(*d.range) for d in scene.spec.deformers])
    pos, nrm = evaluate(scene.mesh.rest, scene.mesh.normals, influence, c)
    assert np.all(np.isfinite(pos)) and np.all(np.isfinite(nrm))


# --- properties of the deformation ------------------------------------------------------------------------

RIG = GRID_SCENE + """\
muscles:
  - {name: pull, type: linear, attachment: [0, 0.9, -0.5], insertion: [0, 0.2, 0.3], angle: 50}
  - {name: ring, type: sphincter, center: [0, -0.4, 0.25], width: 1.2, height: 0.6, depth: 0.5, protrude: 0.1}
  - {name: drop, type: jaw, pivot: [0, 0.2, -0.8], mouth: [0, -0.2, 0.3], angle: 25, range: [-0.5, 1]}
"""


@pytest.fixture(scope="module")
def rig():
    folder = Path(tempfile.mkdtemp(prefix="mimika-rig-"))
    grid_obj(folder / "grid.obj")
    (folder / "scene.yaml").write_text(RIG)
    scene = load_scene(folder / "scene.yaml")
    mesh = scene.mesh
    influence = pack(scene.bases, mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))
    return scene, influence


@st.composite
def contractions(draw: st.DrawFn, ranges: list[tuple[float, float]]) -> np.ndarray:
    return np.array([draw(st.one_of(st.floats(lo, hi), st.sampled_from([lo, hi, 0.0]))) for lo, hi in ranges])


RANGES = [(-1.0, 1.0)] * 3 + [(0.0, 1.0), (0.0, 1.0), (-0.5, 1.0)]


def test_rig_matches_the_ranges_the_properties_draw_from(rig):
    scene, influence = rig
    assert [d.range for d in scene.spec.deformers] == RANGES
    assert {int(k) for k in np.unique(influence.kind)} == {0, 1, 2}  # ADD, BLEND and ROTATE all covered


def test_zero_contraction_is_the_rest_pose_exactly(rig):
    scene, influence = rig
    pos, nrm = evaluate(scene.mesh.rest, scene.mesh.normals, influence, np.zeros(len(RANGES)))
    assert np.array_equal(pos, scene.mesh.rest)
    assert np.allclose(nrm, scene.mesh.normals, atol=1e-12)


@settings(max_examples=40 * SCALE)
@given(data=st.data())
def test_any_contraction_in_range_is_finite(rig, data):
    scene, influence = rig
    c = data.draw(contractions(RANGES))
    pos, nrm = evaluate(scene.mesh.rest, scene.mesh.normals, influence, c)
    assert np.all(np.isfinite(pos)) and np.all(np.isfinite(nrm))
    assert np.allclose(np.linalg.norm(nrm, axis=1), 1.0, atol=1e-6)


@settings(max_examples=25 * SCALE)
@given(data=st.data())
def test_reset_is_exact_and_order_does_not_matter(rig, data):
    """Through the app (keys, set_contraction, reset), as the editor does it."""
    from engine.ecs.components import DeformState
    from engine.ecs.runtime import make_app
    from engine.ecs.systems import contraction_vector
    from engine.ecs.world import reset, set_contraction

    scene, _ = rig
    names = [d.name for d in scene.spec.deformers]
    app = make_app(scene)
    try:
        app.step(1 / 60)
        influence = app.get(DeformState).influence
        rest, normals = scene.mesh.rest, scene.mesh.normals
        steps = data.draw(st.lists(st.tuples(st.sampled_from(names), st.floats(-3, 3)), max_size=12))
        for name, value in steps:  # out-of-range values too: they clamp
            set_contraction(name, value)
        app.step(1 / 60)
        reset()
        app.step(1 / 60)
        assert not contraction_vector().any()
        pos, _ = evaluate(rest, normals, influence, contraction_vector())
        assert np.array_equal(pos, rest)

        target = data.draw(contractions(RANGES))
        order = data.draw(st.permutations(range(len(names))))
        results = []
        for sequence in (range(len(names)), order):
            reset()
            for i in sequence:
                set_contraction(names[i], float(target[i]))
            app.step(1 / 60)
            results.append(evaluate(rest, normals, influence, contraction_vector())[0])
        assert np.array_equal(results[0], results[1])
        assert np.array_equal(contraction_vector(), target)
    finally:
        app.stop()


@settings(max_examples=30 * SCALE)
@given(c=contractions(RANGES), perm=st.permutations(range(6)))
def test_evaluation_is_independent_of_deformer_order(rig, c, perm):
    """Packing the same bases in another slot order (as a reordered scene file would) gives the same mesh."""
    scene, influence = rig
    mesh = scene.mesh
    sums = face_normal_sums(mesh.rest, mesh.triangles)
    other = pack([scene.bases[i] for i in perm], mesh.rest, mesh.triangles, sums)
    a, _ = evaluate(mesh.rest, mesh.normals, influence, c)
    b, _ = evaluate(mesh.rest, mesh.normals, other, c[list(perm)])
    assume(np.all(np.isfinite(a)))
    assert np.allclose(a, b, rtol=0, atol=1e-12)
