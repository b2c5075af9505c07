"""``mimika rig`` from start to end: axes, units, landmarks (found, or read from a corrected file), the roles of
the head's objects, and the rig written as a scene."""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np

from engine.core.errors import MimikaError, UsageError
from engine.scene.build import coincident
from engine.scene.spec import load_landmarks
from game.rig import standard, teeth
from game.rig.locate import (
    Head,
    Progress,
    Template,
    eye_parts,
    front_view,
    load_head,
    load_template,
    locate,
    nose_tip,
    skin_parts,
)
from game.rig.orient import Fit, fits, symmetry_turn, turn_matrix
from game.rig.write import Parts, Rig, zones

UNITS = {"mm": 10.0, "cm": 1.0, "dm": 0.1, "m": 0.01}  # OBJ units per centimetre
FACE_COST = 0.8  # template cm²: a midline profile further than this from a face's is not a face
FACE_FIT = 0.6  # correlation of the registered front views below which the front is not a face
# ... unless both eyes and the mouth were found on the mesh itself: then an unusual face (extreme proportions of
# the generator's own ranges score 0.45-0.55) is still one
FACE_FIT_FEATURES = 0.35
TEMPLATE_CAMERA = 59.0  # cm from the target: the bundled scene's view of its head
# every landmarks file has these (R = the person's right), whatever the rig uses
MINIMUM = ("eye_R_outer", "eye_R_inner", "eye_L_inner", "eye_L_outer", "lip_corner_R", "lip_corner_L", "nose_tip",
           "brow_R_outer", "brow_R_inner", "brow_L_inner", "brow_L_outer", "nose_bridge")


def required_landmarks(vocabulary: set[str]) -> list[str]:
    """The landmarks of ``vocabulary`` that the written scene names (standard muscles, thesis zones, camera)."""
    groups = {"LIDS": ["x"], "JAW_RIGID": ["x"], "EYE_R": ["x"], "EYE_L": ["x"]}
    text = repr(standard.rig(1.0, groups, True)) + repr(zones(1.0, np.eye(3)))
    return sorted((set(re.findall(r"[A-Za-z_]+", text)) & vocabulary) | set(MINIMUM))


def choose_axes(head: Head, template: Template, up: str | None, front: str | None,
                progress: Progress) -> Fit:
    """The axes given, or the best found; an error when the head faces another way than ``front`` says, or
    when nothing about it looks like a face."""
    every = fits(head, template)
    best = every[0] if every else None
    if best is None or not math.isfinite(best.cost) or best.cost > FACE_COST:
        raise MimikaError("found no face: no way of turning this mesh gives a midline profile with a forehead, "
                          "nose, lips and chin" + (f" (closest misfit {best.cost:.2f} cm², a face is below "
                                                   f"{FACE_COST})" if best and math.isfinite(best.cost) else ""),
                          str(head.obj.path))
    wanted = [f for f in every if (up is None or f.up == up) and (front is None or f.front == front)]
    chosen = wanted[0] if wanted else best
    if chosen is not best and chosen.cost > 2.0 * best.cost and chosen.cost > 0.5 * FACE_COST:
        given = " ".join(f"--{k} {v}" for k, v in (("up", up), ("front", front)) if v)
        raise UsageError(f"with {given} this mesh shows no face; its face looks along {best.front} with up "
                         f"{best.up} (run with --up {best.up} --front {best.front}, or without them)",
                         "--front" if front else "--up")
    how = "given" if up and front else "detected"
    progress(f"axes {how}: up {chosen.up}, front {chosen.front}")
    return chosen


def choose_units(scale: float, units: str | None, progress: Progress) -> str | None:
    if units is not None:
        return units
    name = min(UNITS, key=lambda u: abs(math.log(scale / UNITS[u])))
    if abs(math.log(scale / UNITS[name])) > math.log(1.6):
        progress(f"units not recognised ({scale:.3g} per cm of a typical head); none written "
                 "(give --units if you know them)")
        return None
    progress(f"units detected: {name}")
    return name


