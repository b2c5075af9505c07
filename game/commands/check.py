"""``mimika check``: validate a scene and list its zones, muscles, action units and expressions."""

from __future__ import annotations

import argparse

from game.options import load_scene_reporting


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    check = sub.add_parser("check", parents=[common], help="validate a scene and list its zones and muscles")
    check.add_argument("scene", help="scene YAML")
    check.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from engine.scene.build import welded_count
    from game.keymap import reserved

    scene = load_scene_reporting(args.scene, reserved())
    spec = scene.spec
    print(f"{spec.path}: valid — {len(scene.mesh.rest)} positions, {len(scene.mesh.vertex_pos)} render vertices, "
          f"{len(scene.mesh.triangles)} triangles, {len(spec.deformers)} zones/muscles")
    for name in spec.follow:
        welded = welded_count(scene.mesh, scene.context.welded, name)
        print(f"  follow {name}: {welded} vertices on the selectable objects move with them")
    for d, basis in zip(spec.deformers, scene.bases, strict=True):
        keys = "/".join(k for k in (d.increase, d.decrease) if k) or "-"
        print(f"  {d.kind.section.noun:<6} {d.name:<20} {d.type:<10} {basis.count:>6} vertices  keys {keys}")
    for system in spec.systems:
        print(f"  system {system} (named by the scene: runs with --trust or when listed in trusted.yaml)")
    from engine.deform.registry import PLUGIN_KINDS
    from engine.ecs.plugins import installed

    for name, source in PLUGIN_KINDS.items():
        print(f"  installed deformer kind {name} from {source}")
    for name in installed():
        print(f"  installed plugin system {name} (runs unless --no-plugins)")
    facs = spec.facs
    if facs.action_units or facs.expressions:
        print(f"  {len(facs.action_units)} action units, {len(facs.expressions)} expressions:")
        for line in facs.describe():
            print(f"    {line}")
    return 0
