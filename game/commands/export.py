"""``mimika export``: the scene as glTF (morph targets, weight sets, animation) or one face as OBJ + MTL."""

from __future__ import annotations

import argparse
from pathlib import Path

from engine.core.errors import UsageError, did_you_mean
from game import DEFAULT_SCENE
from game.options import check_output, load_scene_reporting, parse_assignment

SUFFIXES = (".glb", ".obj")


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    export = sub.add_parser("export", parents=[common],
                            help="write the scene as .glb (morph targets) or a face as .obj",
                            description="Binary glTF with one morph target per zone/muscle (docs/export.md), or the "
                                        "deformed mesh as OBJ + MTL + textures.")
    export.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML (default: bundled head)")
    export.add_argument("--out", required=True, help="output .glb or .obj")
    export.add_argument("--expression", action="append", default=[], metavar="NAME[=I]",
                        help="expression preset (OBJ: the face written; glTF: default weights); repeatable")
    export.add_argument("--au", action="append", default=[], metavar="AU[=I]",
                        help="a FACS action unit, e.g. AU12=0.8, AU12L for one side (repeatable)")
    export.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="contraction of a zone or muscle, after --expression/--au (repeatable)")
    export.add_argument("--animate", metavar="FILE.yaml", help="glTF only: key-frame timeline as morph animation")
    export.set_defaults(func=run)


def face_values(scene, expressions: list[str], aus: list[str], sets: list[str]) -> dict[str, float] | None:
    """Deformer name → contraction from the command line, as ``mimika render`` reads them (None: no face given)."""
    from game.faces import face_terms

    if not expressions and not aus and not sets:
        return None
    spec = scene.spec
    values = spec.facs.resolve(face_terms(expressions, aus, spec.facs))
    for text in sets:
        name, value = parse_assignment(text, "--set")
        d = spec.deformer(name)
        if d is None:
            names = [x.name for x in spec.deformers]
            raise UsageError(f"the scene has no zone or muscle named '{name}'{did_you_mean(name, names)}", "--set")
        if not d.range[0] <= value <= d.range[1]:
            raise UsageError(f"{value:g} is outside the range [{d.range[0]:g}, {d.range[1]:g}] of '{name}'", "--set")
        values[name] = value
    return values


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    check_output(out, "--out", SUFFIXES)
    if args.animate is not None and out.suffix.lower() != ".glb":
        raise UsageError("key-frame animation needs a .glb output (OBJ holds one face)", "--animate")
    if args.animate is not None and not Path(args.animate).is_file():
        raise UsageError(f"file '{args.animate}' not found", "--animate")

    from engine.core.yamlio import atomic_write_bytes
    scene = load_scene_reporting(args.scene)
    values = face_values(scene, args.expression, args.au, args.set)
    try:
        if out.suffix.lower() == ".glb":
            from engine.export.scene_gltf import export_glb
            from engine.face.animation import Timeline

            timeline = Timeline.load(args.animate, scene.spec.facs) if args.animate else None
            data = export_glb(scene, timeline, values)
            atomic_write_bytes(out, data)
            print(f"wrote {out} ({len(data) / 1e6:.1f} MB, {len(scene.spec.deformers)} zones/muscles)")
        else:
            from engine.deform.evaluate import evaluate_positions
            from engine.export.morph import scene_influence
            from engine.export.obj import write_obj
            from engine.export.scene_gltf import contractions_for
            from engine.geometry.mesh import smooth_normals

            c = contractions_for(scene.spec, values or {d.name: d.value for d in scene.spec.deformers})
            positions = evaluate_positions(scene.mesh.rest, scene_influence(scene), c)
            # the posed surface's own normals, as the renderer draws them
            files = write_obj(scene, positions, smooth_normals(positions, scene.mesh.triangles), out)
            print(f"wrote {', '.join(str(f) for f in files)}")
    except OSError as exc:
        raise UsageError(f"cannot write '{out}': {exc.strerror or exc}", "--out") from None
    return 0
