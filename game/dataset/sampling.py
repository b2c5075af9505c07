"""Random, anatomically plausible faces: the dataset config (YAML, checked with file:line) and the sampler.

Sample ``i`` of a dataset depends only on (seed, i) — never on worker count, order or an interrupted run — so a
resumed dataset is the same dataset, and labels of images rendered earlier can be rebuilt without rendering.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from engine.core.errors import SceneError, did_you_mean
from engine.core.schema import Ctx, Field, check_mapping
from engine.core.yamlio import LineDict, LineList, load_yaml
from engine.face.facs import SIDES, Facs
from engine.geometry.shapes import KINDS
from engine.scene.spec import SceneSpec
from game.dataset.classes import Rule, class_names, parse_rules
from game.dataset.identity import IdentityConfig
from game.dataset.lights import LIGHT_STREAM, draw_lights, light_config

MAX_CLASSES = 255

DEFAULT_CONFIG = Path(__file__).resolve().parents[2] / "data" / "dataset.yaml"

TOP = {
    "units": Field("mapping", "term (AU, AU with R/L, muscle) -> [low, high] intensity when it fires"),
    "active": Field("range", "how many units fire per image", default=(1.0, 4.0)),
    "one_sided": Field("float", "chance a unit with R/L halves fires on one side", default=0.0,
                       extra={"min": 0.0, "max": 1.0}),
    "exclusions": Field("list", "groups of units that never fire together", default=None),
    "expressions": Field("mapping", "{probability, intensity}: start some images from a named expression"),
    "view": Field("mapping", "{yaw, pitch, distance} ranges"),
    "lighting": Field("mapping", "{exposure, white_balance, colour_temperature, background}"),
    "backdrop": Field("mapping", "{gradient, images}: chances of a gradient or a photo behind the head"),
    "identities": Field("mapping", "how --identities draws heads: {spread, texture_size, skin_tones, "
                        "eye_colours, mottling}"),
    "classes": Field("list", "segmentation classes: rules in order, later ones override (docs/datasets.md)"),
    "occluders": Field("mapping", "{probability, count, shapes, size, aspect, gap, striped}: flat shapes in front "
                       "of the face (default: none)"),
    "lights": Field("mapping", "{count, ambient, key, fill, rim}: lights drawn about the face, each with its "
                    "intensity and colour temperature (default: the editor's fixed rig)"),
}
EXPRESSIONS = {
    "probability": Field("float", "chance an image starts from an expression", default=0.0,
                         extra={"min": 0.0, "max": 1.0}),
    "intensity": Field("range", "intensity of that expression", default=(0.5, 1.0)),
}
VIEW = {
    "yaw": Field("range", "degrees added to the scene camera's yaw (default: none)"),
    "pitch": Field("range", "degrees added to its pitch (default: none)"),
    "distance": Field("range", "factor on its distance (default: 1)"),
    "roll": Field("range", "degrees the camera turns about its viewing axis (default: none)"),
}
LIGHTING = {
    "exposure": Field("range", "gain on the rendered colours (default: 1)"),
    "white_balance": Field("float", "± per-channel gain", default=0.0, extra={"min": 0.0, "max": 0.5}),
    "colour_temperature": Field("range", "kelvin of the light, as a camera balanced for 6500 K sees it "
                                "(default: 6500)"),
    "background": Field("range", "grey level of the backdrop (default: the editor's)"),
}
BACKDROP = {
    "gradient": Field("float", "chance of a vertical gradient between two backdrop colours", default=0.0,
                      extra={"min": 0.0, "max": 1.0}),
    "images": Field("float", "chance of a crop of a photo from --backgrounds (when given)", default=0.0,
                    extra={"min": 0.0, "max": 1.0}),
    "tint": Field("float", "± per-channel colour of a flat or gradient backdrop", default=0.0,
                  extra={"min": 0.0, "max": 0.5}),
}
IDENTITIES = {
    "spread": Field("float", "share of each head parameter's range around its default", default=0.8,
                    extra={"min": 0.0, "max": 1.0}),
    "texture_size": Field("int", "skin texture side in texels", default=512, extra={"min": 64, "max": 4096}),
    "mesh_detail": Field("float", "mesh density of the generated heads (1: the bundled head's)", default=0.5,
                         extra={"min": 0.25, "max": 1.0}),
    "surface_detail": Field("float", "density of their skin between the lips', eyes' and neck's rings, as a "
                            "share of mesh_detail", default=0.5, extra={"min": 0.25, "max": 1.0}),
    "skin_tones": Field("list", "RGB base skin tones in order; an identity mixes two neighbours", required=True),
    "eye_colours": Field("list", "RGB iris colours; an identity picks one", required=True),
    "mottling": Field("range", "strength of the identity's blotchy skin-tone variation", default=(0.0, 0.0)),
}
OCCLUDERS = {
    "probability": Field("float", "chance an image has occluders", default=0.0, extra={"min": 0.0, "max": 1.0}),
    "count": Field("range", "how many an image with occluders has (whole numbers)", default=(1.0, 1.0)),
    "shapes": Field("str_list", f"which shapes may be drawn: {', '.join(KINDS)}", default=list(KINDS),
                    extra={"choices": KINDS}),
    "size": Field("range", "half length in cm", default=(2.0, 4.5)),
    "aspect": Field("range", "width / length, at most 1", default=(0.35, 1.0)),
    "gap": Field("range", "cm in front of the face point it covers (toward the camera)", default=(1.0, 5.0)),
    "striped": Field("float", "chance of stripes in two colours instead of one flat colour", default=0.5,
                     extra={"min": 0.0, "max": 1.0}),
}
OCCLUDER_CLASS = "occluder"
FIXED = {"yaw": 0.0, "pitch": 0.0, "distance": 1.0, "roll": 0.0, "exposure": 1.0, "background": 0.16,
         "colour_temperature": 6500.0}  # when a range is absent


@dataclass
class DatasetConfig:
    units: dict[str, tuple[float, float]]
    active: tuple[int, int]
    one_sided: float
    exclusions: list[set[str]]
    expression_probability: float
    expression_intensity: tuple[float, float]
    view: dict[str, tuple[float, float]]
    lighting: dict[str, Any]
    backdrop: dict[str, float]
    identities: IdentityConfig
    classes: list[Rule]
    source: str  # the config file, or a note on how it was derived
    text: str = field(default="", repr=False)  # the file's text: part of the dataset's identity on resume
    occluders: dict[str, Any] = field(default_factory=lambda: {"probability": 0.0})
    lights: dict[str, Any] | None = None  # game.dataset.lights.light_config; None: the editor's rig

    def class_names(self) -> list[str]:
        """The mask's classes by id (0: background): the rules', then the occluders' when there are any."""
        names = class_names(self.classes)
        return [*names, OCCLUDER_CLASS] if self.occluders["probability"] > 0 else names


