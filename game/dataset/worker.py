"""The render task of a dataset, the same for local processes and Ray actors: indices in, files out.

Each worker owns one headless GL context with one colour framebuffer and one label framebuffer (a
HeadlessRenderer and a LabelPass), created where it runs — in the child process or actor, never inherited
through fork — and renders sample after sample by changing contractions and camera only. Images of one
identity come in one chunk, so a worker loads each head once per chunk. PNG/JPEG encoding and writing run on a
second thread while the next image renders. Per image it writes, each atomically and the image last (an image
that exists is complete, with all its files): ``masks/N.png``, ``labels/N.json`` (the label line), the optional
``depth/N.png`` and ``normals/N.png``, then ``images/N.png``.
"""

from __future__ import annotations

import io
import json
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from engine.core.yamlio import atomic_write_bytes
from game.dataset import backdrop
from game.dataset.classes import vertex_classes
from game.dataset.headpoints import HeadFrame
from game.dataset.landmarks68 import load_curves, locate, needed_landmarks
from game.dataset.projection import intrinsics, linear_depth, pose, project, to_camera, visible
from game.dataset.sampling import DatasetConfig, Sample, load_config, sample

IMAGES, MASKS, LABEL_FILES, DEPTH, NORMALS = "images", "masks", "labels", "depth", "normals"
PASSES = ("depth", "normals")
DEPTH_SCALE = 1e-4  # depth PNG counts per scene unit: the depth map stores distance / (size * DEPTH_SCALE)
VISIBILITY_CM = 0.3  # a landmark up to this far behind the rendered surface still counts as seen


@dataclass(frozen=True)
class Job:
    """Everything a worker needs, picklable (paths, numbers and JSON text only)."""

    scenes: tuple[str, ...]  # one per identity; image i shows identity i % len(scenes)
    identities: tuple[str, ...]  # the identity label of each scene, as JSON
    config: str | None
    seed: int
    width: int
    height: int
    samples: int
    mode: str
    out: str  # the dataset folder
    suffix: str  # ".png" or ".jpg"
    passes: tuple[str, ...] = ()
    photos: tuple[str, ...] = ()  # background photos, sorted

    def identity_of(self, index: int) -> int:
        return index % len(self.scenes)


def image_name(index: int, suffix: str) -> str:
    return f"{index:06d}{suffix}"


def shade(pixels: np.ndarray, s: Sample, mask: np.ndarray | None = None,
          behind: np.ndarray | None = None) -> np.ndarray:
    """The backdrop behind the head, the light's colour on it, then exposure and white balance, as a camera
    applies them: per-channel gains on the whole frame (as 256-entry tables: the same float32 arithmetic per
    value as multiplying the frame, at a fraction of the cost)."""
    rgb = pixels[..., :3]
    gain = s.light["exposure"] * np.asarray(s.light["white_balance"], dtype=np.float32)
    kelvin = s.light.get("colour_temperature", 6500.0)
    levels = np.arange(256, dtype=np.float32)[:, None]
    lit = gain * backdrop.kelvin_gain(kelvin).astype(np.float32) if kelvin != 6500.0 else gain
    # rows 0-255: the backdrop's gains, rows 256-511: the head's (with the light's colour)
    table = np.clip(np.vstack([levels * gain, levels * lit]) + 0.5, 0, 255).astype(np.uint8)
    index = rgb.astype(np.uint16)
    if mask is not None:
        index += (mask > 0).astype(np.uint16)[..., None] * 256
    out = np.empty(rgb.shape, dtype=np.uint8)
    for c in range(3):
        np.take(table[:, c], index[..., c], out=out[..., c])
    if behind is not None and mask is not None:  # 8-bit backdrop, (H, W, 3) or a (H, 1, 3) gradient column
        back = np.empty(behind.shape, dtype=np.uint8)
        for c in range(3):
            np.take(table[:256, c], behind[..., c], out=back[..., c])
        out = np.where((mask > 0)[..., None], out, back)
    return out


