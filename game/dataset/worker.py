"""The render task of a dataset, the same for local processes and Ray actors: indices in, image files out.

Each worker owns one headless GL context (a HeadlessRenderer), created where it runs — in the child process or
actor, never inherited through fork — and renders sample after sample by changing contractions and camera only.
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image

from engine.core.yamlio import atomic_write_bytes
from game.dataset.sampling import Sample, load_config, sample


@dataclass(frozen=True)
class Job:
    """Everything a worker needs, picklable (paths and numbers only)."""

    scene: str
    config: str | None
    seed: int
    width: int
    height: int
    samples: int
    mode: str
    images: str  # folder the images go to
    suffix: str  # ".png" or ".jpg"


def image_name(index: int, suffix: str) -> str:
    return f"{index:06d}{suffix}"


def shade(pixels: np.ndarray, s: Sample) -> np.ndarray:
    """Exposure and white balance, as a camera would apply them: per-channel gains on the whole frame."""
    gain = s.light["exposure"] * np.asarray(s.light["white_balance"], dtype=np.float32)
    return np.clip(pixels[..., :3].astype(np.float32) * gain + 0.5, 0, 255).astype(np.uint8)


def encode(pixels: np.ndarray, suffix: str) -> bytes:
    buf = io.BytesIO()
    if suffix == ".jpg":
        Image.fromarray(pixels).save(buf, format="JPEG", quality=92)
    else:
        Image.fromarray(pixels).save(buf, format="PNG", compress_level=1)  # speed over a few % of size
    return buf.getvalue()


class DatasetWorker:
    def __init__(self, job: Job) -> None:
        from engine.scene.build import load_scene
        from game.headless import HeadlessRenderer

        self.job = job
        self.scene = load_scene(job.scene)
        self.config = load_config(Path(job.config) if job.config else None, self.scene.spec)
        self.renderer = HeadlessRenderer(self.scene, job.width, job.height, job.samples, job.mode)

    def render(self, indices: list[int]) -> list[int]:
        folder = Path(self.job.images)
        facs = self.scene.spec.facs
        for index in indices:
            s = sample(self.config, facs, self.job.seed, index)
            self.renderer.set_face(s.contractions)
            grey = s.light["background"]
            self.renderer.set_view(s.view["yaw"], s.view["pitch"], s.view["distance"], (grey, grey, grey))
            pixels = shade(self.renderer.render(), s)
            atomic_write_bytes(folder / image_name(index, self.job.suffix), encode(pixels, self.job.suffix))
        return indices

    def close(self) -> None:
        self.renderer.close()


# -- local process pool: one worker per process, made by the pool's initializer ---------------------------------

_WORKER: DatasetWorker | None = None


def init_process(job: Job) -> None:
    global _WORKER
    _WORKER = DatasetWorker(job)


def render_in_process(indices: list[int]) -> list[int]:
    assert _WORKER is not None, "init_process was not run in this process"
    return _WORKER.render(indices)