@dataclass
class Sample:
    index: int
    terms: dict[str, float]  # AU / expression terms with intensities (the label)
    expression: str | None
    contractions: dict[str, float]  # deformer -> contraction (resolved, clamped by the renderer)
    view: dict[str, float]
    light: dict[str, Any]
    backdrop: dict[str, Any]
    occluders: list[dict[str, Any]] | None = None  # None: the config has none; [] this image has none
    lights: dict[str, Any] | None = None  # None: the editor's rig (game.dataset.lights.draw_lights)

    def label(self, image: str) -> dict[str, Any]:
        extra = {} if self.occluders is None else {"occluders": self.occluders}
        if self.lights is not None:  # the worker adds each light's direction in camera space
            extra["lights"] = self.lights
        return {**extra, "image": image, "index": self.index, "expression": self.expression,
                "au": {k: round(v, 4) for k, v in self.terms.items()},
                "contractions": {k: round(v, 4) for k, v in self.contractions.items()},
                "view": {k: round(v, 3) for k, v in self.view.items()},
                "light": {k: (round(v, 4) if isinstance(v, float) else [round(x, 4) for x in v])
                          for k, v in self.light.items()},
                "backdrop": {k: (v if isinstance(v, str | int) else [round(x, 4) for x in v])
                             for k, v in self.backdrop.items()}}


