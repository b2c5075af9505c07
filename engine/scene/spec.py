"""Scene files: YAML (safe, line-marked) → a validated ``SceneSpec``; ``engine.scene.build`` loads the mesh and
builds the deformers. Every check reports ``file:line: message``. Unknown keys are errors. See docs/scene-format.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from engine.core import keys as keynames
from engine.core.errors import SceneError, did_you_mean
from engine.core.schema import Ctx, Field, FileRef, check_mapping
from engine.core.yamlio import LineDict, LineList, load_yaml
from engine.deform.registry import LOAD_ERRORS, SECTIONS, ZONES, DeformerType, Section, load_kinds, types_of
from engine.deform.strain import Wrinkles
from engine.face.facs import Facs
from engine.face.library import load_facs
from engine.geometry.mesh import AXES

# Built-in kinds: every module of these packages registers one (installed packages add theirs by entry point).
KIND_PACKAGES = ("engine.deform.kinds", "engine.face.kinds")

AXIS_NAMES = tuple(AXES)
UNIT_METRES = {"mm": 0.001, "cm": 0.01, "dm": 0.1, "m": 1.0, "in": 0.0254, "ft": 0.3048}

TOP_FIELDS = {
    "mesh": Field("mapping", "the OBJ file and how to read it", required=True),
    "landmarks": Field("str", "YAML file of named points (relative to the scene), used by corners and muscles"),
    "camera": Field("mapping", "initial view"),
    **{s.name: Field("list", s.doc, default=None) for s in SECTIONS},
    "systems": Field("str_list", "plugin systems 'module:Class' to load (run only when trusted)", default=None),
    "action_units": Field("sources", "FACS action units: a YAML file, an inline mapping, or a list of those"),
    "expressions": Field("sources", "expressions composed of action units: a file, a mapping, or a list"),
    "wrinkles": Field("mapping", "skin lines shaded where deformers compress the skin: {enabled, strength, "
                      "wavelength, threshold, cavity}"),
}

WRINKLE_DEFAULTS = Wrinkles()
WRINKLE_FIELDS = {
    "enabled": Field("bool", "shade skin lines at all (off: the plain shaders)", default=WRINKLE_DEFAULTS.enabled),
    "strength": Field("float", "how steep the lines' sides are at full effect (a normal tilt; 0: none)",
                      default=WRINKLE_DEFAULTS.strength, extra={"min": 0.0, "max": 4.0}),
    "wavelength": Field("float", "spacing of the lines, as a fraction of the drawn mesh's bounding-box diagonal",
                        default=WRINKLE_DEFAULTS.wavelength, extra={"positive": True, "max": 0.2}),
    "threshold": Field("float", "compression (the most compressive principal strain) below which skin stays "
                       "smooth", default=WRINKLE_DEFAULTS.threshold, extra={"min": 0.0}),
    "cavity": Field("float", "how much the bottom of a line darkens at full effect, 0-1",
                    default=WRINKLE_DEFAULTS.cavity, extra={"min": 0.0, "max": 1.0}),
}

MESH_FIELDS = {
    "obj": Field("str", "path of the OBJ file, relative to the scene file", required=True),
    "extra": Field("str_list", "more OBJ files, relative to the scene, whose objects join the mesh (teeth, a "
                   "mouth interior, hair): drawn, selected and named as the first file's"),
    "up": Field("str", "axis pointing up in the OBJ", default="+y", extra={"choices": AXIS_NAMES}),
    "front": Field("str", "axis the face looks along", default="+z", extra={"choices": AXIS_NAMES}),
    "units": Field("str", "length unit of the OBJ: glTF export scales the head to metres by it (omitted: 1 unit "
                   "is written as 1 m)", extra={"choices": tuple(UNIT_METRES)}),
    "draw": Field("str_list", "objects to draw (default: every object no zone uses as corners)"),
    "select": Field("str_list", "objects zones select vertices from (default: the drawn objects)"),
    "follow": Field("str_list", "objects whose vertices lying on a selectable object's move with it, as if welded "
                    "(a mouth sack hung from the lips' inner margin); their other vertices move on their own"),
    "double_sided": Field("bool", "draw back faces too (for open or inconsistently wound meshes); off culls "
                          "them, which halves the shading work", default=False),
    "materials": Field("mapping", "per-material overrides of the MTL file: {NAME: {diffuse, opacity, "
                       "diffuse_map, occlusion, double_sided}}"),
}

MATERIAL_FIELDS = {
    "diffuse": Field("vec3", "base colour (MTL Kd), each 0-1"),
    "opacity": Field("float", "1 opaque, below 1 blended (MTL d)", extra={"min": 0.0, "max": 1.0}),
    "diffuse_map": Field("path", "texture (MTL map_Kd), relative to the scene; its alpha is blended",
                         extra={"suffixes": (".png", ".jpg", ".jpeg")}),
    "occlusion": Field("float", "ambient occlusion of the surface, 0 (sees the whole sky) to 1, instead of the "
                       "one baked on the skin: for parts that move inside the face (teeth, tongue, a mouth sack)",
                       extra={"min": 0.0, "max": 1.0}),
    "double_sided": Field("bool", "draw its faces from both sides, as mesh.double_sided draws every one: a thin "
                          "shell seen from behind when the face moves (a mouth sack's walls at stretched corners)"),
}

MESH_DEFAULTS = {key: f.default for key, f in MESH_FIELDS.items()}

CAMERA_FIELDS = {
    "yaw": Field("float", "degrees, turns the head to its left when positive", default=0.0),
    "pitch": Field("float", "degrees, looks from above when positive", default=0.0, extra={"min": -89, "max": 89}),
    "distance": Field("float", "from the target, in head sizes", default=1.6, extra={"positive": True}),
    "fov": Field("float", "vertical field of view in degrees", default=30.0, extra={"min": 5, "max": 120}),
    "target": Field("point", "point looked at (default: centre of the drawn mesh)"),
}

COMMON_FIELDS = {
    "name": Field("str", "unique name, used by --set, the HUD and action units", required=True),
    "range": Field("range", "lowest and highest contraction"),
    "keys": Field("mapping", "{increase: KEY, decrease: KEY}"),
    "rate": Field("float", "contraction change per second while a key is held", default=1.0,
                  extra={"positive": True}),
    "value": Field("float", "initial contraction", default=0.0),
    "wrinkles": Field("float", "how much of the skin compression this deformer causes draws skin lines (0: none; "
                      "for tissue that bulges rather than folds, such as a cheek pushed up; default 1 for muscles, "
                      "0 for zones, whose hard-edged selections compress only where they end)", extra={"min": 0.0}),
    "spread": Field("float", "how far the skin carries the pull beyond the deformer's own edge, in scene units "
                    "(a blur along the surface; 0: none)", default=0.0, extra={"min": 0.0}),
}

KEY_FIELDS = {
    "increase": Field("str", "key that raises the contraction"),
    "decrease": Field("str", "key that lowers the contraction"),
}


@dataclass
class DeformerSpec:
    name: str
    kind: DeformerType
    params: dict[str, Any]
    range: tuple[float, float]
    increase: str | None
    decrease: str | None
    rate: float
    value: float
    line: int
    spread: float = 0.0
    wrinkles: float = 1.0  # scale of its skin strain in the line shading (engine.deform.strain)

    @property
    def type(self) -> str:
        """The kind's name, as written after ``shape:`` or ``type:``."""
        return self.kind.name


