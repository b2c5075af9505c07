"""Identities of a dataset: random heads from the generator's parameter ranges, with their own skin tone, eye
colour and skin mottling, each generated once into a cache and rigged by its own landmarks (data/default.yaml).

Identity ``k`` of a dataset is a pure function of (seed, k). Its head is cached under a key made of everything
it is made from (parameters, appearance, texture size and the generator's own source), so a second dataset
with the same identities generates nothing, and a changed generator never reuses a stale head. Each head is
written into a temporary folder and renamed into place: a folder that exists is complete.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from game import ROOT

HEAD_SOURCES = ROOT / "game" / "head"
SCENE_TEMPLATE = ROOT / "data" / "default.yaml"
FACS = ROOT / "data" / "facs.yaml"
BASE_SKIN_TONE = (0.86, 0.66, 0.55)  # game.head.texture.SKIN_TONE: the generated textures are tinted from it
BASE_IRIS = (0.36, 0.25, 0.14)  # the generated iris colour (game.head.texture.eye_texture)


@dataclass(frozen=True)
class IdentityConfig:
    spread: float  # share of each parameter's range around its default
    texture_size: int
    skin_tones: tuple[tuple[float, float, float], ...]
    eye_colours: tuple[tuple[float, float, float], ...]
    mottling: tuple[float, float]
    mesh_detail: float  # game.head.Detail's scale
    surface_detail: float  # game.head.Detail's surface, as a share of mesh_detail


def default_cache() -> Path:
    """$MIMIKA_CACHE, else the user's cache folder: never inside the repository's tracked files."""
    env = os.environ.get("MIMIKA_CACHE")
    if env:
        return Path(env)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "mimika"


def draw(config: IdentityConfig, seed: int, k: int) -> dict[str, Any]:
    """Parameters and appearance of generated identity ``k``."""
    from game.head.params import SPECS

    rng = np.random.default_rng([seed, k, 0x1D])  # a stream apart from the images' (seed, index)
    params = {}
    for s in SPECS:
        low = s.default - config.spread * (s.default - s.low)
        high = s.default + config.spread * (s.high - s.default)
        params[s.name] = round(float(rng.uniform(low, high)), 4)
    tones = np.asarray(config.skin_tones)
    t = float(rng.uniform(0, len(tones) - 1))
    i = min(int(t), len(tones) - 2) if len(tones) > 1 else 0
    tone = tones[i] if len(tones) == 1 else tones[i] * (1 - (t - i)) + tones[i + 1] * (t - i)
    eye = np.asarray(config.eye_colours[int(rng.integers(len(config.eye_colours)))])
    eye = eye * rng.uniform(0.85, 1.15)
    return {"id": k, "params": params, "skin_tone": [round(float(x), 4) for x in tone],
            "eye_colour": [round(float(x), 4) for x in np.clip(eye, 0, 1)],
            "mottling": round(float(rng.uniform(*config.mottling)), 4), "texture_seed": int(rng.integers(2**31)),
            "texture_size": config.texture_size, "mesh_detail": config.mesh_detail,
            "surface_detail": config.surface_detail}


def generator_digest() -> str:
    h = hashlib.sha256()
    for path in sorted(HEAD_SOURCES.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes())
    return h.hexdigest()[:12]


def key(identity: dict[str, Any], digest: str) -> str:
    made_of = {k: v for k, v in identity.items() if k != "id"}
    text = json.dumps(made_of, sort_keys=True) + digest
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _tint(img: Image.Image, gain: np.ndarray, mottle: np.ndarray | None = None) -> Image.Image:
    rgb = np.asarray(img.convert("RGB"), dtype=np.float32) / 255.0
    rgb = rgb * gain
    if mottle is not None:
        rgb = rgb * mottle[..., None]
    return Image.fromarray(np.clip(rgb * 255.0 + 0.5, 0, 255).astype(np.uint8), "RGB")


def _recolour_iris(img: Image.Image, eye_radius: float, colour: np.ndarray) -> Image.Image:
    """Scale the iris (the disc eye_texture paints) from the generated brown toward ``colour``."""
    rgb = np.asarray(img.convert("RGB"), dtype=np.float32) / 255.0
    size = rgb.shape[0]
    g = (np.arange(size) + 0.5) / size
    uu, vv = np.meshgrid(g, 1.0 - g)
    r = 2.0 * np.hypot(uu - 0.5, vv - 0.5)
    iris_r = np.arcsin(min(0.6 / eye_radius, 1.0)) / np.pi
    w = np.clip((iris_r - r) / 0.006, 0, 1)[..., None]
    recoloured = rgb * (colour / np.asarray(BASE_IRIS))
    out = rgb * (1 - w) + recoloured * w
    return Image.fromarray(np.clip(out * 255.0 + 0.5, 0, 255).astype(np.uint8), "RGB")


def build(identity: dict[str, Any]):
    """The HeadAsset of an identity: generated, then tinted to its skin tone, iris colour and mottling."""
    import game.head as head
    from game.head.noise import fractal
    from game.head.params import HeadParams

    asset = head.generate(HeadParams(**identity["params"]), skin_size=identity["texture_size"],
                          detail=head.Detail(identity["mesh_detail"],
                                             identity["mesh_detail"] * identity["surface_detail"]))
    gain = np.asarray(identity["skin_tone"]) / np.asarray(BASE_SKIN_TONE)
    size = identity["texture_size"]
    mottle = 1.0 + identity["mottling"] * fractal((size, size), 5, 3, identity["texture_seed"])
    tex = asset.textures
    tex["skin_diffuse.png"] = _tint(tex["skin_diffuse.png"], gain, mottle)
    tex["ear_diffuse.png"] = _tint(tex["ear_diffuse.png"], gain)
    tex["eye_diffuse.png"] = _recolour_iris(tex["eye_diffuse.png"], asset.field.a.eye_radius,
                                            np.asarray(identity["eye_colour"]))
    return asset


def scene_text() -> str:
    """The bundled scene, pointed at a head folder beside it: every identity is rigged as the default head."""
    text = SCENE_TEMPLATE.read_text(encoding="utf-8")
    return text.replace("action_units: facs.yaml", f"action_units: {FACS}").replace(
        "expressions: facs.yaml", f"expressions: {FACS}")


def ensure(identity: dict[str, Any], cache: Path, digest: str) -> Path:
    """The identity's scene file, generating its head first when the cache lacks it."""
    import game.head as head

    folder = cache / "heads" / key(identity, digest)
    if not (folder / "head" / "head.obj").is_file():
        tmp = folder.with_name(f".{folder.name}.{os.getpid()}.tmp")
        shutil.rmtree(tmp, ignore_errors=True)
        head.write(build(identity), tmp / "head")
        (tmp / "identity.json").write_text(json.dumps(identity, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        try:
            os.replace(tmp, folder)
        except OSError:  # another process finished the same head first: theirs is as good
            shutil.rmtree(tmp, ignore_errors=True)
    scene = folder / "scene.yaml"
    text = scene_text()
    if not scene.is_file() or scene.read_text(encoding="utf-8") != text:  # the bundled scene may have changed
        tmp_scene = scene.with_name(f".scene.{os.getpid()}.tmp")
        tmp_scene.write_text(text, encoding="utf-8")
        os.replace(tmp_scene, scene)
    return scene