def load_config(path: Path | None, spec: SceneSpec) -> DatasetConfig:
    """Read a dataset config; with the bundled one and a scene without action units, use its deformers."""
    file = path or DEFAULT_CONFIG
    doc = load_yaml(file)
    ctx = Ctx(str(file))
    if doc is None:
        raise SceneError("the dataset config is empty", file, 1)
    top = check_mapping(ctx, doc, TOP, "the dataset config")
    facs = spec.facs
    text = Path(file).read_text(encoding="utf-8")
    if path is None and not facs.action_units:
        units = {d.name: d.range for d in spec.deformers}
        source, exclusions = f"{spec.path.name}'s zones and muscles (it defines no action units)", []
    else:
        if top["units"] is None or not top["units"]:
            raise ctx.fail("'units' needs at least one action unit, e.g. {AU12: [0.2, 1.0]}", doc.line)
        known = facs.au_terms() + list(facs.deformers)
        units = {}
        for term in top["units"]:
            line = top["units"].line_of(term)
            if term not in known:
                raise ctx.fail(f"'{term}' is no action unit or muscle of {spec.path.name}{did_you_mean(term, known)}",
                               line)
            units[term] = check_mapping(ctx, _wrap(top["units"], term), {term: Field("range", "intensity")},
                                        "units")[term]
        exclusions = []
        for i, group in enumerate(top["exclusions"] or []):
            line = doc["exclusions"].line_of(i)
            if not isinstance(group, LineList) or len(group) < 2 or not all(isinstance(g, str) for g in group):
                raise ctx.fail("each exclusion must be a list of two or more unit names, e.g. [AU12, AU15]", line)
            for name in group:
                if name not in units:
                    raise ctx.fail(f"exclusion names '{name}', which is not in 'units'{did_you_mean(name, units)}",
                                   line)
            exclusions.append(set(group))
        source = str(file)
    low, high = top["active"]
    if low < 0 or int(low) != low or int(high) != high:
        raise ctx.fail(f"'active' must be two whole numbers ≥ 0, got [{low:g}, {high:g}]", doc.line_of("active"))
    ex = check_mapping(ctx, top["expressions"] or _empty(doc), EXPRESSIONS, "'expressions'")
    view = check_mapping(ctx, top["view"] or _empty(doc), VIEW, "'view'")
    light = check_mapping(ctx, top["lighting"] or _empty(doc), LIGHTING, "'lighting'")
    backdrop = check_mapping(ctx, top["backdrop"] or _empty(doc), BACKDROP, "'backdrop'")
    # a config without these sections takes the bundled ones: most configs only change what is sampled
    ident_node, ident_ctx = _section(top, "identities", ctx)
    ident = check_mapping(ident_ctx, ident_node, IDENTITIES, "'identities'")
    colours = {k: _colours(ident_ctx, ident[k], k, ident["__lines__"][k]) for k in ("skin_tones", "eye_colours")}
    classes_node, classes_ctx = _section(top, "classes", ctx)
    classes = parse_rules(classes_ctx, classes_node, getattr(classes_node, "line", 1))
    occluders = _occluder_config(ctx, top["occluders"])
    lights = light_config(ctx, top["lights"])
    names = class_names(classes)
    if occluders["probability"] > 0 and OCCLUDER_CLASS in names:
        raise ctx.fail(f"the class name '{OCCLUDER_CLASS}' is the occluders'; give the rule another name",
                       doc.line_of("classes"))
    if len(names) + (occluders["probability"] > 0) > MAX_CLASSES + 1:
        raise ctx.fail(f"at most {MAX_CLASSES} classes", doc.line_of("classes"))
    return DatasetConfig(
        units=units, active=(int(low), int(high)), one_sided=top["one_sided"], exclusions=exclusions,
        expression_probability=ex["probability"] if facs.expressions else 0.0,
        expression_intensity=ex["intensity"], view={k: view[k] for k in VIEW},
        lighting={k: light[k] for k in LIGHTING}, backdrop={k: backdrop[k] for k in BACKDROP},
        identities=IdentityConfig(float(ident["spread"]), int(ident["texture_size"]), colours["skin_tones"],
                                  colours["eye_colours"], ident["mottling"], float(ident["mesh_detail"]),
                                  float(ident["surface_detail"])),
        classes=classes, source=source, text=text, occluders=occluders, lights=lights,
    )


