"""``mimika dataset``: labelled images of many faces in random AU combinations, views and lights
(docs/datasets.md): images, masks, 68 landmarks, pose and intrinsics, AUs and contractions per image."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from engine.core.errors import UsageError
from game import DEFAULT_SCENE
from game.options import parse_size

MAX_COUNT = 10_000_000
MAX_IDENTITIES = 100_000
FORMATS = ("png", "jpg", "coco")


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    p = sub.add_parser("dataset", parents=[common], help="render labelled images of random faces and AUs",
                       description="N images of random, plausible action-unit combinations on one or many heads, "
                                   "with masks, 68 landmarks, pose and a labels file (docs/datasets.md). Re-running "
                                   "the same command resumes: existing images are kept and skipped.")
    p.add_argument("scene", nargs="?", help="scene YAML (default: the bundled head, unless --identities/--heads)")
    p.add_argument("--out", required=True, help="dataset folder (created; reused to resume)")
    p.add_argument("--count", required=True, type=int, help="number of images")
    p.add_argument("--identities", type=int, default=0,
                   help="draw N random heads from the generator's ranges (cached, see --cache)")
    p.add_argument("--heads", nargs="+", default=[], metavar="SCENE",
                   help="more heads: scenes with mimika's landmark names, e.g. rigged by 'mimika rig'")
    p.add_argument("--cache", help="where generated heads are kept (default: $MIMIKA_CACHE or ~/.cache/mimika)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0): same seed, same dataset")
    p.add_argument("--config", help="sampling ranges, identities and classes (default: data/dataset.yaml)")
    p.add_argument("--size", default="512x512", help="image size WxH (default 512x512)")
    p.add_argument("--format", default="png",
                   help="png or jpg images, plus 'coco' for a COCO keypoints file: png, jpg, coco, jpg,coco")
    p.add_argument("--passes", default="", help="extra maps per image: depth, normals or depth,normals")
    p.add_argument("--backgrounds", metavar="FOLDER", help="photos to put behind some heads (data/dataset.yaml "
                   "backdrop.images sets how many)")
    p.add_argument("--mode", choices=("textured", "clay"), default="textured")
    p.add_argument("--wrinkles", action="store_true",
                   help="shade skin lines where the skin is compressed, as the editor does (the scenes' 'wrinkles'); "
                        "off by default: ~8-10 ms more CPU per 512² image on llvmpipe")
    p.add_argument("--shadows", action="store_true",
                   help="the key light casts shadows, as in the editor (the nose's, the brows' into the eye sockets, "
                        "the lips' into an open mouth); off by default: ~6-8 ms more CPU per 512² image on llvmpipe")
    p.add_argument("--occlusion", action="store_true",
                   help="ambient occlusion, as in the editor (a mouth without an interior of its own dark inside, "
                        "nostrils, ears); off by default: baked once per head, a few seconds each")
    p.add_argument("--samples", type=int, choices=(0, 2, 4, 8), default=0,
                   help="multisampling (default 0: dataset speed; 4 for smoother edges)")
    p.add_argument("--workers", type=int, default=2, help="parallel renderers, each with its own GL context "
                   "(default 2)")
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="local processes, or Ray actors (pip install 'mimika[ray]'; RAY_ADDRESS for a cluster)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def _formats(text: str) -> tuple[str, bool]:
    parts = [t.strip() for t in text.split(",") if t.strip()]
    for part in parts:
        if part not in FORMATS:
            raise UsageError(f"expected png, jpg and/or coco (comma-separated), got '{part}'", "--format")
    if "png" in parts and "jpg" in parts:
        raise UsageError("choose one image format: png or jpg", "--format")
    return (".jpg" if "jpg" in parts else ".png"), "coco" in parts


def _passes(text: str) -> tuple[str, ...]:
    from game.dataset.worker import PASSES

    parts = tuple(dict.fromkeys(t.strip() for t in text.split(",") if t.strip()))
    for part in parts:
        if part not in PASSES:
            raise UsageError(f"expected {' and/or '.join(PASSES)} (comma-separated), got '{part}'", "--passes")
    return parts


def _scene_file(path: str, option: str) -> Path:
    p = Path(path)
    if not p.is_file():
        raise UsageError(f"scene '{path}' not found", option)
    return p.resolve()


def run(args: argparse.Namespace) -> int:
    width, height = parse_size(args.size)
    if not 1 <= args.count <= MAX_COUNT:
        raise UsageError(f"must be between 1 and {MAX_COUNT}, got {args.count}", "--count")
    if not 1 <= args.workers <= 256:
        raise UsageError(f"must be between 1 and 256, got {args.workers}", "--workers")
    if args.seed < 0:
        raise UsageError(f"must be 0 or more, got {args.seed}", "--seed")
    if not 0 <= args.identities <= MAX_IDENTITIES:
        raise UsageError(f"must be between 0 and {MAX_IDENTITIES}, got {args.identities}", "--identities")
    suffix, coco = _formats(args.format)
    passes = _passes(args.passes)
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
    photos: tuple[str, ...] = ()
    if args.backgrounds:
        from game.dataset.backdrop import PHOTO_SUFFIXES, list_photos

        if not Path(args.backgrounds).is_dir():
            raise UsageError(f"folder '{args.backgrounds}' not found", "--backgrounds")
        photos = list_photos(args.backgrounds)
        if not photos:
            raise UsageError(f"'{args.backgrounds}' holds no {'/'.join(PHOTO_SUFFIXES)} images", "--backgrounds")
    heads = [_scene_file(h, "--heads") for h in args.heads]
    if args.scene:
        heads.insert(0, _scene_file(args.scene, "scene"))
    if not heads and not args.identities:
        heads = [DEFAULT_SCENE.resolve()]

    from engine.scene.spec import load_scene_spec
    from game.dataset import identity
    from game.dataset.run import generate_heads, manifest, run
    from game.dataset.sampling import load_config
    from game.dataset.worker import Job

    # every head must carry the config's units and the 68 points' landmarks: fail now, naming the scene
    config = load_config(config_path, load_scene_spec(heads[0] if heads else DEFAULT_SCENE))
    head_labels = []
    for scene_path in heads:
        spec = load_scene_spec(scene_path)  # the OBJ and its deformers are built in the workers
        load_config(config_path, spec)
        lacking = _lacking_landmarks(spec)
        if lacking:
            print(f"mimika: note: {scene_path.name} lacks the landmarks the 68 points are placed by "
                  f"({', '.join(lacking[:4])}{', …' if len(lacking) > 4 else ''}): its labels carry none "
                  "('mimika rig' writes them)")
        head_labels.append(json.dumps({"id": f"scene:{scene_path.stem}", "scene": str(scene_path)}))
    cache = Path(args.cache) if args.cache else identity.default_cache()
    drawn = [identity.draw(config.identities, args.seed, k) for k in range(args.identities)]
    scenes: list[str] = []
    generated = 0
    if drawn:
        import time

        start = time.perf_counter()
        scenes, generated = generate_heads(drawn, cache, args.workers, not args.quiet)
        if generated:
            print(f"mimika: generated {generated} head{'s' if generated > 1 else ''} into {cache / 'heads'} in "
                  f"{time.perf_counter() - start:.1f} s ({args.identities - generated} cached)")
    job = Job(scenes=tuple(scenes + [str(h) for h in heads]),
              identities=tuple([json.dumps(d, sort_keys=True) for d in drawn] + head_labels),
              config=str(config_path.resolve()) if config_path else None, seed=args.seed, width=width,
              height=height, samples=args.samples, mode=args.mode, out=str(out.resolve()), suffix=suffix,
              passes=passes, photos=photos, wrinkles=args.wrinkles, shadows=args.shadows,
              occlusion=args.occlusion)
    inputs = "\0".join(Path(s).read_text(encoding="utf-8") for s in job.scenes[len(scenes):])
    extra = {"identities": args.identities, "heads": [str(h) for h in heads],
             "generator": identity.generator_digest() if drawn else None,
             **({"wrinkles": True} if args.wrinkles else {}),  # a resumed run must not mix the two
             **({"shadows": True} if args.shadows else {}),
             **({"occlusion": True} if args.occlusion else {})}
    if not config.source.endswith(".yaml") and args.scene:
        print(f"mimika: sampling {config.source}")
    result = run(out, job, args.count, args.workers, manifest(job, config, inputs, extra), args.backend,
                 progress=not args.quiet, coco=coco)
    rate = f", {result.rate:.1f} images/s" if result.rendered else ""
    print(f"wrote {out}: {result.rendered} rendered, {result.skipped} already there, {args.count} labelled "
          f"in {out / 'labels.jsonl'} ({result.seconds:.1f} s{rate}, {args.workers} {args.backend} worker"
          f"{'s' if args.workers > 1 else ''})")
    return 0


def _lacking_landmarks(spec) -> list[str]:
    from game.dataset.landmarks68 import needed_landmarks

    return [n for n in needed_landmarks() if not isinstance(spec.landmarks.get(n), tuple)]
