"""Does Blender open mimika's glTF with working shape keys? (python -m benchmarks.blender_gltf_check)

Exports the scene (default: the bundled head) to .glb, computes mimika's positions for one expression with
engine.deform.evaluate, then runs Blender headless (Debian package ``blender``; benchmarks/blender_gltf_import.py) to
import the file, set the expression's weight set from the file's extras on the shape keys and compare Blender's
evaluated vertices with mimika's. Not part of the tests: installing Blender is slow. Result: docs/export.md.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from engine.deform.evaluate import evaluate
from engine.export.morph import scene_influence
from engine.export.scene_gltf import contractions_for, export_glb
from engine.scene.build import load_scene
from engine.scene.spec import UNIT_METRES

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = Path(__file__).with_name("blender_gltf_import.py")
TOLERANCE = 1e-5  # metres: float32 storage of a ~0.3 m head, plus Blender's float32 evaluation


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=str(ROOT / "data" / "default.yaml"))
    parser.add_argument("--expression", default="joy")
    parser.add_argument("--blender", default=shutil.which("blender") or "blender")
    args = parser.parse_args(argv)
    if not Path(args.blender).exists() and shutil.which(args.blender) is None:
        print("blender not found: apt-get install blender (or --blender PATH)", file=sys.stderr)
        return 2
    scene = load_scene(args.scene)
    data = export_glb(scene)
    doc = json.loads(data[20:20 + int.from_bytes(data[12:16], "little")])
    extras = doc["scenes"][0]["extras"]["mimika"]
    weights = extras["expressions"][args.expression]
    values = scene.spec.facs.resolve({f"expression {args.expression}": 1.0})
    moved, _ = evaluate(scene.mesh.rest, scene.mesh.normals, scene_influence(scene),
                        contractions_for(scene.spec, values))
    to_gltf = UNIT_METRES.get(scene.spec.units, 1.0) * scene.mesh.frame
    mesh = scene.mesh
    expected = {}
    for part in dict.fromkeys(g.part for g in mesh.groups):  # glTF vertex order: docs/export.md, "Layout"
        index = np.concatenate([mesh.vertex_pos[np.unique(mesh.indices[g.first:g.first + g.count])]
                                for g in mesh.groups if g.part == part])
        expected[f"rest_{part}"] = mesh.rest[index] @ to_gltf.T
        expected[f"moved_{part}"] = moved[index] @ to_gltf.T
    with tempfile.TemporaryDirectory() as tmp:
        glb, npz, job = Path(tmp) / "head.glb", Path(tmp) / "expected.npz", Path(tmp) / "job.json"
        glb.write_bytes(data)
        np.savez(npz, **expected)
        targets = {m["name"]: m.get("extras", {}).get("targetNames", []) for m in doc["meshes"]}
        job.write_text(json.dumps({"glb": str(glb), "npz": str(npz), "weights": weights, "targets": targets}))
        start = time.perf_counter()
        run = subprocess.run([args.blender, "-b", "--factory-startup", "--python", str(SCRIPT), "--", str(job)],
                             capture_output=True, text=True, timeout=600)
        seconds = time.perf_counter() - start
    line = next((ln for ln in run.stdout.splitlines() if ln.startswith("RESULT ")), None)
    if line is None:
        print(run.stdout[-3000:], run.stderr[-3000:], sep="\n", file=sys.stderr)
        return 1
    report = json.loads(line[len("RESULT "):])
    ok = bool(report["objects"])
    print(f"Blender {report['blender']}, {Path(args.scene).name}, expression '{args.expression}' "
          f"({len(weights)} weights), {seconds:.1f} s")
    print(f"{'object':<10} {'vertices':>8} {'keys':>5} names  rest err (m)  moved err (m)  max motion (m)")
    for name, o in report["objects"].items():
        good = o["names_match"] and o["rest_error_m"] < TOLERANCE and o["moved_error_m"] < TOLERANCE
        ok &= good
        print(f"{name:<10} {o['vertices']:>8} {o['shape_keys']:>5} {'ok' if o['names_match'] else 'NO':<6} "
              f"{o['rest_error_m']:>11.2e}  {o['moved_error_m']:>13.2e}  {o['max_motion_m']:>14.4f}")
    print("PASS" if ok else "FAIL", f"(tolerance {TOLERANCE:g} m)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
