"""``mimika rig``: rig any head OBJ automatically and write the scene beside it (docs/rigging.md)."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from engine.core.errors import UsageError
from engine.geometry.mesh import AXES

UNITS = ("mm", "cm", "dm", "m")
STEPS = 9  # progress messages of a full run, for the bar


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    rig = sub.add_parser("rig", parents=[common], help="rig a head OBJ automatically: landmarks, zones, muscles, AUs",
                         description="Finds the face's landmarks on any head OBJ and writes a scene with the thesis "
                                     "zones, the standard muscles, the FACS library and the expressions "
                                     "(docs/rigging.md).")
    rig.add_argument("obj", help="the head, an OBJ file")
    rig.add_argument("--up", choices=tuple(AXES), help="axis pointing up in the OBJ (default: detected)")
    rig.add_argument("--front", choices=tuple(AXES), help="axis the face looks along (default: detected)")
    rig.add_argument("--units", choices=UNITS, help="length unit of the OBJ (default: detected)")
    rig.add_argument("--out", help="scene file to write (default: beside the OBJ, HEAD.yaml)")
    rig.add_argument("--landmarks", help="re-rig from this landmarks file (e.g. one corrected by hand)")
    rig.add_argument("--quiet", action="store_true", help="no progress")
    rig.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    obj = Path(args.obj)
    if not obj.is_file():
        raise UsageError(f"file '{obj}' not found", "obj")
    if args.up and args.front and args.up[1] == args.front[1]:
        raise UsageError(f"--up {args.up} and --front {args.front} must be different, perpendicular axes", "--front")
    out = Path(args.out) if args.out else obj.with_suffix(".yaml")
    if out.suffix.lower() not in (".yaml", ".yml"):
        raise UsageError(f"the scene file name must end in .yaml, got '{out}'", "--out")
    folder = out.parent if str(out.parent) else Path(".")
    if not folder.is_dir() or not os.access(folder, os.W_OK):
        raise UsageError(f"folder '{folder}' does not exist or is not writable (choose another with --out)", "--out")
    marks = Path(args.landmarks) if args.landmarks else None
    if marks is not None and not marks.is_file():
        raise UsageError(f"file '{marks}' not found", "--landmarks")

    from game.rig.build import rig_head
    from game.rig.write import write_rig

    start = time.perf_counter()
    done = [0]

    def progress(message: str, last: bool = False) -> None:
        done[0] = STEPS if last else done[0] + 1
        if not args.quiet:
            fill = min(done[0], STEPS) * 20 // STEPS
            print(f"rig [{'#' * fill}{'.' * (20 - fill)}] {message}", file=sys.stderr, flush=True)

    rig = rig_head(obj, args.up, args.front, args.units, marks, progress)
    kept = [backup(p) for p in outputs(out, marks is None)]
    files = write_rig(rig, out, marks)
    progress(f"wrote {', '.join(str(f) for f in files)} in {time.perf_counter() - start:.1f} s", last=True)
    for old, new in kept:
        if new is not None:
            print(f"mimika: kept the previous {old.name} as {new.name}", file=sys.stderr)
    print(f"wrote {out}: check it with `mimika check {out}`, open it with `mimika edit {out}`")
    return 0


def outputs(scene: Path, with_landmarks: bool) -> list[Path]:
    stem = scene.with_suffix("")
    return [scene, Path(f"{stem}_facs.yaml"), Path(f"{stem}_mouth.obj"), Path(f"{stem}_mouth.mtl")] + (
        [Path(f"{stem}_landmarks.yaml")] if with_landmarks else [])


def backup(path: Path) -> tuple[Path, Path | None]:
    """An existing file the rig would replace is renamed to the first free ``NAME.N.bak``: nothing is lost."""
    if not path.exists():
        return path, None
    n = 1
    while (candidate := path.with_name(f"{path.name}.{n}.bak")).exists():
        n += 1
    path.rename(candidate)
    return path, candidate
