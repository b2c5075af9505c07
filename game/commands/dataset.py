"""``mimika dataset``: labelled images of random, plausible action-unit combinations (docs/datasets.md)."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from engine.core.errors import UsageError
from game import DEFAULT_SCENE
from game.options import parse_size

MAX_COUNT = 10_000_000


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    p = sub.add_parser("dataset", parents=[common], help="render labelled images of random AU combinations",
                       description="N images of random, plausible action-unit combinations with a labels file "
                                   "(docs/datasets.md). Re-running the same command resumes: existing images are "
                                   "kept and skipped.")
    p.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML (default: bundled head)")
    p.add_argument("--out", required=True, help="dataset folder (created; reused to resume)")
    p.add_argument("--count", required=True, type=int, help="number of images")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0): same seed, same dataset")
    p.add_argument("--config", help="sampling ranges and exclusions (default: data/dataset.yaml)")
    p.add_argument("--size", default="256x256", help="image size WxH (default 256x256)")
    p.add_argument("--format", choices=("png", "jpg"), default="png", help="image format (default png)")
    p.add_argument("--mode", choices=("textured", "clay"), default="textured")
    p.add_argument("--samples", type=int, choices=(0, 2, 4, 8), default=4, help="multisampling")
    p.add_argument("--workers", type=int, default=1, help="parallel renderers, each with its own GL context")
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="local processes, or Ray actors (pip install 'mimika[ray]'; RAY_ADDRESS for a cluster)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    width, height = parse_size(args.size)
    if not 1 <= args.count <= MAX_COUNT:
        raise UsageError(f"must be between 1 and {MAX_COUNT}, got {args.count}", "--count")
    if not 1 <= args.workers <= 256:
        raise UsageError(f"must be between 1 and 256, got {args.workers}", "--workers")
    if args.seed < 0:
        raise UsageError(f"must be 0 or more, got {args.seed}", "--seed")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"'{out}' exists and is not a folder", "--out")
    parent = out.parent if str(out.parent) else Path(".")
    if not out.exists() and not parent.is_dir():
        raise UsageError(f"folder '{parent}' does not exist", "--out")
    if not os.access(out if out.exists() else parent, os.W_OK):
        raise UsageError(f"'{out if out.exists() else parent}' is not writable", "--out")
    config_path = Path(args.config) if args.config else None
    if config_path is not None and not config_path.is_file():
        raise UsageError(f"file '{config_path}' not found", "--config")

    from engine.scene.build import load_scene
    from game.dataset.run import run
    from game.dataset.sampling import load_config
    from game.dataset.worker import Job

    scene = load_scene(args.scene)
    config = load_config(config_path, scene.spec)
    job = Job(scene=str(Path(args.scene).resolve()), config=str(config_path.resolve()) if config_path else None,
              seed=args.seed, width=width, height=height, samples=args.samples, mode=args.mode,
              images=str((out / "images").resolve()), suffix=f".{args.format}")
    scene_text = Path(args.scene).read_text(encoding="utf-8")
    if config_path is None and not scene.spec.facs.action_units:
        print(f"mimika: sampling {config.source}")
    result = run(out, job, config, scene.spec.facs, scene_text, args.count, args.workers, args.backend,
                 progress=not args.quiet)
    rate = f", {result.rate:.1f} images/s" if result.rendered else ""
    print(f"wrote {out}: {result.rendered} rendered, {result.skipped} already there, {args.count} labelled "
          f"in {out / 'labels.jsonl'} ({result.seconds:.1f} s{rate}, {args.workers} {args.backend} worker"
          f"{'s' if args.workers > 1 else ''})")
    return 0