def _occluder_config(ctx: Ctx, node: LineDict | None) -> dict[str, Any]:
    if node is None:
        return {"probability": 0.0}
    occ = check_mapping(ctx, node, OCCLUDERS, "'occluders'")

    def line(key: str) -> int:
        return occ["__lines__"].get(key, occ["__line__"])

    low, high = occ["count"]
    if low < 1 or int(low) != low or int(high) != high:
        raise ctx.fail(f"'count' must be two whole numbers ≥ 1, got [{low:g}, {high:g}]", line("count"))
    if not occ["shapes"]:
        raise ctx.fail(f"'shapes' needs at least one of {', '.join(KINDS)}", line("shapes"))
    for key in ("size", "gap"):
        if occ[key][0] <= 0:
            raise ctx.fail(f"'{key}' must be above 0 cm, got [{occ[key][0]:g}, {occ[key][1]:g}]", line(key))
    if not 0 < occ["aspect"][0] < occ["aspect"][1] <= 1:
        raise ctx.fail(f"'aspect' must lie in (0, 1], got [{occ['aspect'][0]:g}, {occ['aspect'][1]:g}]",
                       line("aspect"))
    return {k: occ[k] for k in OCCLUDERS} | {"count": (int(low), int(high))}


def _section(top: dict[str, Any], key: str, ctx: Ctx) -> tuple[Any, Ctx]:
    if top[key] is not None:
        return top[key], ctx
    default = load_yaml(DEFAULT_CONFIG)
    return default[key], Ctx(str(DEFAULT_CONFIG))


def _colours(ctx: Ctx, node: LineList, key: str, line: int) -> tuple[tuple[float, float, float], ...]:
    ok = isinstance(node, list) and len(node) > 0 and all(
        isinstance(c, list) and len(c) == 3
        and all(isinstance(x, int | float) and not isinstance(x, bool) and 0 <= x <= 1 for x in c) for c in node)
    if not ok:
        raise ctx.fail(f"'{key}' must be a list of [r, g, b] colours with values in 0..1", line)
    return tuple((float(c[0]), float(c[1]), float(c[2])) for c in node)


def _wrap(node: LineDict, key: str) -> LineDict:
    out = LineDict({key: node[key]})
    out.line, out.key_lines = node.line_of(key), {key: node.line_of(key)}
    return out


def _empty(doc: LineDict) -> LineDict:
    out = LineDict()
    out.line, out.key_lines = doc.line, {}
    return out


def _uniform(rng: np.random.Generator, bounds: tuple[float, float] | None, key: str = "") -> float:
    # Drawn even for a fixed value, so adding a range later does not shift every other draw.
    value = float(rng.uniform(*(bounds or (0.0, 1.0))))
    return value if bounds is not None else FIXED[key]


