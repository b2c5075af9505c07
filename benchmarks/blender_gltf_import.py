"""Runs inside Blender (``blender -b --factory-startup --python THIS -- job.json``): imports a mimika .glb and checks
its shape keys.

For every mesh object: the shape keys must be the file's target names; then the job's weight set is applied
(slider ranges opened, since Blender clamps key values to them), the depsgraph evaluated, and the world-space
positions compared with mimika's (job's npz, glTF coordinates) by nearest rest vertex. Prints ``RESULT {json}``.
Only Blender's bundled Python, numpy and mathutils are used (Blender's interpreter does not see our venv).
"""

import json
import sys

import bpy
import numpy as np
from mathutils import kdtree

# Debian's Blender 3.4 glTF importer still calls np.bool, which numpy ≥ 1.24 (also Debian's) removed.
if "bool" not in np.__dict__:
    np.bool = np.bool_


def to_gltf(points: np.ndarray) -> np.ndarray:
    """Blender (+Z up, -Y front) back to glTF (+Y up, +Z front): the importer maps (x, y, z) → (x, -z, y)."""
    return np.stack([points[:, 0], points[:, 2], -points[:, 1]], axis=1)


def world_positions(obj, evaluated: bool) -> np.ndarray:
    source = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()) if evaluated else obj
    mesh = source.to_mesh()
    co = np.zeros(len(mesh.vertices) * 3)
    mesh.vertices.foreach_get("co", co)
    co = co.reshape(-1, 3)
    source.to_mesh_clear()
    m = np.array(obj.matrix_world)
    return to_gltf(co @ m[:3, :3].T + m[:3, 3])


def main() -> None:
    with open(sys.argv[sys.argv.index("--") + 1]) as handle:
        job = json.load(handle)
    data = np.load(job["npz"])
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=job["glb"])
    weights = job["weights"]
    report = {"objects": {}, "blender": bpy.app.version_string}
    for obj in [o for o in bpy.data.objects if o.type == "MESH"]:
        keys = obj.data.shape_keys
        names = [k.name for k in keys.key_blocks][1:] if keys else []
        expected_rest, expected_moved = data[f"rest_{obj.data.name}"], data[f"moved_{obj.data.name}"]
        rest = world_positions(obj, evaluated=False)
        if len(rest) == len(expected_rest):  # the importer keeps glTF's vertex order (no merging by default)
            match = np.arange(len(rest))
        else:  # otherwise by nearest rest position (ambiguous only where distinct vertices coincide)
            tree = kdtree.KDTree(len(expected_rest))
            for i, p in enumerate(expected_rest):
                tree.insert(p, i)
            tree.balance()
            match = np.array([tree.find(p)[1] for p in rest])
        for block in keys.key_blocks[1:] if keys else []:
            block.slider_min, block.slider_max = -10.0, 10.0
            block.value = float(weights.get(block.name, 0.0))
        bpy.context.view_layer.update()
        moved = world_positions(obj, evaluated=True)
        report["objects"][obj.name] = {
            "vertices": len(rest), "by_index": len(rest) == len(expected_rest), "shape_keys": len(names),
            "names_match": names == job["targets"].get(obj.data.name, []),
            "rest_error_m": float(np.abs(rest - expected_rest[match]).max()),
            "moved_error_m": float(np.abs(moved - expected_moved[match]).max()),
            "max_motion_m": float(np.abs(expected_moved - expected_rest).max()),
        }
    print("RESULT " + json.dumps(report))


main()
