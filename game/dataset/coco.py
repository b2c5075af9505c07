"""``--format coco``: the labels as a COCO keypoints file (one image, one 'face' annotation per image).

Keypoints are the 68 iBUG points as COCO triples ``[x, y, v]`` (v = 2 visible, 1 labelled but occluded, 0 on
a head without mimika's landmark names); the box is the mask's non-background extent, ``area`` the box's, and
every mimika label (AUs, pose, identity, mask path…) rides along under ``mimika`` in each annotation.
"""

from __future__ import annotations

from typing import Any

CURVE_NAMES = (["jaw"] * 17 + ["brow_right"] * 5 + ["brow_left"] * 5 + ["nose_bridge"] * 4 + ["nose_base"] * 5
               + ["eye_right"] * 6 + ["eye_left"] * 6 + ["lips_outer"] * 12 + ["lips_inner"] * 8)
KEYPOINTS = [f"{name}_{i}" for i, name in enumerate(CURVE_NAMES)]
# neighbours along each curve, 1-based as COCO's skeleton is; the eyes and lips close
_RUNS = [(0, 16, False), (17, 21, False), (22, 26, False), (27, 30, False), (31, 35, False), (36, 41, True),
         (42, 47, True), (48, 59, True), (60, 67, True)]
SKELETON = [[a + 1, a + 2] for lo, hi, _ in _RUNS for a in range(lo, hi)] + [
    [hi + 1, lo + 1] for lo, hi, closed in _RUNS if closed]


def coco_json(labels: list[dict[str, Any]], manifest: dict[str, Any]) -> dict[str, Any]:
    images, annotations = [], []
    for lab in labels:
        k = lab["intrinsics"]
        image_id = lab["index"]
        images.append({"id": image_id, "file_name": lab["image"], "width": k["width"], "height": k["height"]})
        marks = lab["landmarks_2d"] or [[0.0, 0.0, None]] * len(KEYPOINTS)  # a head without them: v = 0
        points = []
        for x, y, v in marks:
            points += [x, y, 0 if v is None else 2 if v else 1]
        x, y, w, h = lab["bbox"]
        extra = {key: value for key, value in lab.items() if key not in ("landmarks_2d", "image", "bbox")}
        annotations.append({"id": image_id, "image_id": image_id, "category_id": 1, "iscrowd": 0,
                            "bbox": [x, y, w, h], "area": w * h, "keypoints": points,
                            "num_keypoints": sum(1 for p in marks if p[2]), "mimika": extra})
    return {"info": {"description": "mimika synthetic faces", "version": str(manifest.get("mimika_dataset"))},
            "images": images, "annotations": annotations,
            "categories": [{"id": 1, "name": "face", "supercategory": "person", "keypoints": KEYPOINTS,
                            "skeleton": SKELETON}],
            "mimika_classes": manifest.get("classes", [])}