@dataclass
class CameraSpec:
    yaw: float = 0.0
    pitch: float = 0.0
    distance: float = 1.6
    fov: float = 30.0
    target: Any = None


@dataclass
class SceneSpec:
    path: Path
    obj_path: Path
    up: str
    front: str
    units: str | None  # None: not given
    draw: list[str] | None
    select: list[str] | None
    double_sided: bool
    lines: dict[str, int]
    landmarks: dict[str, Any]
    camera: CameraSpec
    deformers: list[DeformerSpec]
    systems: list[str]
    raw: LineDict = field(repr=False, default_factory=LineDict)
    facs: Facs = field(default_factory=Facs)  # action units and expressions, checked against the deformers
    files: list[Path] = field(default_factory=list)  # files the deformers read (hot reload watches them)
    extra_paths: list[Path] = field(default_factory=list)  # mesh.extra: OBJ files merged after obj_path
    materials: dict[str, dict[str, Any]] = field(default_factory=dict)  # mesh.materials overrides (+ "__line__")
    wrinkles: Wrinkles = field(default_factory=Wrinkles)  # skin-line shading (top-level 'wrinkles')
    follow: list[str] = field(default_factory=list)  # mesh.follow: objects welded to the selectable ones

    def deformer(self, name: str) -> DeformerSpec | None:
        return next((d for d in self.deformers if d.name == name), None)