def sample(config: DatasetConfig, facs: Facs, seed: int, index: int, images: int = 0) -> Sample:
    """Face, view, light and backdrop of image ``index``: a pure function of (config, seed, index, and the
    number of background photos)."""
    rng = np.random.default_rng([seed, index])
    terms: dict[str, float] = {}
    expression = None
    budget = int(rng.integers(config.active[0], config.active[1] + 1))
    if facs.expressions and rng.random() < config.expression_probability:
        expression = str(rng.choice(sorted(facs.expressions)))
        terms[f"expression {expression}"] = _uniform(rng, config.expression_intensity)
        budget = min(budget, 1)
    names = list(config.units)
    chosen: list[str] = []
    for name in rng.permutation(names):
        if len(chosen) >= budget:
            break
        if any(name in group and any(c in group for c in chosen) for group in config.exclusions):
            continue
        chosen.append(str(name))
    for name in chosen:
        term = name
        au = facs.action_units.get(name)
        if au is not None and au.sides and rng.random() < config.one_sided:
            term = name + str(rng.choice(SIDES))
        terms[term] = _uniform(rng, config.units[name])
    contractions = facs.resolve(terms)  # deformer names resolve to themselves (scenes without AUs)
    view = {k: _uniform(rng, v, k) for k, v in config.view.items()}
    lighting = config.lighting
    wb = lighting["white_balance"]
    light = {"exposure": _uniform(rng, lighting["exposure"], "exposure"),
             "white_balance": [float(g) for g in 1.0 + wb * rng.uniform(-1.0, 1.0, 3)],
             "background": _uniform(rng, lighting["background"], "background")}
    # Draws added later come after the earlier ones, so the faces, views and lights above stay as they were.
    view["roll"] = _uniform(rng, config.view["roll"], "roll")
    light["colour_temperature"] = _uniform(rng, lighting["colour_temperature"], "colour_temperature")
    scene = _backdrop(config, rng, light, images)
    occluders = _occluders(config.occluders, rng) if config.occluders["probability"] > 0 else None
    # the lights' own stream: turning them on changes no other draw, and no other section changes them
    lights = (draw_lights(config.lights, np.random.default_rng([seed, index, LIGHT_STREAM]))
              if config.lights is not None else None)
    return Sample(index, terms, expression, contractions, view, light, scene, occluders, lights)


def _occluders(occ: dict[str, Any], rng: np.random.Generator) -> list[dict[str, Any]]:
    """The image's occluders (drawn after everything else, so they never change the other draws): each over one
    of the 68 points (its index), shifted in the image plane by up to half its length, ``gap`` cm nearer the
    camera, turned by ``angle`` degrees in the image plane; flat or striped."""
    if rng.random() >= occ["probability"]:
        return []
    out = []
    for _ in range(int(rng.integers(occ["count"][0], occ["count"][1] + 1))):
        shape = str(occ["shapes"][int(rng.integers(len(occ["shapes"])))])
        point, offset = int(rng.integers(68)), rng.uniform(-0.5, 0.5, 2)
        size, aspect, gap = (_uniform(rng, occ[k]) for k in ("size", "aspect", "gap"))
        angle, stripe_angle, period = rng.uniform(0.0, 180.0), rng.uniform(0.0, 180.0), rng.uniform(0.3, 1.2)
        colour, second, striped = rng.random(3), rng.random(3), bool(rng.random() < occ["striped"])
        out.append({"shape": shape, "point": point, "offset": [round(float(v), 4) for v in offset],
                    "size": round(size, 4), "aspect": round(aspect, 4), "gap": round(gap, 4),
                    "angle": round(float(angle), 3), "colour": [round(float(v), 4) for v in colour],
                    "stripes": ({"colour": [round(float(v), 4) for v in second], "period": round(float(period), 4),
                                 "angle": round(float(stripe_angle), 3)} if striped else None)})
    return out


def _backdrop(config: DatasetConfig, rng: np.random.Generator, light: dict[str, Any],
              images: int) -> dict[str, Any]:
    """What is behind the head: flat (the grey level, tinted), a gradient of two such colours, or a photo
    (its index in the sorted --backgrounds folder and a crop: x, y, size as shares of the photo)."""
    bd = config.backdrop
    kind_draw, tint = float(rng.random()), rng.uniform(-1.0, 1.0, 6)
    second = _uniform(rng, config.lighting["background"], "background")
    crop = rng.random(4)
    grey = light["background"]
    top = [float(np.clip(grey * (1.0 + bd["tint"] * t), 0.0, 1.0)) for t in tint[:3]]
    if images and kind_draw < bd["images"]:
        return {"kind": "image", "image": int(crop[0] * images) % images,
                "crop": [float(crop[1]), float(crop[2]), 0.5 + 0.5 * float(crop[3])]}
    if kind_draw < bd["images"] * (images > 0) + bd["gradient"]:
        bottom = [float(np.clip(second * (1.0 + bd["tint"] * t), 0.0, 1.0)) for t in tint[3:]]
        return {"kind": "gradient", "top": top, "bottom": bottom}
    return {"kind": "flat", "colour": top}
