"""Segmentation classes (the ``classes`` list of data/dataset.yaml): a class id for every render vertex.

Rules apply in order and a later one overrides an earlier one where both match, so the list reads from the
general (``skin`` everywhere) to the particular (``brows`` on the skin near the brow line). A rule matches a
vertex when it is on one of its ``objects`` (all when absent; names a mesh lacks match nothing, so one list
serves heads with other parts), and within every region it gives: ``near`` a polyline through head points,
``below`` the plane through three head points, or inside a ``uv`` box / ``uv_disc`` of its texture. The label
pass draws each triangle with the class of its last vertex (flat shading), so borders follow mesh edges.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from engine.core.errors import SceneError
from engine.core.schema import Ctx, Field, check_mapping
from engine.core.yamlio import LineList
from engine.geometry.mesh import MeshData
from game.dataset.headpoints import HeadFrame, HeadPoint, parse_point

BACKGROUND = "background"
RULE = {
    "name": Field("str", "class name (rules with the same name share one id)", required=True),
    "objects": Field("str_list", "OBJ objects the rule applies to (default: every drawn object)"),
    "near": Field("mapping", "{through: [points], radius: cm}: within radius of the polyline"),
    "below": Field("list", "three points: below the plane through them (toward -up)"),
    "uv": Field("list", "[u0, v0, u1, v1]: texture coordinates inside this box"),
    "uv_disc": Field("list", "[u, v, radius]: texture coordinates inside this disc"),
}
NEAR = {
    "through": Field("list", "points of the polyline", required=True),
    "radius": Field("float", "distance from it, cm", required=True, extra={"min": 0.0}),
}


@dataclass(frozen=True)
class Rule:
    name: str
    objects: tuple[str, ...] | None
    near: tuple[tuple[HeadPoint, ...], float] | None
    below: tuple[HeadPoint, HeadPoint, HeadPoint] | None
    uv: tuple[float, float, float, float] | None
    uv_disc: tuple[float, float, float] | None


def _numbers(ctx: Ctx, node: LineList, n: int, what: str, line: int) -> tuple[float, ...]:
    if not isinstance(node, list) or len(node) != n or not all(
            isinstance(x, int | float) and not isinstance(x, bool) for x in node):
        raise ctx.fail(f"'{what}' must be {n} numbers", line)
    return tuple(float(x) for x in node)


def parse_rules(ctx: Ctx, node: Any, line: int) -> list[Rule]:
    if not isinstance(node, LineList) or not node:
        raise ctx.fail("'classes' must be a list of rules, e.g. [{name: skin}, {name: eyes, objects: [eye_L]}]",
                       line)
    rules = []
    for i, item in enumerate(node):
        r = check_mapping(ctx, item, RULE, f"class rule {i + 1}")
        if r["name"] == BACKGROUND:
            raise ctx.fail(f"'{BACKGROUND}' is class 0, where nothing is drawn; use another name", r["__line__"])
        lines = r["__lines__"]
        near = None
        if r["near"] is not None:
            n = check_mapping(ctx, r["near"], NEAR, "'near'")
            pts = tuple(parse_point(ctx, p, "a point of 'near'") for p in n["through"])
            near = (pts, float(n["radius"]))
        below = None
        if r["below"] is not None:
            if len(r["below"]) != 3:
                raise ctx.fail("'below' needs three points", lines["below"])
            below = tuple(parse_point(ctx, p, "a point of 'below'") for p in r["below"])
        uv = _numbers(ctx, r["uv"], 4, "uv", lines.get("uv", 0)) if r["uv"] is not None else None
        disc = _numbers(ctx, r["uv_disc"], 3, "uv_disc", lines.get("uv_disc", 0)) if r["uv_disc"] is not None else None
        objects = tuple(r["objects"]) if r["objects"] is not None else None
        rules.append(Rule(r["name"], objects, near, below, uv, disc))  # type: ignore[arg-type]
    return rules


def class_names(rules: list[Rule]) -> list[str]:
    """Index = class id; 0 is the background."""
    return [BACKGROUND, *dict.fromkeys(r.name for r in rules)]


def _near_polyline(p: np.ndarray, points: np.ndarray, radius: float) -> np.ndarray:
    best = np.full(len(p), np.inf)
    segments = zip(points[:-1], points[1:], strict=True) if len(points) > 1 else [(points[0], points[0])]
    for a, b in segments:
        ab = b - a
        t = np.clip(((p - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(p - (a + t[:, None] * ab), axis=1))
    return best <= radius


def vertex_classes(rules: list[Rule], mesh: MeshData, frame: HeadFrame) -> np.ndarray:
    """(R,) uint8 class id per render vertex."""
    names = class_names(rules)
    pos = mesh.rest[mesh.vertex_pos]
    out = np.zeros(len(mesh.vertex_pos), dtype=np.uint8)
    for rule in rules:
        match = np.ones(len(out), dtype=bool)
        if rule.objects is not None:
            parts = [mesh.part_positions[o] for o in rule.objects if o in mesh.part_positions]
            match &= np.isin(mesh.vertex_pos, np.concatenate(parts)) if parts else False
        try:
            if rule.near is not None:
                pts = np.array([frame.resolve(p) for p in rule.near[0]])
                match &= _near_polyline(pos, pts, frame.cm(rule.near[1]))
            if rule.below is not None:
                a, b, c = (frame.resolve(p) for p in rule.below)
                normal = np.cross(b - a, c - a)
                if normal @ frame.axes[1] < 0:
                    normal = -normal
                match &= (pos - a) @ normal < 0
        except SceneError:
            continue  # a head without these landmarks has no such region: its vertices keep the class before
        if rule.uv is not None:
            u0, v0, u1, v1 = rule.uv
            uv = mesh.vertex_uv
            match &= (uv[:, 0] >= u0) & (uv[:, 0] <= u1) & (uv[:, 1] >= v0) & (uv[:, 1] <= v1)
        if rule.uv_disc is not None:
            u, v, r = rule.uv_disc
            match &= np.hypot(mesh.vertex_uv[:, 0] - u, mesh.vertex_uv[:, 1] - v) <= r
        out[match] = names.index(rule.name)
    return out