def is_file(path: Path, folder: bool = False) -> bool:
    """``Path.is_file`` (or ``is_dir``) that reports unusable names (too long, a NUL byte) as absent instead
    of raising."""
    try:
        return path.is_dir() if folder else path.is_file()
    except (OSError, ValueError):
        return False


def resolve_path(base: Path, name: str, file: str, line: int | None, what: str) -> Path:
    """``base / name`` made absolute; a name the OS cannot use becomes a SceneError at the key's line."""
    try:
        return (base / name).resolve()
    except (OSError, ValueError) as exc:
        raise SceneError(f"{what} path '{name[:80]}' cannot be used: {exc}", file, line) from None


def _obj_file(base: Path, name: str, file: str, line: int, key: str) -> Path:
    """An OBJ named under ``mesh`` (``obj``, ``extra``), resolved and found: checked here, not only when the mesh
    is loaded, so it is reported in file order."""
    found = resolve_path(base, name, file, line, f"'{key}'")
    if not is_file(found):
        problem = "is a folder, not a file" if is_file(found, folder=True) else "not found"
        what = "OBJ" if key == "obj" else f"'{key}' OBJ"
        raise SceneError(f"{what} file '{found}' {problem}", file, line)
    return found


def load_landmarks(path: Path, scene_file: str, line: int) -> dict[str, Any]:
    if not is_file(path):
        raise SceneError(f"landmarks file '{path}' not found", scene_file, line)
    data = load_yaml(path)
    if not isinstance(data, LineDict):
        raise SceneError("a landmarks file must map names to [x, y, z] points or numbers", path, 1)
    out: dict[str, Any] = {}
    for name, value in data.items():
        numbers = value if isinstance(value, list) and len(value) == 3 else [value]
        if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in numbers):
            raise SceneError(f"landmark '{name}' must be [x, y, z] or a number", path, data.line_of(name))
        if not all(math.isfinite(v) for v in numbers):  # a NaN corner would silently select nothing
            raise SceneError(f"landmark '{name}' must be finite, got {value}", path, data.line_of(name))
        out[name] = tuple(float(v) for v in numbers) if isinstance(value, list) else float(value)
    return out


