"""Writing a rig: the landmarks file, the FACS library and the scene, all beside the head, all plain YAML a user
can read and edit (``mimika rig --landmarks FILE`` rebuilds the scene from corrected landmarks)."""

from __future__ import annotations

import json
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from engine.core.yamlio import atomic_write_bytes
from game import DEFAULT_SCENE, ROOT
from game.rig import standard
from game.rig.falloffs import fit_falloffs
from game.rig.teeth import Mouth
from game.rig.teeth import write as write_teeth

FACS = ROOT / "data" / "facs.yaml"
INSIDE_OCCLUSION = 0.4  # the teeth's and tongue's ambient occlusion, as the bundled head's mouth (data/default.yaml)


@dataclass
class Parts:
    """Which of the head's objects play which role in the rig."""

    draw: list[str]
    skin: list[str]
    eyes: dict[str, list[str]] = field(default_factory=dict)  # "R"/"L" -> eyeball objects
    lids: list[str] = field(default_factory=list)  # skin plus lashes
    jaw_rigid: list[str] = field(default_factory=list)  # teeth, tongue
    shade: list[str] = field(default_factory=list)  # materials of lash cards without a texture to cut them out
    inside: list[str] = field(default_factory=list)  # materials of the teeth and tongue alone: a fixed occlusion
    follow: list[str] = field(default_factory=list)  # objects inside the mouth that touch the lips (a sack)
    two_sided: list[str] = field(default_factory=list)  # materials of those, among ``inside``


def landmarks_yaml(marks: dict[str, Any], source: str, units: str) -> str:
    lines = [f"# Landmarks of {source}, found by `mimika rig` (in the OBJ's own coordinates, {units}).",
             "# R = the person's right. Move a point and run `mimika rig HEAD.obj --landmarks THIS_FILE` to re-rig.",
             ""]
    for name, value in marks.items():
        if np.ndim(value) == 0:
            lines.append(f"{name}: {float(value):.6g}")
        else:
            lines.append(f"{name}: [{', '.join(f'{float(c):.6g}' for c in value)}]")
    return "\n".join(lines) + "\n"


def _point(value: Any, scale: float, frame: np.ndarray) -> Any:
    if isinstance(value, dict) and "offset" in value:
        return {"at": value["at"], "offset": standard.frame_vector(value["offset"], scale, frame)}
    return value


def zones(scale: float, frame: np.ndarray) -> list[dict[str, Any]]:
    """The thesis' five zones of the bundled scene (landmarks plus offsets in cm), for this head."""
    out = []
    for zone in yaml.safe_load(DEFAULT_SCENE.read_text(encoding="utf-8"))["zones"]:
        zone = dict(zone)
        if "corners" in zone:
            zone["corners"] = [_point(c, scale, frame) for c in zone["corners"]]
        out.append(zone)
    return out


def facs_library(muscles: set[str]) -> dict[str, Any]:
    """The bundled FACS library without what this rig lacks (gaze without eyeballs, …)."""
    data = yaml.safe_load(FACS.read_text(encoding="utf-8"))
    units: dict[str, Any] = {}
    for name, au in data["action_units"].items():
        kept = dict(au)
        for key in ("muscles", "R", "L"):
            if key in kept:
                kept[key] = {m: w for m, w in kept[key].items() if m in muscles}
                if not kept[key]:
                    del kept[key]
        if any(key in kept for key in ("muscles", "R", "L")):
            units[name] = kept
    sided = {name for name, au in units.items() if "R" in au or "L" in au}

    def known(term: str) -> bool:
        base = term.removeprefix("expression ").strip()
        return base in units or (base[-1:] in "RL" and base[:-1] in sided) or base in muscles \
            or base in data["expressions"]

    expressions = {name: {t: v for t, v in terms.items() if known(t)} for name, terms in data["expressions"].items()}
    return {"action_units": units, "expressions": expressions}


def flow(value: Any) -> str:
    """One YAML value on one line (flow style), as the bundled scenes write points and ranges."""
    return standard.fmt(value) if not isinstance(value, dict) or "offset" in value else \
        "{" + ", ".join(f"{k}: {flow(v)}" for k, v in value.items()) + "}"


def entries(items: list[dict[str, Any]]) -> list[str]:
    lines = []
    for spec in items:
        first = True
        for key, value in spec.items():
            if key in ("corners", "pads"):
                text = "\n" + "\n".join(f"      - {flow(c)}" for c in value)
                lines.append(f"{'  - ' if first else '    '}{key}:{text}")
            else:
                lines.append(f"{'  - ' if first else '    '}{key}: {flow(value)}")
            first = False
    return lines


@dataclass
class Rig:
    obj: Path
    up: str
    front: str
    units: str | None
    landmarks: dict[str, Any]  # OBJ coordinates
    scale: float  # OBJ units per centimetre of the template
    frame: np.ndarray
    parts: Parts
    camera_distance: float
    gains: dict[str, float] = field(default_factory=dict)  # muscle strength factors (game.rig.calibrate)
    mouth: Mouth | None = None  # teeth and tongue the rig adds to a head without them (game.rig.teeth)


