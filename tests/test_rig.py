"""`mimika rig` on heads it was not made for: landmarks against ground truth, scenes that check, render and
export, clear errors for meshes that are no head. The heads are read from ../shared/data, never copied."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
import yaml
from PIL import Image

from game.rig.write import INSIDE_OCCLUSION
from tests.conftest import ROOT

SHARED = ROOT.parent / "shared" / "data"
HEADS = {
    "ict": (SHARED / "ict_facekit" / "generic_neutral_mesh.obj", ROOT / "tests" / "scenes" / "ict_landmarks.yaml"),
    "makehuman": (SHARED / "makehuman_head" / "makehuman_head.obj",
                  ROOT / "tests" / "scenes" / "makehuman_landmarks.yaml"),
    "lee_perry_smith": (SHARED / "lee_perry_smith" / "LeePerrySmith.obj",
                        ROOT / "tests" / "scenes" / "lee_perry_smith_landmarks.yaml"),
}
REQUIRED = ["eye_R_outer", "eye_R_inner", "eye_L_inner", "eye_L_outer", "lip_corner_R", "lip_corner_L", "nose_tip",
            "brow_R_outer", "brow_R_inner", "brow_L_inner", "brow_L_outer"]
# Landmark error / outer-eye-corner distance, per head: the goal is 0.05 for every required landmark, and
# every head meets it (docs/rigging.md; worst: ICT, the kit's own 68 artist landmarks, 0.043, an inner eye corner,
# turned 10° 0.037; MakeHuman's hand-placed file 0.047, the inner brow ends, placed without brow hair; Lee
# Perry-Smith's hand-placed file 0.040, the left outer brow end).
LIMITS = {name: dict.fromkeys(REQUIRED, 0.05) for name in ("ict", "makehuman", "lee_perry_smith")}


def mimika(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "game", *args], capture_output=True, text=True, env=env, cwd=cwd,
                          timeout=300)


@pytest.fixture(scope="module")
def rigged(tmp_path_factory) -> dict[str, Path]:
    """Every real head rigged once, as a user would: `mimika rig HEAD.obj --out SCENE`."""
    folder = tmp_path_factory.mktemp("rigs")
    out = {}
    for name, (obj, _) in HEADS.items():
        result = mimika("rig", str(obj), "--out", str(folder / f"{name}.yaml"), cwd=folder)
        assert result.returncode == 0 and "Traceback" not in result.stderr, result.stderr
        assert "axes detected: up +y, front +z" in result.stderr
        out[name] = folder / f"{name}.yaml"
        (folder / f"{name}.log").write_text(result.stderr)
    return out


@pytest.mark.parametrize("name", list(HEADS))
def test_landmarks_match_ground_truth(rigged, name):
    found = yaml.safe_load(rigged[name].with_name(f"{name}_landmarks.yaml").read_text())
    truth = yaml.safe_load(HEADS[name][1].read_text())
    eyes = np.linalg.norm(np.subtract(truth["eye_R_outer"], truth["eye_L_outer"]))
    errors = {k: float(np.linalg.norm(np.subtract(found[k], truth[k])) / eyes) for k in LIMITS[name]}
    too_far = {k: round(e, 3) for k, e in errors.items() if e > LIMITS[name][k]}
    assert too_far == {}, f"landmark error / eye distance: {errors}"


def test_each_head_s_features_are_found_on_the_head_itself(rigged):
    """What the rig says it found: the scan's closed eyes by their lid lines and its brows by their hair; the
    untextured ICT and the browless MakeHuman, whose brows show no hair, by the skin's depth at the brow's end."""
    logs = {name: rigged[name].with_name(f"{name}.log").read_text() for name in HEADS}
    assert "eye R: closed, corners from the lid line" in logs["lee_perry_smith"]
    assert "eye L: closed, corners from the lid line" in logs["lee_perry_smith"]
    assert "brows R/L: ends from the texture" in logs["lee_perry_smith"]
    for name in ("ict", "makehuman"):
        assert "eye R: corners and lids from the eye opening" in logs[name] and "closed" not in logs[name]
        assert "brows R/L: no brow hair, outer ends where the brow ridge turns back" in logs[name]
        assert "brows: a mirror-symmetric head, both sides averaged" in logs[name]
    assert "mirror-symmetric" not in logs["lee_perry_smith"], "the scan's brows are its own hair, not symmetric"


@pytest.mark.parametrize("name", ["ict", "makehuman"])
def test_a_symmetric_head_gets_symmetric_brows(rigged, name):
    """ICT-FaceKit and MakeHuman are mirror images of themselves about x = 0: their browless brows, placed from
    both sides at once, are too (the registration alone put ICT's outer ends 0.03 eye distances apart in height)."""
    found = yaml.safe_load(rigged[name].with_name(f"{name}_landmarks.yaml").read_text())
    eyes = np.linalg.norm(np.subtract(found["eye_R_outer"], found["eye_L_outer"]))
    for end in ("inner", "mid", "outer"):
        right, left = np.asarray(found[f"brow_R_{end}"]), np.asarray(found[f"brow_L_{end}"])
        assert np.linalg.norm(right - left * [-1.0, 1.0, 1.0]) / eyes < 0.005, (end, right, left)


@pytest.mark.parametrize("name", list(HEADS))
def test_rigged_scenes_check_render_and_export(rigged, name, tmp_path):
    scene = rigged[name]
    check = mimika("check", str(scene), cwd=tmp_path)
    assert check.returncode == 0, check.stderr
    for kind in ("rectangle", "triangle", "sheet", "linear", "sphincter", "jaw", "eyelid"):
        assert f" {kind} " in check.stdout, kind
    assert "7 expressions" in check.stdout
    rest, joy = tmp_path / "rest.png", tmp_path / "joy.png"
    for out, extra in ((rest, []), (joy, ["--expression", "joy", "--au", "AU26=0.6"])):
        result = mimika("render", str(scene), "--out", str(out), "--size", "160x160", "--no-plugins", "--mode",
                        "clay", *extra, cwd=tmp_path)
        assert result.returncode == 0, result.stderr
    a, b = (np.asarray(Image.open(p)).astype(int) for p in (rest, joy))
    changed = np.abs(a - b).max(axis=2) > 20
    rows = np.nonzero(changed.any(axis=1))[0]
    assert changed.sum() > 100 and rows.mean() > 60, "joy with an open jaw must move the lower face"
    export = mimika("export", str(scene), "--out", str(tmp_path / "head.glb"), cwd=tmp_path)
    assert export.returncode == 0, export.stderr


@pytest.mark.parametrize("name", list(HEADS))
def test_every_rigged_muscle_moves_the_face_as_far_as_on_the_reference_rig(rigged, name):
    """game.rig.calibrate: on any head a muscle at contraction 1 moves the landmarks where a face is read (brows,
    lids, lips, nostrils, cheeks, chin) as far, per eye distance, as on ICT where the tables are tuned; a muscle
    that moves them another way, or none of them much, reaches as far in the head's own proportion; one whose
    factor would be extreme is left alone (a landmark is off there)."""
    from engine.scene.build import load_scene
    from game.rig import standard
    from game.rig.calibrate import ANGLE_GAINED, GAIN_LIMITS, RISE_ONLY, motion_gain, motions, reaches

    marks = yaml.safe_load(rigged[name].with_name(f"{name}_landmarks.yaml").read_text())
    ict = yaml.safe_load(HEADS["ict"][1].read_text())
    scale = (np.linalg.norm(np.subtract(marks["eye_R_outer"], marks["eye_L_outer"]))
             / np.linalg.norm(np.subtract(ict["eye_R_outer"], ict["eye_L_outer"])))
    scene = load_scene(rigged[name])
    moved = motions(scene)
    gains = {m: motion_gain(m, moved[m]) for m in moved}
    by_motion = {m for m, g in gains.items() if g is not None and abs(g - 1.0) < 0.01}
    assert len(by_motion) >= 25, gains
    # a smile and a frown read by the lip corners' rise: their pullers are matched there on every head
    assert {f"{m[:-2]}_{side}" for m in RISE_ONLY for side in "RL"} <= by_motion, gains
    # and the lower lids by their angle (an eye narrower or rounder than ICT's raised its lid less in AU7)
    assert {f"{m[:-2]}_{side}" for m in ANGLE_GAINED for side in "RL"} <= by_motion, gains
    found = reaches(scene)
    ratios = {m: found[m] / (standard.REACH_CM[standard.right_name(m)] * scale) for m in found
              if standard.right_name(m) in standard.REACH_CM and m not in by_motion}
    calibrated = [r for r in ratios.values() if 1 / GAIN_LIMITS[1] < r < 1 / GAIN_LIMITS[0]]
    # one factor for every reach-matched muscle: the rig's scale (from the registration) is not the eye distance's
    if calibrated:
        middle = float(np.median(calibrated))
        assert 0.8 < middle < 1.25 and all(abs(r / middle - 1.0) < 0.05 for r in calibrated), ratios


@pytest.mark.parametrize("name", ["lee_perry_smith", "makehuman"])
def test_a_head_without_teeth_gets_them_behind_its_lips(rigged, name, tmp_path):
    """game.rig.teeth: the scan and MakeHuman's head have no teeth or tongue; the rig writes the generated head's
    (and gums) beside the scene (mesh.extra), the jaw turns the lower row, and they show only when the mouth
    opens: at rest the face is drawn as without them (nothing pokes through the lips), open they fill part of the
    cavity."""
    scene = rigged[name]
    data = yaml.safe_load(scene.read_text())
    assert data["mesh"]["extra"] == [f"{name}_mouth.obj"] and (scene.parent / f"{name}_mouth.obj").is_file()
    pieces = ["mimika_teeth", "mimika_gums", "mimika_tongue"]
    assert data["mesh"]["draw"][-3:] == pieces and not set(pieces) & set(data["mesh"]["select"])
    assert [m["rigid"] for m in data["muscles"] if "rigid" in m] == [pieces]
    assert "extra" not in yaml.safe_load(rigged["ict"].read_text())["mesh"], "ICT-FaceKit has teeth of its own"
    assert all(data["mesh"]["materials"][p] == {"occlusion": INSIDE_OCCLUSION} for p in pieces)
    bare = scene.with_name(f"{name}_bare.yaml")  # the same scene without them
    mesh = data["mesh"]
    del mesh["extra"]
    mesh["draw"] = mesh["draw"][:-3]
    mesh["materials"] = {k: v for k, v in mesh["materials"].items() if k not in pieces}
    if not mesh["materials"]:
        del mesh["materials"]
    for m in data["muscles"]:
        m.pop("rigid", None)
    bare.write_text(yaml.safe_dump(data, sort_keys=False))
    shots = {}
    for label, path in (("teeth", scene), ("bare", bare)):
        for pose, extra in (("rest", []), ("open", ["--au", "AU26=1", "--au", "AU25=1"])):
            out = tmp_path / f"{label}_{pose}.png"
            result = mimika("render", str(path), "--out", str(out), "--size", "200x200", "--no-plugins", *extra,
                            cwd=scene.parent)
            assert result.returncode == 0, result.stderr
            shots[label, pose] = np.asarray(Image.open(out).convert("L")).astype(int)
    assert (np.abs(shots["teeth", "rest"] - shots["bare", "rest"]) > 10).sum() < 10
    shown = shots["teeth", "open"] - shots["bare", "open"]
    assert (shown > 25).sum() > 30, "the open mouth shows teeth, lighter than the cavity behind them"


def test_gaze_and_lids_only_where_the_head_has_eyes(rigged):
    with_eyes = yaml.safe_load(rigged["ict"].read_text())
    without = yaml.safe_load(rigged["lee_perry_smith"].read_text())
    assert any(m["type"] == "gaze" for m in with_eyes["muscles"])
    assert not any(m["type"] == "gaze" for m in without["muscles"])
    lids = next(m for m in with_eyes["muscles"] if m["name"] == "lid_upper_R")
    assert "M_EyeLashes" in lids["objects"], "lashes follow the lids"
    assert with_eyes["mesh"]["materials"]["M_EyeLashes"]["opacity"] < 1, "untextured lash cards are a shade"
    assert not any("opacity" in m for m in without["mesh"]["materials"].values()), "no lash cards to shade"
    assert {k: v for k, v in with_eyes["mesh"]["materials"].items() if "occlusion" in v} == {
        "M_Teeth": {"occlusion": INSIDE_OCCLUSION}, "M_GumsTongue": {"occlusion": INSIDE_OCCLUSION}}, \
        "the materials of the teeth and tongue alone take the occlusion of the inside of a mouth"
    assert "M_EyeLashes" in with_eyes["mesh"]["draw"] and "M_EyeOcclusion" not in with_eyes["mesh"]["draw"], \
        "shells that hug the eyeball (shading helpers) would hide the eyes"
    assert with_eyes["mesh"]["select"] == ["M_Face", "M_BackHead"], "the skin: the face and what is welded to it"
    rigid = [set(m["rigid"]) for m in with_eyes["muscles"] if "rigid" in m]
    assert rigid and all(r == {"M_Teeth", "M_GumsTongue"} for r in rigid), "teeth and tongue follow the jaw"


def test_a_turned_head_is_found_and_a_wrong_front_is_named(tmp_path):
    """The generated head with +z up and -y front: detected; then --front +z is refused with the right axes."""
    from engine.geometry.objfile import read_obj

    source = ROOT / "data" / "head" / "head.obj"
    lines = []
    for line in source.read_text().splitlines():
        if line.startswith("v "):
            x, y, z = (float(v) for v in line.split()[1:4])
            line = f"v {x:.5f} {-z:.5f} {y:.5f}"  # (x, y, z) -> (x, -z, y): up becomes +z, front -y
        elif line.startswith("mtllib"):
            continue
        lines.append(line)
    turned = tmp_path / "turned.obj"
    turned.write_text("\n".join(lines) + "\n")
    assert read_obj(turned).parts
    result = mimika("rig", str(turned), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "axes detected: up +z, front -y" in result.stderr
    scene = yaml.safe_load((tmp_path / "turned.yaml").read_text())
    assert scene["mesh"]["up"] == "+z" and scene["mesh"]["front"] == "-y"
    wrong = mimika("rig", str(turned), "--up", "+z", "--front", "+y", "--out", str(tmp_path / "w.yaml"), cwd=tmp_path)
    assert wrong.returncode == 2 and "Traceback" not in wrong.stderr
    assert "looks along -y" in wrong.stderr


@pytest.mark.parametrize("shape", ["sphere", "box", "capsule"])
def test_a_mesh_that_is_no_head_says_so(tmp_path, shape):
    mesh = {"sphere": trimesh.creation.icosphere(3, radius=10.0), "box": trimesh.creation.box([10, 20, 15]),
            "capsule": trimesh.creation.capsule(20.0, 8.0)}[shape]
    path = tmp_path / f"{shape}.obj"
    mesh.export(path)
    result = mimika("rig", str(path), cwd=tmp_path)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "found no face" in result.stderr and str(path) in result.stderr
    assert not (tmp_path / f"{shape}.yaml").exists()


def test_rerig_from_corrected_landmarks_keeps_the_old_files(rigged, tmp_path):
    """Move a landmark by hand, re-rig with --landmarks: the scene follows it, the previous scene is kept."""
    scene = tmp_path / "lps.yaml"
    obj = HEADS["lee_perry_smith"][0]
    assert mimika("rig", str(obj), "--out", str(scene), "--quiet", cwd=tmp_path).returncode == 0
    marks_path = tmp_path / "lps_landmarks.yaml"
    marks = yaml.safe_load(marks_path.read_text())
    marks["lip_corner_R"][0] -= 0.05
    marks_path.write_text(yaml.safe_dump(marks))
    result = mimika("rig", str(obj), "--out", str(scene), "--landmarks", str(marks_path), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "kept the previous lps.yaml as lps.yaml.1.bak" in result.stderr
    assert (tmp_path / "lps.yaml.1.bak").is_file()
    assert mimika("check", str(scene), cwd=tmp_path).returncode == 0
    del marks["nose_tip"]
    marks_path.write_text(yaml.safe_dump(marks))
    broken = mimika("rig", str(obj), "--out", str(scene), "--landmarks", str(marks_path), cwd=tmp_path)
    assert broken.returncode == 2 and "lacks nose_tip" in broken.stderr and str(marks_path) in broken.stderr


def test_vertex_order_and_units_do_not_matter(rigged, tmp_path):
    """MakeHuman with its vertices shuffled and its decimetres written as millimetres: the same face, found in
    the new order and the new unit."""
    obj = HEADS["makehuman"][0]
    lines = obj.read_text().splitlines()
    vs = [i for i, line in enumerate(lines) if line.startswith("v ")]
    order = np.random.default_rng(7).permutation(len(vs))  # new position k holds old vertex order[k]
    new_index = np.empty(len(vs), dtype=int)
    new_index[order] = np.arange(len(vs))
    out = []
    for line in lines:
        if line.startswith("v "):
            continue
        if line.startswith("f "):
            corners = []
            for corner in line.split()[1:]:
                v, *rest = corner.split("/")
                corners.append("/".join([str(new_index[int(v) - 1] + 1), *rest]))
            line = "f " + " ".join(corners)
        elif line.startswith("mtllib"):
            line = f"mtllib {obj.with_suffix('.mtl')}"
        out.append(line)
    positions = [[float(c) * 100.0 for c in lines[vs[k]].split()[1:4]] for k in order]
    text = "\n".join(f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in positions) + "\n" + "\n".join(out) + "\n"
    shuffled = tmp_path / "shuffled.obj"
    shuffled.write_text(text)
    result = mimika("rig", str(shuffled), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "units detected: mm" in result.stderr
    found = yaml.safe_load((tmp_path / "shuffled_landmarks.yaml").read_text())
    before = yaml.safe_load(rigged["makehuman"].with_name("makehuman_landmarks.yaml").read_text())
    eyes = np.linalg.norm(np.subtract(before["eye_R_outer"], before["eye_L_outer"]))
    for name in REQUIRED:
        moved = np.linalg.norm(np.asarray(found[name]) / 100.0 - np.asarray(before[name])) / eyes
        assert moved < 0.01, (name, moved)
    given = mimika("rig", str(shuffled), "--units", "cm", "--out", str(tmp_path / "cm.yaml"), cwd=tmp_path)
    assert given.returncode == 0 and yaml.safe_load((tmp_path / "cm.yaml").read_text())["mesh"]["units"] == "cm"


def test_the_template_rigged_as_a_new_head_finds_its_own_landmarks(tmp_path):
    """The generated head, rigged like any OBJ: the eyes, nose and lips land where its own file puts them (its
    painted brows end short of where the vocabulary puts brow tails, so the outer brows are left out)."""
    result = mimika("rig", str(ROOT / "data" / "head" / "head.obj"), "--out", str(tmp_path / "self.yaml"),
                    cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    found = yaml.safe_load((tmp_path / "self_landmarks.yaml").read_text())
    truth = yaml.safe_load((ROOT / "data" / "head" / "landmarks.yaml").read_text())
    eyes = np.linalg.norm(np.subtract(truth["eye_R_outer"], truth["eye_L_outer"]))
    errors = {k: float(np.linalg.norm(np.subtract(found[k], truth[k])) / eyes) for k in REQUIRED[:7]}
    assert max(errors.values()) < 0.03, errors


def test_the_bundled_scene_s_muscles_are_what_the_rig_writes_for_its_head(tmp_path):
    """data/default.yaml's muscles are the standard rig as `mimika rig` calibrates it for the bundled head, from
    the head's own landmarks: a change to the rig that is not pasted there fails here."""
    head = ROOT / "data" / "head"
    result = mimika("rig", str(head / "head.obj"), "--landmarks", str(head / "landmarks.yaml"), "--out",
                    str(tmp_path / "bundled.yaml"), cwd=tmp_path)
    assert result.returncode == 0, result.stderr

    def muscles(path: Path) -> str:
        text = path.read_text()
        return text[text.index("\nmuscles:\n"):]

    assert muscles(ROOT / "data" / "default.yaml") == muscles(tmp_path / "bundled.yaml")


def test_a_head_turned_off_its_axes_is_straightened(tmp_path):
    """ICT-FaceKit turned 10° about up and moved: the turn is found from the head's symmetry, and the landmarks
    are as good as on the straight head (the scan of a real person is rarely aligned with the OBJ's axes)."""
    import math

    a = math.radians(10.0)
    turn = np.array([[math.cos(a), 0.0, math.sin(a)], [0.0, 1.0, 0.0], [-math.sin(a), 0.0, math.cos(a)]])
    shift = np.array([5.0, 100.0, -3.0])
    obj, truth_file = HEADS["ict"]
    lines = []
    for line in obj.read_text().splitlines():
        if line.startswith("v "):
            p = np.array([float(x) for x in line.split()[1:4]]) @ turn.T + shift
            line = f"v {p[0]:.5f} {p[1]:.5f} {p[2]:.5f}"
        elif line.startswith("mtllib"):
            line = f"mtllib {obj.with_name('ICTFaceModelMaterial.mtl')}"
        lines.append(line)
    turned = tmp_path / "turned.obj"
    turned.write_text("\n".join(lines) + "\n")
    result = mimika("rig", str(turned), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert re.search(r"head turned -(9|10)\.\d° about up", result.stderr), result.stderr
    found = yaml.safe_load((tmp_path / "turned_landmarks.yaml").read_text())
    truth = yaml.safe_load(truth_file.read_text())
    eyes = np.linalg.norm(np.subtract(truth["eye_R_outer"], truth["eye_L_outer"]))
    errors = {k: float(np.linalg.norm(np.asarray(found[k]) - (np.asarray(truth[k]) @ turn.T + shift)) / eyes)
              for k in LIMITS["ict"]}
    too_far = {k: round(e, 3) for k, e in errors.items() if e > LIMITS["ict"][k]}
    assert too_far == {}, errors
    assert mimika("check", str(tmp_path / "turned.yaml"), cwd=tmp_path).returncode == 0


def test_a_half_space_is_mirrored_scaled_and_turned_with_the_muscle():
    """The left copy keeps the other side (its plane's point mirrored too); the point's offset turns with the
    OBJ's axes and scales, the blend scales, and 'keep' stays in the scene frame."""
    from game.rig import standard

    spec = {"name": "m_R", "type": "sheet", "spread": 1.0,
            "half_space": {"point": standard.at("glabella", 0.5), "keep": "-x", "blend": 3.0}}
    left = standard.mirror(spec)
    assert left["name"] == "m_L"
    assert left["half_space"] == {"point": standard.at("glabella", -0.5), "keep": "+x", "blend": 3.0}
    frame = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])  # rows: right, up, front in OBJ axes
    out = standard.scaled(left, 0.2, {}, frame)["half_space"]
    assert out["point"] == {"at": "glabella", "offset": [0.0, -0.1, 0.0]}
    assert out["keep"] == "+x" and out["blend"] == pytest.approx(0.6)
    assert standard.fmt(out) == "{point: {at: glabella, offset: [0, -0.1, 0]}, keep: +x, blend: 0.6}"


def test_a_head_whose_file_name_yaml_would_misread_rigs(tmp_path):
    """A comma, a colon or a '#' in the head's name: the scene quotes its paths, so it checks and renders."""
    import shutil

    head = ROOT / "data" / "head"
    obj = tmp_path / "my head, v2: #1.obj"
    shutil.copy(head / "head.obj", obj)
    result = mimika("rig", str(obj), "--landmarks", str(head / "landmarks.yaml"), "--quiet", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    scene = obj.with_suffix(".yaml")
    assert yaml.safe_load(scene.read_text())["mesh"]["obj"] == obj.name
    check = mimika("check", str(scene), cwd=tmp_path)
    assert check.returncode == 0, check.stderr