def deformer_spec(ctx: Ctx, node: Any, section: Section, line: int, reserved: dict[str, str]) -> DeformerSpec:
    type_key = section.key
    kinds = types_of(section)
    if not isinstance(node, LineDict):
        raise ctx.fail(f"each entry of '{section.name}' must be a mapping", line)
    if type_key not in node:
        raise ctx.fail(f"this entry of '{section.name}' needs '{type_key}': one of {', '.join(kinds)}", node.line)
    name = node[type_key]
    if not isinstance(name, str) or name not in kinds:
        broken = "".join(f"; {e}" for e in LOAD_ERRORS)  # the kind may come from a package that failed to load
        raise ctx.fail(
            f"unknown {type_key} '{name}'{did_you_mean(str(name), kinds)}; expected one of {', '.join(kinds)}"
            f"{broken}",
            node.line_of(type_key),
        )
    kind = kinds[name]
    fields = {**COMMON_FIELDS, type_key: Field("str", "deformer type", required=True), **kind.fields}
    values = check_mapping(ctx, node, fields, f"{section.noun} '{node.get('name', '?')}'")
    low, high = values["range"] or kind.default_range
    increase = decrease = None
    if values["keys"] is not None:
        key_values = check_mapping(ctx, values["keys"], KEY_FIELDS, "keys")
        found: list[str | None] = []
        for which in ("increase", "decrease"):
            name = key_values[which]
            if name is None:
                found.append(None)
                continue
            key_line = values["keys"].line_of(which)
            canon = keynames.canonical(name)
            if canon is None:
                raise ctx.fail(f"'{name}' is not a key name{did_you_mean(name.upper(), keynames.KEY_NAMES)}; "
                               "use a letter, digit, F1-F12 or a name such as UP, SPACE", key_line)
            if canon in reserved:
                raise ctx.fail(f"key {canon} is already bound to {reserved[canon]}", key_line)
            reserved[canon] = f"'{values['name']}' ({which})"
            found.append(canon)
        increase, decrease = found
    if not low <= values["value"] <= high:
        raise ctx.fail(f"'value' {values['value']} is outside the range [{low}, {high}]", node.line_of("value"))
    params = {k: v for k, v in values.items() if k in kind.fields or k.startswith("__")}
    params["range"] = (low, high)  # kernels that fit their falloff to the full range read it (feather: auto)
    return DeformerSpec(values["name"], kind, params, (low, high), increase, decrease,
                        values["rate"], values["value"], node.line, values["spread"],
                        values["wrinkles"] if values["wrinkles"] is not None else float(section is not ZONES))


