"""Export: glTF morph targets read back with pygltflib match engine.deform.evaluate; OBJ; GIF/MP4 clips; CLI errors.

The glTF is decoded here with pygltflib and a few lines of numpy (sparse accessors included), and the weights of
the non-linear targets are computed from the rules documented in docs/export.md and stored in the file — not
with mimika's own weight code — so a mistake in either the writer or the rules shows up as a mismatch.
Tolerance: positions 1e-5 × head size (float32 storage), normals 1e-4 (after normalisation).
"""

from __future__ import annotations

import math
import struct

import numpy as np
import pygltflib
import pytest
from PIL import Image, ImageSequence

from engine.deform.evaluate import evaluate
from engine.export.morph import scene_influence
from engine.export.scene_gltf import contractions_for, export_glb
from engine.face.animation import Timeline
from engine.geometry.objfile import read_obj
from engine.scene.build import load_scene
from tests.conftest import DEFAULT_SCENE
from tests.helpers import grid_scene
from tests.test_cli import assert_user_error, mimika

POS_TOL, NRM_TOL = 1e-5, 1e-4
COMPONENTS = {5126: np.float32, 5123: np.uint16, 5125: np.uint32}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}

TIMELINE = """\
fps: 10
keys:
  - {time: 0, face: {}}
  - {time: 0.5, face: {joy: 1.0}}
  - {time: 1.0, face: {expression surprise: 1, AU26: 0.3}}
"""


class Glb:
    """Decoded view of a GLB through pygltflib: accessors as numpy arrays."""

    def __init__(self, data: bytes) -> None:
        self.gltf = pygltflib.GLTF2.load_from_bytes(data)
        self.blob = self.gltf.binary_blob()

    def _view(self, index: int, dtype, count: int, width: int, offset: int = 0) -> np.ndarray:
        view = self.gltf.bufferViews[index]
        start = (view.byteOffset or 0) + offset
        return np.frombuffer(self.blob, dtype=dtype, count=count * width, offset=start).reshape(count, width)

    def accessor(self, index: int) -> np.ndarray:
        acc = self.gltf.accessors[index]
        width = WIDTH[acc.type]
        dtype = COMPONENTS[acc.componentType]
        if acc.bufferView is None:
            out = np.zeros((acc.count, width), dtype=dtype)
        else:
            out = self._view(acc.bufferView, dtype, acc.count, width, acc.byteOffset or 0).copy()
        if acc.sparse is not None:
            sp = acc.sparse
            idx = self._view(sp.indices.bufferView, COMPONENTS[sp.indices.componentType], sp.count, 1,
                             sp.indices.byteOffset or 0).ravel()
            out[idx] = self._view(sp.values.bufferView, dtype, sp.count, width, sp.values.byteOffset or 0)
        return out

    @property
    def extras(self) -> dict:
        return self.gltf.scenes[0].extras["mimika"]


def weights_from_rules(extras: dict, contractions: dict[str, float]) -> dict[str, float]:
    """docs/export.md, 'Weight rules', written out again independently of engine/export/morph.py."""
    out = {}
    for t in extras["targets"]:
        c = contractions.get(t["deformer"], 0.0)
        a = t["angle"]
        if t["rule"] == "linear":
            out[t["name"]] = c
        elif t["rule"] == "sine":
            out[t["name"]] = math.sin(c * a) / math.sin(a)
        elif t["rule"] == "versine":
            out[t["name"]] = (1 - math.cos(c * a)) / (1 - math.cos(a))
        else:
            den = sum(abs(contractions.get(n, 0.0)) for n in t["share"])
            out[t["name"]] = abs(c) * c / den if den else 0.0
    return out


def morphed(glb: Glb, scene, weights: dict[str, float]) -> tuple[list, list]:
    """(glTF vertices, mimika position index) per primitive after rest + Σ w·Δ, in scene coordinates."""
    mesh = scene.mesh
    results = []
    for node in glb.gltf.nodes:
        if node.mesh is None:
            continue
        gmesh = glb.gltf.meshes[node.mesh]
        names = (gmesh.extras or {}).get("targetNames", [])
        groups = [g for g in mesh.groups if g.part == gmesh.name]
        for prim, group in zip(gmesh.primitives, groups, strict=True):
            pos = glb.accessor(prim.attributes.POSITION).astype(np.float64) + node.translation
            nrm = glb.accessor(prim.attributes.NORMAL).astype(np.float64)
            for name, target in zip(names, prim.targets or [], strict=True):
                w = weights.get(name, 0.0)
                pos += w * glb.accessor(target["POSITION"])
                nrm += w * glb.accessor(target["NORMAL"])
            nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
            # Layout (docs/export.md): a primitive's vertices are its group's render vertices, in order.
            verts = np.unique(mesh.indices[group.first:group.first + group.count])
            results.append((pos, nrm, mesh.vertex_pos[verts]))
    return results


