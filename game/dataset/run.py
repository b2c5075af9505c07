"""Running a dataset: which images are missing, who renders them (in-process, a process pool or Ray), labels.

The folder holds ``dataset.json`` (the settings; a resumed run must match them), ``images/NNNNNN.png`` (each
written atomically, so an image that exists is complete and is skipped on resume) and ``labels.jsonl`` (one line
per image, rebuilt from (seed, index) at the end of every run, interrupted or not).
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing
import os
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from pathlib import Path

from engine.core.errors import UsageError
from engine.core.yamlio import atomic_write_bytes
from game.dataset.sampling import DatasetConfig, sample
from game.dataset.worker import Job, image_name, init_process, render_in_process

CHUNK = 8  # images per task: small enough for a smooth progress bar and a fair split, big enough to amortise IPC
MANIFEST, LABELS, IMAGES = "dataset.json", "labels.jsonl", "images"


@dataclass
class RunResult:
    rendered: int
    skipped: int
    seconds: float
    workers: int
    backend: str

    @property
    def rate(self) -> float:
        return self.rendered / self.seconds if self.seconds > 0 else 0.0


def manifest(job: Job, config: DatasetConfig, scene_text: str) -> dict:
    """What makes two runs the same dataset; the image count is not part of it (a dataset can be extended)."""
    digest = hashlib.sha256((scene_text + "\0" + config.text).encode("utf-8")).hexdigest()[:16]
    keep = {k: v for k, v in asdict(job).items() if k not in ("images", "scene", "config")}
    return {"mimika_dataset": 1, "scene": str(Path(job.scene).resolve()), "config": config.source,
            "inputs_sha256": digest, **keep}


def prepare(out: Path, job: Job, config: DatasetConfig, scene_text: str) -> None:
    """Create the folder and its manifest, or check that an existing one was made with the same settings."""
    (out / IMAGES).mkdir(parents=True, exist_ok=True)
    wanted = manifest(job, config, scene_text)
    path = out / MANIFEST
    if path.exists():
        try:
            found = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            raise UsageError(f"'{path}' is not a mimika dataset manifest; use an empty folder", "--out") from None
        diff = [k for k in wanted if found.get(k) != wanted[k]]
        if diff:
            what = ", ".join(f"{k} {found.get(k)!r} → {wanted[k]!r}" for k in diff)
            raise UsageError(f"'{out}' holds a dataset made with other settings ({what}); resume with the same "
                             "options or use another folder", "--out")
    else:
        atomic_write_bytes(path, (json.dumps(wanted, indent=2) + "\n").encode("utf-8"))
    for stale in (out / IMAGES).glob(".*.tmp"):  # left by a worker killed mid-write; never a finished image
        stale.unlink(missing_ok=True)


def missing(out: Path, count: int, suffix: str) -> list[int]:
    folder = out / IMAGES
    present = {p.name for p in folder.iterdir()} if folder.is_dir() else set()
    return [i for i in range(count) if image_name(i, suffix) not in present]


def write_labels(out: Path, job: Job, config: DatasetConfig, facs, count: int) -> int:
    """labels.jsonl for every image present (in index order); returns how many lines."""
    present = {p.name for p in (out / IMAGES).iterdir()}
    lines = []
    for i in range(count):
        name = image_name(i, job.suffix)
        if name in present:
            lines.append(json.dumps(sample(config, facs, job.seed, i).label(f"{IMAGES}/{name}"), sort_keys=True))
    atomic_write_bytes(out / LABELS, ("\n".join(lines) + "\n" if lines else "").encode("utf-8"))
    return len(lines)


def _chunks(indices: list[int]) -> list[list[int]]:
    return [indices[i:i + CHUNK] for i in range(0, len(indices), CHUNK)]


def run_inline(job: Job, todo: list[int]) -> Iterator[int]:
    """One worker in this process (no start-up cost of a child)."""
    init_process(job)
    for chunk in _chunks(todo):
        yield len(render_in_process(chunk))


def run_processes(job: Job, todo: list[int], workers: int) -> Iterator[int]:
    # spawn, not fork: a GL context (and pyglet's module state) must never be shared with a child.
    ctx = multiprocessing.get_context("spawn")
    pool = ctx.Pool(workers, initializer=init_process, initargs=(job,))
    try:
        for done in pool.imap_unordered(render_in_process, _chunks(todo)):
            yield len(done)
        pool.close()
    finally:
        pool.terminate()
        pool.join()


def run_ray(job: Job, todo: list[int], workers: int) -> Iterator[int]:
    """Actors with one GL context each. Connects to RAY_ADDRESS when set, else starts a local Ray with
    ``workers`` CPUs. On a cluster every node needs mimika installed and the scene and --out paths visible."""
    try:
        import ray
        from ray.util import ActorPool
    except ImportError:
        raise UsageError("the Ray backend needs Ray: pip install 'mimika[ray]'", "--backend") from None
    from game.dataset.worker import DatasetWorker

    started = not ray.is_initialized()
    if started:
        address = os.environ.get("RAY_ADDRESS")
        ray.init(address=address, **({} if address else {"num_cpus": workers}), include_dashboard=False,
                 log_to_driver=False, logging_level="ERROR")
    try:
        actor = ray.remote(num_cpus=1)(DatasetWorker)
        pool = ActorPool([actor.remote(job) for _ in range(workers)])
        for done in pool.map_unordered(lambda a, chunk: a.render.remote(chunk), _chunks(todo)):
            yield len(done)
    finally:
        if started:
            ray.shutdown()


BACKENDS: dict[str, Callable[..., Iterator[int]]] = {"local": run_processes, "ray": run_ray}


def run(out: Path, job: Job, config: DatasetConfig, facs, scene_text: str, count: int, workers: int,
        backend: str = "local", progress: bool = True) -> RunResult:
    prepare(out, job, config, scene_text)
    todo = missing(out, count, job.suffix)
    skipped = count - len(todo)
    from tqdm import tqdm

    bar = tqdm(total=count, initial=skipped, unit="img", file=sys.stderr, disable=not progress, dynamic_ncols=True,
               desc="dataset", smoothing=0.1)
    start = time.perf_counter()
    rendered = 0
    try:
        if todo:
            if backend == "local" and workers == 1:
                source = run_inline(job, todo)
            else:
                source = BACKENDS[backend](job, todo, min(workers, max(len(todo) // CHUNK, 1)))
            for n in source:
                rendered += n
                bar.update(n)
    finally:
        bar.close()
        seconds = time.perf_counter() - start
        write_labels(out, job, config, facs, count)  # also after Ctrl-C: labels of what is there
    return RunResult(rendered, skipped, seconds, workers, backend)