def load_scene_spec(path: Path | str, reserved_keys: dict[str, str] | None = None) -> SceneSpec:
    """Parse and validate a scene file (no mesh loading yet). ``reserved_keys``: key -> what uses it.

    Every part is checked even after one fails, and all errors are raised at once in file order
    (``SceneErrors``, at most its LIMIT shown): a copied scene with several broken paths is fixed in one pass.
    Paths are relative to the scene file's folder.
    """
    load_kinds(KIND_PACKAGES)
    path = Path(path)
    file = str(path)
    doc = load_yaml(path)
    ctx = Ctx(file)
    if doc is None:
        raise SceneError("the scene file is empty; it needs at least a 'mesh' section", file, 1)
    top: dict[str, Any] = {}
    with ctx.attempt():  # unknown or bad top-level keys do not stop the rest; a bad value is left out of it
        check_mapping(ctx, doc, TOP_FIELDS, "the scene", partial=top)
    if not isinstance(doc, LineDict):
        ctx.raise_gathered()  # the scene must be a mapping

    up, front, units, draw, select, double_sided, follow = "+y", "+z", None, None, None, False, []
    materials: dict[str, dict[str, Any]] = {}
    obj_path = path.parent
    mesh_node = doc.get("mesh")
    with ctx.attempt():
        # (a missing or bad 'mesh' was reported by the scene's check)
        mesh = check_mapping(ctx, top["mesh"], MESH_FIELDS, "'mesh'") if top["mesh"] is not None else MESH_DEFAULTS
        up, front, units, draw, select = mesh["up"], mesh["front"], mesh["units"], mesh["draw"], mesh["select"]
        double_sided = mesh["double_sided"]
        follow = list(mesh["follow"] or [])
        for name, node in (mesh["materials"] or {}).items():
            with ctx.attempt():
                values = check_mapping(ctx, node, MATERIAL_FIELDS, f"material '{name}'")
                for key in ("diffuse",):
                    if values[key] is not None and not all(0.0 <= c <= 1.0 for c in values[key]):
                        raise ctx.fail(f"'{key}' of material '{name}' must be 3 numbers from 0 to 1",
                                       node.line_of(key))
                materials[str(name)] = {**values, "__line__": mesh["materials"].line_of(name)}
        if AXES[up][0] * AXES[front][0] + AXES[up][1] * AXES[front][1] + AXES[up][2] * AXES[front][2] != 0:
            raise ctx.fail(f"'up' ({up}) and 'front' ({front}) must be different, perpendicular axes",
                           mesh_node.line_of("front"))
    with ctx.attempt():
        if isinstance(mesh_node, LineDict) and isinstance(mesh_node.get("obj"), str) and mesh_node["obj"].strip():
            obj_path = _obj_file(path.parent, mesh_node["obj"], file, mesh_node.line_of("obj"), "obj")
    extra_paths: list[Path] = []
    with ctx.attempt():
        if isinstance(mesh_node, LineDict) and isinstance(mesh_node.get("extra"), list):
            extra_paths = [_obj_file(path.parent, str(name), file, mesh_node.line_of("extra"), "extra")
                           for name in mesh_node["extra"]]
    landmarks: dict[str, Any] = {}
    if top["landmarks"] is not None:
        line = doc.line_of("landmarks")
        with ctx.attempt(line):
            landmarks = load_landmarks(resolve_path(path.parent, top["landmarks"], file, line, "'landmarks'"),
                                       file, line)
    cam = CameraSpec()
    if top["camera"] is not None:
        with ctx.attempt():
            cv = check_mapping(ctx, top["camera"], CAMERA_FIELDS, "'camera'")
            cam = CameraSpec(cv["yaw"], cv["pitch"], cv["distance"], cv["fov"], cv["target"])

    wrinkles = Wrinkles()
    if top["wrinkles"] is not None:
        with ctx.attempt():
            values = check_mapping(ctx, top["wrinkles"], WRINKLE_FIELDS, "'wrinkles'")
            wrinkles = Wrinkles(**{k: values[k] for k in WRINKLE_FIELDS})

    reserved = dict(reserved_keys or {})
    deformers: list[DeformerSpec] = []
    names: dict[str, int] = {}
    written: list[str] = []  # every entry's name, valid or not: FACS terms naming a broken entry are no error
    for section in SECTIONS:
        items = top[section.name]
        if items is None:
            continue
        assert isinstance(items, LineList)
        for i, item in enumerate(items):
            if isinstance(item, LineDict) and isinstance(item.get("name"), str):
                written.append(item["name"])
            with ctx.attempt():
                spec = deformer_spec(ctx, item, section, items.line_of(i), reserved)
                if spec.name in names:
                    raise ctx.fail(f"duplicate name '{spec.name}' (first used on line {names[spec.name]})",
                                   spec.line)
                names[spec.name] = spec.line
                deformers.append(spec)
    systems = top["systems"] or []
    for i, entry in enumerate(systems):
        if ":" not in entry:
            with ctx.attempt():
                raise ctx.fail(f"system '{entry}' must be written as 'module:Class'", doc["systems"].line_of(i))
    facs = Facs()
    line = min((doc.line_of(k) for k in ("action_units", "expressions") if k in doc), default=None)
    with ctx.attempt(line):
        facs = load_facs(top["action_units"], top["expressions"], path.parent, file, doc.key_lines,
                         list(dict.fromkeys([*names, *written])))
    ctx.raise_gathered()
    assert isinstance(mesh_node, LineDict)  # else its check failed above
    return SceneSpec(
        path=path, obj_path=obj_path, up=up, front=front, units=units, draw=draw,
        select=select, double_sided=double_sided,
        lines={"mesh": doc.line_of("mesh"), **{f"mesh.{k}": v for k, v in mesh_node.key_lines.items()}},
        landmarks=landmarks, camera=cam, deformers=deformers, systems=list(systems), raw=doc,
        facs=facs, files=_named_files(deformers), materials=materials, wrinkles=wrinkles, extra_paths=extra_paths,
        follow=follow,
    )


def _named_files(deformers: list[DeformerSpec]) -> list[Path]:
    """The files deformers read (``path`` fields such as a painted zone's weights): hot reload watches them."""
    return [value.path for d in deformers for value in d.params.values() if isinstance(value, FileRef)]