def mouth_path(scene_path: Path) -> Path:
    """Where the teeth a rig adds are written: ``HEAD_mouth.obj`` beside the scene."""
    return Path(f"{scene_path.with_suffix('')}_mouth.obj")


def scene_text(rig: Rig, scene_path: Path, landmarks_path: Path, facs_path: Path) -> tuple[str, list[str]]:
    """The scene YAML and the names of its zones and muscles."""
    groups = {"LIDS": rig.parts.lids, "JAW_RIGID": rig.parts.jaw_rigid, "EYE_R": rig.parts.eyes.get("R", []),
              "EYE_L": rig.parts.eyes.get("L", [])}
    muscles = standard.rig(rig.scale, groups, bool(rig.parts.eyes.get("R") and rig.parts.eyes.get("L")), rig.frame,
                           rig.gains)
    fit_falloffs(muscles, rig.landmarks, rig.scale)
    base = scene_path.parent

    def rel(path: Path) -> str:
        """The path relative to the scene, quoted where YAML would read it otherwise ("my head, v2.obj")."""
        text = Path(os.path.relpath(path.resolve(), base.resolve())).as_posix()
        plain = re.fullmatch(r"[A-Za-z0-9_./\-]+", text) is not None and not text.startswith("-")
        return text if plain else json.dumps(text)  # a JSON string is a YAML one

    thesis_zones = zones(rig.scale, rig.frame)
    target = standard.frame_vector([0.0, -1.5, -8.0], rig.scale, rig.frame)
    lines = [
        f"# A rig for {rig.obj.name}, written by `mimika rig` (docs/rigging.md). Edit freely: every point is a",
        "# landmark plus an offset in the OBJ's units; `mimika rig --landmarks` rewrites this file from landmarks.",
        "mesh:",
        f"  obj: {rel(rig.obj)}",
        *([f"  extra: [{rel(mouth_path(scene_path))}]  # teeth, gums, tongue: the head has none"] if rig.mouth else []),
        f"  up: {rig.up}",
        f"  front: {rig.front}",
        *([f"  units: {rig.units}"] if rig.units else []),
        f"  draw: {flow(rig.parts.draw)}",
        f"  select: {flow(rig.parts.skin)}",
        *([f"  follow: {flow(rig.parts.follow)}  # hung from the lips' inner margin: it moves with them"]
          if rig.parts.follow else []),
        *(["  materials:"] if rig.parts.shade or rig.parts.inside else []),
        *(["    # lash cards without an alpha texture: a translucent shade, not opaque black"]
          + [f"    {name}: {{diffuse: [0.08, 0.06, 0.05], opacity: 0.2}}" for name in rig.parts.shade]
          if rig.parts.shade else []),
        *([f"    # inside the mouth, moving with the jaw: as dark as an opened mouth keeps them ({INSIDE_OCCLUSION})"]
          + [f"    {name}: {{occlusion: {INSIDE_OCCLUSION}"
             + (", double_sided: true}" if name in rig.parts.two_sided else "}") for name in rig.parts.inside]
          if rig.parts.inside else []),
        f"landmarks: {rel(landmarks_path)}",
        "camera:",
        f"  distance: {round(rig.camera_distance, 3):g}",
        f"  target: {flow({'at': 'nose_bridge', 'offset': target})}",
        f"action_units: {rel(facs_path)}",
        f"expressions: {rel(facs_path)}",
        "",
        "zones:",
        *entries(thesis_zones),
        "",
        "muscles:",
        *entries(muscles),
    ]
    return "\n".join(lines) + "\n", [d["name"] for d in thesis_zones + muscles]


def write_rig(rig: Rig, scene_path: Path, landmarks_path: Path | None = None) -> list[Path]:
    """Write the landmarks (unless given), the FACS library and the scene; returns the files written."""
    written = []
    stem = scene_path.with_suffix("")
    facs_path = Path(f"{stem}_facs.yaml")
    if landmarks_path is None:
        landmarks_path = Path(f"{stem}_landmarks.yaml")
        text = landmarks_yaml(rig.landmarks, rig.obj.name, rig.units or "its units")
        atomic_write_bytes(landmarks_path, text.encode("utf-8"))
        written.append(landmarks_path)
    if rig.mouth is not None:
        written += write_teeth(rig.mouth, mouth_path(scene_path), rig.obj.name)
    scene, deformers = scene_text(rig, scene_path, landmarks_path, facs_path)
    library = facs_library(set(deformers))
    header = (f"# The FACS library for {scene_path.name}: data/facs.yaml as `mimika rig` found it, without what this\n"
              "# head's rig lacks. Edit freely.\n")
    atomic_write_bytes(facs_path, (header + yaml.safe_dump(library, sort_keys=False, width=120)).encode("utf-8"))
    atomic_write_bytes(scene_path, scene.encode("utf-8"))
    if not rig.gains:  # a second pass, with every muscle's reach matched to the reference rig's
        from game.rig.calibrate import gains

        rig.gains = gains(scene_path, rig.scale)
        if rig.gains:
            scene, _ = scene_text(rig, scene_path, landmarks_path, facs_path)
            atomic_write_bytes(scene_path, scene.encode("utf-8"))
    return [*written, facs_path, scene_path]
