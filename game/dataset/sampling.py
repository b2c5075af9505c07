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
from engine.scene.spec import SceneSpec

DEFAULT_CONFIG = Path(__file__).resolve().parents[2] / "data" / "dataset.yaml"

TOP = {
    "units": Field("mapping", "term (AU, AU with R/L, muscle) -> [low, high] intensity when it fires"),
    "active": Field("range", "how many units fire per image", default=(1.0, 4.0)),
    "one_sided": Field("float", "chance a unit with R/L halves fires on one side", default=0.0,
                       extra={"min": 0.0, "max": 1.0}),
    "exclusions": Field("list", "groups of units that never fire together", default=None),
    "expressions": Field("mapping", "{probability, intensity}: start some images from a named expression"),
    "view": Field("mapping", "{yaw, pitch, distance} ranges"),
    "lighting": Field("mapping", "{exposure, white_balance, background}"),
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
}
LIGHTING = {
    "exposure": Field("range", "gain on the rendered colours (default: 1)"),
    "white_balance": Field("float", "± per-channel gain", default=0.0, extra={"min": 0.0, "max": 0.5}),
    "background": Field("range", "grey level of the backdrop (default: the editor's)"),
}
FIXED = {"yaw": 0.0, "pitch": 0.0, "distance": 1.0, "exposure": 1.0, "background": 0.16}  # when a range is absent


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
    source: str  # the config file, or a note on how it was derived
    text: str = field(default="", repr=False)  # the file's text: part of the dataset's identity on resume


@dataclass
class Sample:
    index: int
    terms: dict[str, float]  # AU / expression terms with intensities (the label)
    expression: str | None
    contractions: dict[str, float]  # deformer -> contraction (resolved, clamped by the renderer)
    view: dict[str, float]
    light: dict[str, Any]

    def label(self, image: str) -> dict[str, Any]:
        return {"image": image, "index": self.index, "expression": self.expression,
                "au": {k: round(v, 4) for k, v in self.terms.items()},
                "contractions": {k: round(v, 4) for k, v in self.contractions.items()},
                "view": {k: round(v, 3) for k, v in self.view.items()},
                "light": {k: (round(v, 4) if isinstance(v, float) else [round(x, 4) for x in v])
                          for k, v in self.light.items()}}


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
    return DatasetConfig(
        units=units, active=(int(low), int(high)), one_sided=top["one_sided"], exclusions=exclusions,
        expression_probability=ex["probability"] if facs.expressions else 0.0,
        expression_intensity=ex["intensity"], view={k: view[k] for k in VIEW},
        lighting={k: light[k] for k in LIGHTING}, source=source, text=text,
    )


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


def sample(config: DatasetConfig, facs: Facs, seed: int, index: int) -> Sample:
    """Face, view and light of image ``index``: a pure function of (config, seed, index)."""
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
    return Sample(index, terms, expression, contractions, view, light)
