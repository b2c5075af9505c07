"""Do the thesis zones crease or tear at their full range? (python -m benchmarks.zone_quality)

For every zone of the bundled and real-head scenes, at both ends of its range, the deformed mesh (numpy twin)
is compared with the rest mesh over the triangles the zone touches: *flipped* counts triangles whose normal
turned more than 90°, *fold* the largest angle (degrees) between a triangle's normal before and after, and
*stretch* the largest ratio of an edge's length after to before. Each zone is measured with its scene's own
settings and with the feather / slide / depth-test values in FEATHERS / SLIDES / DEPTH_TESTS, so the defaults
can be chosen from figures (docs/scene-format.md, "Defaults that never crease or tear", has the result; the test
tests/test_zone_shapes.py keeps it).
"""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from engine.deform.evaluate import evaluate
from engine.deform.influence import pack
from engine.deform.registry import ZONES
from engine.geometry.mesh import face_normal_sums
from engine.scene.build import build_deformer, load_scene

ROOT = Path(__file__).resolve().parents[1]
SCENES = [ROOT / "data" / "default.yaml"] + [ROOT / "tests" / "scenes" / f"{n}.yaml"
                                              for n in ("makehuman", "ict", "lee_perry_smith")]
FEATHERS = (0.3, 0.5, 0.7)
SLIDES = (True, False)
DEPTH_TESTS = ("front", "range")


def quality(scene, basis, c: float) -> tuple[int, float, float]:
    mesh = scene.mesh
    tris = mesh.triangles[np.isin(mesh.triangles, basis.index).any(axis=1)]
    influence = pack([basis], mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))
    moved, _ = evaluate(mesh.rest, mesh.normals, influence, np.array([c]))

    def normals(p):
        n = np.cross(p[tris[:, 1]] - p[tris[:, 0]], p[tris[:, 2]] - p[tris[:, 0]])
        return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)

    cos = np.clip(np.sum(normals(mesh.rest) * normals(moved), axis=1), -1.0, 1.0)
    edges = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    before = np.linalg.norm(mesh.rest[edges[:, 0]] - mesh.rest[edges[:, 1]], axis=1)
    after = np.linalg.norm(moved[edges[:, 0]] - moved[edges[:, 1]], axis=1)
    stretch = float(np.max(after / np.maximum(before, 1e-12)))
    return int((cos < 0).sum()), float(np.degrees(np.arccos(cos.min()))), stretch


def main() -> int:
    print("| scene | zone | setting | c | flipped | fold ° | stretch |\n|---|---|---|---:|---:|---:|---:|")
    for path in SCENES:
        scene = load_scene(path)
        ctx = scene.context
        for spec in [d for d in scene.spec.deformers if d.kind.section is ZONES]:
            variants = [("scene", spec.params)]
            for f in FEATHERS:
                variants.append((f"feather {f}", {**spec.params, "feather": f}))
            if "slide" in spec.params:
                variants += [(f"slide {s}", {**spec.params, "slide": s}) for s in SLIDES]
            if "depth_test" in spec.params:
                variants += [(f"depth_test {t}", {**spec.params, "depth_test": t}) for t in DEPTH_TESTS]
            for label, params in variants:
                basis = build_deformer(replace(spec, params=params), ctx)
                for c in spec.range:
                    flipped, fold, stretch = quality(scene, basis, c)
                    print(f"| {path.stem} | {spec.name} | {label} | {c:+g} | {flipped} | {fold:.0f} | {stretch:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