def assert_matches(glb: Glb, scene, contractions: dict[str, float], weights: dict[str, float] | None = None):
    c = contractions_for(scene.spec, contractions)
    expected_pos, expected_nrm = evaluate(scene.mesh.rest, scene.mesh.normals, scene_influence(scene), c)
    named = {d.name: float(v) for d, v in zip(scene.spec.deformers, c, strict=True)}
    weights = weights if weights is not None else weights_from_rules(glb.extras, named)
    moved = 0.0
    for pos, nrm, index in morphed(glb, scene, weights):
        assert np.abs(pos - expected_pos[index]).max() <= POS_TOL * scene.mesh.size
        assert np.abs(nrm - expected_nrm[index]).max() <= NRM_TOL
        moved = max(moved, float(np.abs(expected_pos[index] - scene.mesh.rest[index]).max()))
    return moved


@pytest.fixture(scope="module")
def default_scene():
    return load_scene(DEFAULT_SCENE)


@pytest.fixture(scope="module")
def default_glb(default_scene, tmp_path_factory):
    path = tmp_path_factory.mktemp("anim") / "face.yaml"
    path.write_text(TIMELINE)
    timeline = Timeline.load(path, default_scene.spec.facs)
    return Glb(export_glb(default_scene, timeline)), timeline


def test_round_trip_random_contractions(default_scene, default_glb):
    glb, _ = default_glb
    rng = np.random.default_rng(7)
    rules = {t["rule"] for t in glb.extras["targets"]}
    assert {"linear", "sine", "versine"} <= rules  # muscles and rotations (jaw, lids, gaze) are all there
    for _ in range(4):
        values = {d.name: rng.uniform(*d.range) for d in default_scene.spec.deformers}
        assert assert_matches(glb, default_scene, values) > 0.1  # and the face really moved


def test_round_trip_blend_overlaps(tmp_path):
    """Zones sharing vertices (thesis eq. 3.1) come out exactly through their #blend targets."""
    scene = load_scene(grid_scene(tmp_path))
    glb = Glb(export_glb(scene))
    assert any(t["rule"] == "blend" for t in glb.extras["targets"])
    rng = np.random.default_rng(3)
    for _ in range(4):
        values = {d.name: rng.uniform(*d.range) for d in scene.spec.deformers}
        assert assert_matches(glb, scene, values) > 0.01


def test_expression_weight_sets_in_extras(default_scene, default_glb):
    glb, _ = default_glb
    facs = default_scene.spec.facs
    assert set(glb.extras["expressions"]) == set(facs.expressions)
    assert "AU12" in glb.extras["action_units"] and "AU12L" in glb.extras["action_units"]
    for name in ("joy", "surprise"):
        values = facs.resolve({f"expression {name}": 1.0})
        assert assert_matches(glb, default_scene, values, glb.extras["expressions"][name]) > 0.05


def test_animation_samples_match_timeline(default_scene, default_glb):
    glb, timeline = default_glb
    anim = glb.gltf.animations[0]
    node_of = {ch.target.node: ch.sampler for ch in anim.channels}
    times = glb.accessor(anim.samplers[0].input).ravel()
    assert len(times) == timeline.frame_count == 11
    frame = 7
    weights = {}
    for node, sampler in node_of.items():
        names = glb.gltf.meshes[glb.gltf.nodes[node].mesh].extras["targetNames"]
        out = glb.accessor(anim.samplers[sampler].output).reshape(len(times), len(names))
        weights.update(zip(names, out[frame].tolist(), strict=True))
    assert assert_matches(glb, default_scene, timeline.sample(float(times[frame])), weights) > 0.05


def test_layout_nodes_textures_and_sparse(default_glb):
    glb, _ = default_glb
    g = glb.gltf
    names = [n.name for n in g.nodes]
    assert {"skin", "eye_L", "eye_R"} <= set(names)  # the eyes are nodes of their own
    root = g.nodes[g.scenes[0].nodes[0]]
    assert root.name == "mimika" and np.allclose(np.array(root.matrix).reshape(4, 4).T[:3, :3], 0.01 * np.eye(3))
    assert len(g.images) >= 2 and all(im.bufferView is not None for im in g.images)  # embedded
    skin = next(m for m in g.meshes if m.name == "skin")
    assert len(skin.extras["targetNames"]) == len(skin.primitives[0].targets) > 10
    assert any(g.accessors[t["POSITION"]].sparse is not None for t in skin.primitives[0].targets)
    for t in skin.primitives[0].targets:
        acc = g.accessors[t["POSITION"]]
        assert acc.min is not None and acc.max is not None  # required for target POSITION