def classify(head: Head, marks: dict[str, Any], scale: float, skin: list[str]) -> Parts:
    """Eyeballs, lashes and lids, teeth and tongue, from where each object sits relative to the landmarks."""
    frame = head.frame

    def at(name: str) -> np.ndarray:
        return np.asarray(marks[name], dtype=np.float64) @ frame.T

    eyes = {side: eye_parts(head, at(f"eye_{side}_center"), scale) for side in ("R", "L")}
    balls = {p for names in eyes.values() for p in names}
    eye_y = 0.5 * (at("eye_R_center")[1] + at("eye_L_center")[1])
    span = abs(at("eye_L_outer")[0] - at("eye_R_outer")[0])
    mouth = at("mouth_center")
    half_mouth = 0.5 * abs(at("lip_corner_L")[0] - at("lip_corner_R")[0])
    lashes, rigid, shells = [], [], []
    centres = np.stack([at("eye_R_center"), at("eye_L_center")])
    radius = float(marks.get("eye_radius", 1.2 * scale))
    for name in head.parts:
        if name in skin or name in balls:
            continue
        pts = head.coords[head.mesh.part_positions[name]]
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        centre, size = 0.5 * (lo + hi), hi - lo
        if abs(centre[1] - eye_y) < 1.0 * scale and size[1] < 3.0 * scale and size[0] < span + 3.0 * scale:
            lashes.append(name)  # lashes, tear lines, occlusion shells: they follow the lids
            gap = np.min(np.linalg.norm(pts[:, None, :] - centres[None], axis=2), axis=1)
            if np.median(gap) < 1.15 * radius:
                shells.append(name)  # hugs the eyeball: a shading helper for transparency, which hides the eye
        elif (abs(centre[0] - mouth[0]) < half_mouth and -3.5 * scale < centre[1] - mouth[1] < 1.5 * scale
              and centre[2] < mouth[2] and size[0] < 4.0 * half_mouth):
            rigid.append(name)  # teeth, tongue: behind the lips, follow the jaw
    draw = [name for name in head.parts if name not in shells]
    shade = [mat for name in lashes if name not in shells for mat in dict.fromkeys(head.obj.parts[name].materials)
             if mat in head.obj.materials and head.obj.materials[mat].diffuse_map is None]
    # the teeth's and tongue's own materials (a material the face shares would darken the face too)
    elsewhere = {mat for name in draw if name not in rigid for mat in head.obj.parts[name].materials}
    inside = [mat for name in rigid for mat in dict.fromkeys(head.obj.parts[name].materials)
              if mat in head.obj.materials and mat not in elsewhere]
    # a mouth sack hung from the lips (its rim a copy of their inner margin): welded there, seen from both sides
    sacks = [name for name in rigid if len(coincident(head.mesh, [name], skin)[0])]
    two_sided = [mat for name in sacks for mat in head.obj.parts[name].materials if mat in inside]
    return Parts(draw=draw, skin=skin, eyes={s: v for s, v in eyes.items() if v}, lids=skin + lashes,
                 jaw_rigid=rigid, shade=list(dict.fromkeys(shade)), inside=list(dict.fromkeys(inside)),
                 follow=sacks, two_sided=list(dict.fromkeys(two_sided)))


def rig_head(obj_path: Path, up: str | None, front: str | None, units: str | None,
             landmarks_path: Path | None, progress: Progress) -> Rig:
    template = load_template()
    head = load_head(obj_path)
    progress(f"read {obj_path.name}: {len(head.mesh.rest)} vertices, objects {', '.join(head.parts)}")
    fit = choose_axes(head, template, up, front, progress)
    head = head.turned(fit.up, fit.front)
    yaw, roll = symmetry_turn(head)
    if max(abs(yaw), abs(roll)) >= 1.0:  # smaller turns are within what the registration absorbs
        head = head.rotated(turn_matrix(yaw, roll))
        progress(f"head turned {yaw:+.1f}° about up, {roll:+.1f}° about front: the rig follows it")
    if landmarks_path is not None:
        marks: dict[str, Any] = {k: np.asarray(v, dtype=np.float64) if isinstance(v, tuple) else v
                                 for k, v in load_landmarks(landmarks_path, str(landmarks_path), 1).items()}
        missing = [n for n in required_landmarks(set(template.landmarks)) if n not in marks]
        if missing:
            raise MimikaError(f"the landmarks file lacks {', '.join(missing)} (the rig needs them)",
                              str(landmarks_path))
        ref = template.landmarks
        scale = float(np.linalg.norm(marks["eye_R_outer"] - marks["eye_L_outer"])
                      / np.linalg.norm(ref["eye_R_outer"] - ref["eye_L_outer"]))
        origin = nose_tip(head)
        view = front_view(head, origin, scale)
        progress(f"landmarks read from {landmarks_path.name}")
    else:
        located = locate(head, template, fit.scale, progress)
        features = {"eye R", "eye L", "mouth"} <= set(located.features)
        if located.fit < (FACE_FIT_FEATURES if features else FACE_FIT):
            found = ", ".join(located.features) or "no eye opening or lid line, no lip line"
            raise MimikaError(f"found no face: the front of this mesh does not line up with a face's eyes, nose "
                              f"and mouth (match {located.fit:.2f}, a face scores above {FACE_FIT}, or above "
                              f"{FACE_FIT_FEATURES} where both eyes and the mouth are found on it; found: {found})",
                              str(obj_path))
        marks, scale, view, origin = located.landmarks, located.scale, located.view, located.origin
    units = choose_units(scale, units, progress)
    parts = classify(head, marks, scale, skin_parts(head, view))
    mouth = None
    if not parts.jaw_rigid:  # no teeth or tongue of its own: the generated head's, behind its lips
        mouth = teeth.place(marks, head.frame, scale, view, origin)
        if mouth is not None:
            parts.draw += teeth.OBJECTS
            parts.jaw_rigid += teeth.OBJECTS
            parts.inside += teeth.OBJECTS  # (each piece's material has its object's name)
    added = "" if mouth is None else " (teeth, gums and tongue added" + (
        f", {mouth.shift:.2f} cm further back to clear the lips)" if mouth.shift > 0.005 else ")")
    progress(f"skin {', '.join(parts.skin)}; eyes {', '.join(sum(parts.eyes.values(), [])) or 'none'}; "
             f"lids also {', '.join(p for p in parts.lids if p not in parts.skin) or '-'}; "
             f"jaw {', '.join(parts.jaw_rigid) or '-'}{added}")
    used = head.coords[head.drawn]
    size = float(np.linalg.norm(np.ptp(used, axis=0)))
    return Rig(obj_path, fit.up, fit.front, units, marks, scale, head.frame, parts,
               camera_distance=TEMPLATE_CAMERA * scale / size, mouth=mouth)

