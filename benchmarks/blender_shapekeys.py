"""Runs inside Blender (``blender -b --factory-startup --python THIS -- job.json``): times shape-key evaluation.

For each case of the job: build the mesh from rest positions and triangles, add one relative shape key per
muscle (rest + its displacement at contraction 1), then per frame set every key's value, let the depsgraph
evaluate, and read the evaluated positions back into numpy — what an exporter would do per frame. Only Blender's
bundled Python and numpy are used (no mimika imports: Blender's interpreter does not see our venv).
"""

import json
import sys
import time

import bpy
import numpy as np


def build(rest: np.ndarray, tris: np.ndarray, name: str):
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(len(rest))
    mesh.vertices.foreach_set("co", rest.astype(np.float32).ravel())
    mesh.loops.add(tris.size)
    mesh.loops.foreach_set("vertex_index", tris.astype(np.int32).ravel())
    mesh.polygons.add(len(tris))
    mesh.polygons.foreach_set("loop_start", np.arange(0, tris.size, 3, dtype=np.int32))
    mesh.polygons.foreach_set("loop_total", np.full(len(tris), 3, dtype=np.int32))
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def run_case(case: dict) -> dict:
    data = np.load(case["npz"])
    rest, tris = data["rest"], data["tris"]
    t0 = time.perf_counter()
    obj = build(rest, tris, "bench")
    obj.shape_key_add(name="Basis", from_mix=False)
    keys = []
    for m in range(int(data["muscles"])):
        index, delta = data[f"index{m}"], data[f"delta{m}"]
        co = rest.copy()
        co[index] += delta
        key = obj.shape_key_add(name=f"m{m}", from_mix=False)
        key.data.foreach_set("co", co.astype(np.float32).ravel())
        keys.append(key)
    setup = time.perf_counter() - t0
    frames = data["contractions"]  # (frames, muscles)
    out = np.empty(len(rest) * 3, dtype=np.float32)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    times = []
    for f, values in enumerate(frames):
        t = time.perf_counter()
        for key, value in zip(keys, values, strict=True):
            key.value = float(value)
        depsgraph.update()
        evaluated = obj.evaluated_get(depsgraph)
        evaluated.data.vertices.foreach_get("co", out)
        if f >= case["warmup"]:
            times.append(time.perf_counter() - t)
    np.save(case["result"], out.reshape(-1, 3))  # the last frame, for the correctness check
    mesh = obj.data
    bpy.data.objects.remove(obj)
    bpy.data.meshes.remove(mesh)
    return {"times": times, "setup_s": setup}


def main() -> None:
    with open(sys.argv[sys.argv.index("--") + 1]) as handle:
        job = json.load(handle)
    results = [run_case(case) for case in job["cases"]]
    with open(job["out"], "w") as handle:
        json.dump({"version": bpy.app.version_string, "threads": bpy.context.scene.render.threads,
                   "results": results}, handle)


main()
