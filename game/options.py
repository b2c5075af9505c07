"""What the subcommands share: option parsers with ``--option: message`` errors, and the common flags.

One assignment syntax for every option that names something with a number: ``NAME=VALUE`` (``--set``), where
options with a natural default (``--expression``, ``--au``: intensity 1) also take a bare ``NAME``.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from engine.core.errors import UsageError, did_you_mean
from engine.ecs.components import RenderSettings
from engine.geometry.camera import OrbitCamera
from engine.scene.build import Scene, load_scene

MAX_SIZE = 8192
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")


def parse_size(text: str, option: str = "--size") -> tuple[int, int]:
    parts = text.lower().split("x")
    try:
        width, height = (int(p) for p in parts)
    except ValueError:
        raise UsageError(f"expected WIDTHxHEIGHT such as 800x600, got '{text}'", option) from None
    if not (16 <= width <= MAX_SIZE and 16 <= height <= MAX_SIZE):
        raise UsageError(f"width and height must be between 16 and {MAX_SIZE} pixels, got '{text}'", option)
    return width, height


def parse_number(text: str, option: str, low: float = -math.inf, high: float = math.inf) -> float:
    try:
        value = float(text)
    except ValueError:
        raise UsageError(f"expected a number, got '{text}'", option) from None
    if not math.isfinite(value):  # NaN would pass every range clamp unnoticed
        raise UsageError(f"expected a finite number, got '{text}'", option)
    if not low <= value <= high:
        raise UsageError(f"must be between {low:g} and {high:g}, got {value:g}", option)
    return value


def parse_assignment(text: str, option: str, default: float | None = None) -> tuple[str, float]:
    """``NAME=VALUE``; a bare ``NAME`` means ``default`` where the option has one."""
    name, sep, value = text.partition("=")
    name = name.strip()
    if not name or (not sep and default is None):
        form = "NAME=VALUE" if default is None else f"NAME or NAME=VALUE (VALUE {default:g} when omitted)"
        raise UsageError(f"expected {form}, got '{text}'", option)
    if not sep:
        return name, float(default)  # type: ignore[arg-type]
    return name, parse_number(value, f"{option} {name}")


def check_output(path: Path, option: str = "--out", suffixes: tuple[str, ...] = IMAGE_SUFFIXES) -> None:
    if path.suffix.lower() not in suffixes:
        raise UsageError(f"the file name must end in {', '.join(suffixes)}, got '{path}'", option)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise UsageError(f"folder '{folder}' does not exist", option)
    if not os.access(folder, os.W_OK):
        raise UsageError(f"folder '{folder}' is not writable", option)


def check_pattern(pattern: str, option: str = "--out") -> Path:
    """``frames/frame_%04d.png``: a printf-style frame number and an image suffix; the folder is created."""
    try:
        first = pattern % 0
    except (TypeError, ValueError):
        raise UsageError(f"with --animate, --out needs one frame-number field such as %04d, got '{pattern}'",
                         option) from None
    if first == pattern % 1:
        raise UsageError(f"with --animate, --out needs a frame-number field such as %04d, got '{pattern}'", option)
    path = Path(first)
    if path.suffix.lower() not in IMAGE_SUFFIXES:
        raise UsageError(f"the file name must end in .png or .jpg, got '{pattern}'", option)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"cannot create folder '{path.parent}': {exc.strerror}", option) from None
    return path


def load_scene_reporting(path: str, reserved_keys: dict[str, str] | None = None) -> Scene:
    """Load a scene and print its warnings (unreadable textures, OBJ oddities) on stderr."""
    scene = load_scene(path, reserved_keys)
    for warning in scene.warnings:
        print(f"mimika: warning: {warning}", file=sys.stderr)
    return scene


def common_parents() -> tuple[argparse.ArgumentParser, argparse.ArgumentParser]:
    """The flags every command takes (``--debug``) and those of commands that run plugins."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--debug", action="store_true", help="show tracebacks for errors")
    plugins = argparse.ArgumentParser(add_help=False)
    plugins.add_argument("--trust", action="store_true",
                         help="run the plugin systems the scene names (scene files cannot run code otherwise)")
    plugins.add_argument("--no-plugins", action="store_true", help="do not load installed plugin systems")
    return common, plugins


def add_view_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--yaw", help="camera yaw in degrees (positive: toward the head's left side)")
    parser.add_argument("--pitch", help="camera pitch in degrees (positive: from above)")
    parser.add_argument("--target", metavar="LANDMARK|X,Y,Z",
                        help="point the camera looks at: a landmark of the scene or mesh coordinates")
    parser.add_argument("--distance", help="camera distance from the target, in head sizes (the scene's default "
                                           "is its camera.distance)")
    parser.add_argument("--no-wrinkles", action="store_true",
                        help="shade no skin lines where the skin is compressed (the scene's 'wrinkles')")
    parser.add_argument("--no-shadows", action="store_true", help="the key light casts no shadows")
    parser.add_argument("--no-occlusion", action="store_true",
                        help="no ambient occlusion (cavities such as an open mouth lit like the cheek)")


@dataclass
class View:
    yaw: float | None = None
    pitch: float | None = None
    target: np.ndarray | None = None
    distance: float | None = None
    shadows: bool = True
    occlusion: bool = True

    def apply(self, camera: OrbitCamera, settings: RenderSettings) -> None:
        """Set the orbit camera, and make it the view Home returns to; whether the key casts shadows and the
        cavities are occluded."""
        settings.shadows = self.shadows
        settings.occlusion = self.occlusion
        for key in ("yaw", "pitch", "distance"):
            if getattr(self, key) is not None:
                setattr(camera, key, getattr(self, key))
                camera.home[key] = getattr(self, key)
        if self.target is not None:
            camera.target = self.target.copy()
            camera.home["target"] = self.target.copy()


def parse_view(args: argparse.Namespace, scene: Scene) -> View:
    """The view options, checked against the scene (a landmark target must exist); --no-wrinkles turns the
    scene's skin lines off (before its renderer is made)."""
    if getattr(args, "no_wrinkles", False):
        scene.spec.wrinkles = replace(scene.spec.wrinkles, enabled=False)
    view = View(
        yaw=parse_number(args.yaw, "--yaw", -3600, 3600) if args.yaw is not None else None,
        pitch=parse_number(args.pitch, "--pitch", -89, 89) if args.pitch is not None else None,
        distance=parse_number(args.distance, "--distance", 0.05, 20) if args.distance is not None else None,
        shadows=not getattr(args, "no_shadows", False),
        occlusion=not getattr(args, "no_occlusion", False),
    )
    if args.target is not None:
        text = args.target.strip()
        marks = scene.spec.landmarks
        if "," in text:
            parts = text.split(",")
            if len(parts) != 3:
                raise UsageError(f"expected a landmark name or X,Y,Z, got '{args.target}'", "--target")
            view.target = np.array([parse_number(p, "--target") for p in parts])
        elif isinstance(marks.get(text), tuple):
            view.target = np.asarray(marks[text], dtype=np.float64)
        else:
            points = [k for k, v in marks.items() if isinstance(v, tuple)]
            known = ", ".join(points[:12]) + (" …" if len(points) > 12 else "") if points else \
                "none (the scene has no landmarks file)"
            raise UsageError(f"'{text}' is no landmark of the scene{did_you_mean(text, points)}; landmarks: {known}",
                             "--target")
    return view