def encode(pixels: np.ndarray, suffix: str) -> bytes:
    buf = io.BytesIO()
    if suffix == ".jpg":
        Image.fromarray(pixels).save(buf, format="JPEG", quality=92)
    else:
        Image.fromarray(pixels).save(buf, format="PNG", compress_level=1)  # speed over a few % of size
    return buf.getvalue()


class Head:
    """One identity loaded in the worker's context: renderer, label pass and where its 68 points are."""

    def __init__(self, job: Job, k: int) -> None:
        from engine.ecs.components import DeformState
        from engine.scene.build import load_scene
        from game.headless import HeadlessRenderer

        self.scene = load_scene(job.scenes[k])
        spec = self.scene.spec
        self.config: DatasetConfig = load_config(Path(job.config) if job.config else None, spec)
        self.identity = json.loads(job.identities[k])
        self.renderer = HeadlessRenderer(self.scene, job.width, job.height, job.samples, job.mode)
        mesh = self.scene.mesh
        self.frame = HeadFrame.of(mesh, spec.landmarks, spec.path.name)
        objects = spec.select if spec.select is not None else [g.part for g in mesh.groups]
        curves = load_curves()
        placed = all(isinstance(spec.landmarks.get(n), tuple) for n in needed_landmarks(curves))
        # a scene without mimika's landmark names still makes images, masks and AU labels, without the 68 points
        self.landmarks = locate(curves, mesh, self.frame, objects) if placed else None
        classes = vertex_classes(self.config.classes, mesh, self.frame)
        from engine.gl.passes import LabelPass  # after HeadlessRenderer chose headless GL

        self.labels = LabelPass(self.renderer.gl, classes, job.width, job.height)
        self.state = self.renderer.app.get(DeformState)

    def close(self) -> None:
        self.labels.delete()
        self.renderer.close()