def test_trimesh_reads_the_file(default_glb, tmp_path):
    import trimesh

    glb, _ = default_glb
    path = tmp_path / "head.glb"
    glb.gltf.save_binary(str(path))
    loaded = trimesh.load(path)
    assert isinstance(loaded, trimesh.Scene) and len(loaded.geometry) >= 4
    assert sum(len(m.faces) for m in loaded.geometry.values()) > 10_000


def test_glb_header_is_valid(default_scene):
    data = export_glb(default_scene)
    magic, version, length = struct.unpack("<III", data[:12])
    assert (magic, version, length) == (0x46546C67, 2, len(data)) and length % 4 == 0


# -- command line ------------------------------------------------------------------------------------------------

def test_cli_export_glb_and_obj(tmp_path, default_scene):
    timeline = tmp_path / "t.yaml"
    timeline.write_text(TIMELINE)
    result = mimika("export", "--out", str(tmp_path / "head.glb"), "--animate", str(timeline))
    assert result.returncode == 0, result.stderr
    assert Glb((tmp_path / "head.glb").read_bytes()).gltf.animations

    result = mimika("export", "--expression", "joy", "--out", str(tmp_path / "joy.obj"))
    assert result.returncode == 0, result.stderr
    mtl = (tmp_path / "joy.mtl").read_text()
    assert "map_Kd joy_" in mtl
    for line in mtl.splitlines():
        if line.startswith(("map_Kd", "norm")):
            assert (tmp_path / line.split()[1]).is_file()
    obj = read_obj(tmp_path / "joy.obj")
    values = default_scene.spec.facs.resolve({"expression joy": 1.0})
    c = contractions_for(default_scene.spec, values)
    expected, _ = evaluate(default_scene.mesh.rest, default_scene.mesh.normals, scene_influence(default_scene), c)
    drawn = np.unique(default_scene.mesh.vertex_pos)
    assert np.abs(obj.positions - expected[drawn]).max() < 1e-5
    assert set(obj.parts) == {g.part for g in default_scene.mesh.groups}


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--out", "head.fbx"], "--out: the file name must end in .glb, .obj"),
        (["--out", "/nonexistent/head.glb"], "--out: folder '/nonexistent' does not exist"),
        (["--out", "x.glb", "--expression", "joyy"], "--expression: unknown expression 'joyy' (did you mean 'joy'?)"),
        (["--out", "x.obj", "--animate", "t.yaml"], "--animate: key-frame animation needs a .glb output"),
        (["--out", "x.glb", "--animate", "missing.yaml"], "--animate: file 'missing.yaml' not found"),
        (["--out", "x.glb", "--set", "jaw=9"], "--set: 9 is outside the range"),
    ],
)
def test_cli_export_errors(tmp_path, args, fragment):
    (tmp_path / "t.yaml").write_text(TIMELINE)
    assert_user_error(mimika("export", *args, cwd=tmp_path), fragment)


def test_cli_export_bad_timeline_reports_file_line(tmp_path):
    (tmp_path / "t.yaml").write_text(TIMELINE.replace("joy: 1.0", "jyo: 1.0"))
    assert_user_error(mimika("export", "--out", "x.glb", "--animate", "t.yaml", cwd=tmp_path), "t.yaml:4:")


def test_render_gif_turntable_with_timeline(tmp_path):
    (tmp_path / "t.yaml").write_text(TIMELINE)
    out = tmp_path / "anim.gif"
    result = mimika("render", "--animate", str(tmp_path / "t.yaml"), "--turntable", "--out", str(out),
                    "--size", "64x64", "--samples", "0")
    assert result.returncode == 0, result.stderr
    frames = [np.asarray(f.convert("RGB"), dtype=np.float64) for f in ImageSequence.Iterator(Image.open(out))]
    assert len(frames) == 11 and Image.open(out).info["duration"] == 100
    assert np.abs(frames[0] - frames[5]).mean() > 5  # the head turned and the face changed


def test_render_mp4_turntable(tmp_path):
    import imageio_ffmpeg

    out = tmp_path / "turn.mp4"
    result = mimika("render", "--turntable", "--fps", "3", "--out", str(out), "--size", "65x48", "--samples", "0")
    assert result.returncode == 0, result.stderr
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    assert meta["size"] == (64, 48) and sum(1 for _ in reader) == 12


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--out", "a.gif"], "--out: a .gif or .mp4 needs --animate TIMELINE.yaml or --turntable"),
        (["--out", "a.gif", "--turntable", "--fps", "0"], "--fps: must be between 1 and 120"),
        (["--out", "a.avi", "--turntable"], "--out: with --animate, --out needs"),
    ],
)
def test_render_clip_errors(tmp_path, args, fragment):
    assert_user_error(mimika("render", *args, cwd=tmp_path), fragment)