class DatasetWorker:
    def __init__(self, job: Job) -> None:
        self.job = job
        self.head: Head | None = None
        self.head_index = -1
        self.writer = ThreadPoolExecutor(max_workers=1, thread_name_prefix="mimika-write")
        self.pending: list[Future] = []
        out = Path(job.out)
        for folder in (IMAGES, MASKS, LABEL_FILES, *job.passes):
            (out / folder).mkdir(parents=True, exist_ok=True)

    def _head(self, k: int) -> Head:
        if self.head_index != k:
            if self.head is not None:
                self.head.close()
            self.head, self.head_index = None, -1  # a head that fails to load leaves none half-made
            self.head, self.head_index = Head(self.job, k), k
        assert self.head is not None
        return self.head

    def render(self, indices: list[int]) -> list[int]:
        try:
            for index in indices:
                files = self.render_one(index)
                for f in [f for f in self.pending if f.done()]:
                    f.result()  # a failed write stops the chunk now
                    self.pending.remove(f)
                while len(self.pending) >= 2:  # keep at most two images' files in memory
                    self.pending.pop(0).result()
                self.pending.append(self.writer.submit(_write_all, files))
        finally:
            for f in self.pending:
                f.result()  # raises what a write raised; a chunk is done only when its files are on disk
            self.pending = []
        return indices

    def render_one(self, index: int) -> list[tuple[Path, Any, str]]:
        """Render image ``index`` and its labels; returns what to write (path, data or a function making it,
        encoding), the image last."""
        from engine.deform.evaluate import evaluate, evaluate_positions

        job = self.job
        head = self._head(job.identity_of(index))
        r = head.renderer
        s = sample(head.config, head.scene.spec.facs, job.seed, index, len(job.photos))
        size = (job.width, job.height)
        r.set_face(s.contractions)
        r.set_view(s.view["yaw"], s.view["pitch"], s.view["distance"],
                   backdrop.clear_colour(s.backdrop, job.photos, size), s.view["roll"])
        colour = r.render()
        cam = r.camera
        view, projection = cam.view(), cam.projection(job.width / job.height)
        k = intrinsics(cam.fov, job.width, job.height)
        state = head.state
        # the mesh as the shader deformed it, from its numpy twin: for the label pass and the 68 points
        rest = head.scene.mesh.rest
        if "normals" in job.passes:
            deformed, deformed_normals = evaluate(rest, head.scene.mesh.normals, state.influence, state.contractions)
        else:
            deformed = evaluate_positions(rest, state.influence, state.contractions)
        head.labels.draw(view, projection, deformed)
        classes = head.labels.read_classes()
        distance = linear_depth(head.labels.read_depth(), projection)
        behind = backdrop.pixels(s.backdrop, job.photos, size)
        name = image_name(index, job.suffix)
        stem = f"{index:06d}"
        label = s.label(f"{IMAGES}/{name}")
        label.update({"landmarks_2d": None, "landmarks_3d": None})
        if head.landmarks is not None:  # the 68 points ride on the deformed skin; depth-tested
            cam_points = to_camera(view, deformed[head.landmarks])
            uv = project(cam_points, k)
            seen = visible(uv, cam_points, distance, head.frame.cm(VISIBILITY_CM))
            label["landmarks_2d"] = [[round(float(x), 3), round(float(y), 3), int(v)]
                                     for (x, y), v in zip(uv, seen, strict=True)]
            label["landmarks_3d"] = [[round(float(c), 5) for c in p] for p in cam_points]
        label.update({
            "identity": head.identity,
            "pose": pose(view, head.scene.mesh.frame, cam.yaw, cam.pitch, cam.roll),
            "intrinsics": {key: (round(v, 4) if isinstance(v, float) else v) for key, v in k.items()},
            "mask": f"{MASKS}/{stem}.png",
            "bbox": _bbox(classes),
        })
        out = Path(job.out)
        files: list[tuple[Path, Any, str]] = [(out / MASKS / f"{stem}.png", classes, "L")]
        if "depth" in job.passes:
            scale = head.scene.mesh.size * DEPTH_SCALE
            counts = np.where(np.isfinite(distance), np.clip(np.round(distance / scale), 1, 65535), 0)
            files.append((out / DEPTH / f"{stem}.png", counts.astype(np.uint16), "I;16"))
            label["depth"] = {"path": f"{DEPTH}/{stem}.png", "scale": scale}
        if "normals" in job.passes:
            head.labels.draw(view, projection, deformed, deformed_normals)
            files.append((out / NORMALS / f"{stem}.png", head.labels.read_normals(), "RGB"))
            label["normals"] = f"{NORMALS}/{stem}.png"
        files.append((out / LABEL_FILES / f"{stem}.json", json.dumps(label, sort_keys=True), "json"))
        # shading, like encoding, runs on the writer thread while the next image renders
        files.append((out / IMAGES / name, lambda: shade(colour, s, classes, behind), job.suffix))
        return files

    def close(self) -> None:
        self.writer.shutdown(wait=True)
        if self.head is not None:
            self.head.close()


def _bbox(classes: np.ndarray) -> list[int]:
    """[x, y, width, height] of the pixels that are not background (COCO's box)."""
    rows = np.flatnonzero(classes.any(axis=1))
    cols = np.flatnonzero(classes.any(axis=0))
    if not len(rows):
        return [0, 0, 0, 0]
    return [int(cols[0]), int(rows[0]), int(cols[-1] - cols[0] + 1), int(rows[-1] - rows[0] + 1)]


def _write_all(files: list[tuple[Path, Any, str]]) -> None:
    for path, data, how in files:
        if callable(data):
            data = data()
        if how == "json":
            blob = (data + "\n").encode("utf-8")
        elif how in (".png", ".jpg"):
            blob = encode(data, how)
        else:
            buf = io.BytesIO()  # classes (L), depth (16-bit) or normals (RGB)
            Image.fromarray(data).save(buf, format="PNG", compress_level=1)
            blob = buf.getvalue()
        atomic_write_bytes(path, blob)


# -- local process pool: one worker per process, made by the pool's initializer ---------------------------------

_WORKER: DatasetWorker | None = None


def init_process(job: Job) -> None:
    global _WORKER
    _WORKER = DatasetWorker(job)


def render_in_process(indices: list[int]) -> list[int]:
    assert _WORKER is not None, "init_process was not run in this process"
    return _WORKER.render(indices)
