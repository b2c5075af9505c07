"""The render task of a dataset, the same for local processes and Ray actors: indices in, files out.

Each worker owns one headless GL context with one framebuffer that takes colour, class ids and depth from one
draw (a HeadlessRenderer drawing into a ClassTarget; a LabelPass too for ``--passes normals``), created where it
runs — in the child process or actor, never inherited through fork — and renders sample after sample by changing
contractions and camera only. Images of one identity come in one chunk, so a worker loads each head once per
chunk. PNG/JPEG encoding and writing run on a second thread while the next image renders. Per image it writes,
each atomically and the image last (an image that exists is complete, with all its files): ``masks/N.png``,
``labels/N.json`` (the label line), the optional ``depth/N.png`` and ``normals/N.png``, then ``images/N.png``.
"""

from __future__ import annotations

import functools
import io
import json
import math
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from PIL import Image

from engine.core.cache import cache_beside, cached, key_of, source_digest
from engine.core.yamlio import atomic_write_bytes
from engine.geometry import mesh as mesh_module
from engine.geometry.shapes import Shape
from engine.gl.lights import DEFAULT_LIGHTS
from game.dataset import backdrop, headpoints, landmarks68, lights
from game.dataset import classes as classes_module
from game.dataset.classes import vertex_classes
from game.dataset.headpoints import HeadFrame
from game.dataset.landmarks68 import Curve, load_curves, locate, needed_landmarks
from game.dataset.png import encode_png
from game.dataset.projection import intrinsics, linear_depth, linear_depth_near, pose, project, to_camera, visible
from game.dataset.sampling import OCCLUDER_CLASS, DatasetConfig, Sample, load_config, sample

if TYPE_CHECKING:
    from engine.gl.lights import LightRig
    from engine.gl.passes import ClassTarget
    from engine.gl.renderer import Renderer
    from engine.scene.build import Scene
    from game.headless import HeadlessRenderer

IMAGES, MASKS, LABEL_FILES, DEPTH, NORMALS = "images", "masks", "labels", "depth", "normals"
_LABEL_MODULES = (landmarks68, classes_module, headpoints, mesh_module)  # the code head_labels' cache derives from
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
    wrinkles: bool = False  # True: the scenes' skin lines (--wrinkles); False: none, whatever the scenes say
    shadows: bool = False  # True: the key light casts shadows (--shadows), as in the editor
    occlusion: bool = False  # True: ambient occlusion (--occlusion), as in the editor

    def identity_of(self, index: int) -> int:
        return index % len(self.scenes)


def image_name(index: int, suffix: str) -> str:
    return f"{index:06d}{suffix}"


def gains(s: Sample) -> tuple[np.ndarray, np.ndarray]:
    """The sample's per-channel gains as a camera applies them, (backdrop, head): exposure and white balance on
    the whole frame, and on the head the colour of the light too."""
    gain = s.light["exposure"] * np.asarray(s.light["white_balance"], dtype=np.float32)
    kelvin = s.light.get("colour_temperature", 6500.0)
    lit = gain * backdrop.kelvin_gain(kelvin).astype(np.float32) if kelvin != 6500.0 else gain
    return gain, lit


def _tables(gain: np.ndarray) -> bytes:
    """Pillow's per-channel table (768 bytes) of the 8-bit levels times ``gain``, rounded and clipped."""
    levels = np.arange(256, dtype=np.float32)[:, None]
    return np.clip(levels * gain + 0.5, 0, 255).astype(np.uint8).T.tobytes()


def composite(colour: np.ndarray, classes: np.ndarray, behind: np.ndarray | None, gain: np.ndarray) -> np.ndarray:
    """The finished image, (H, W, 3) uint8: the draw (already through the gains: the worker scales the lights,
    the clear colour and the occluders) with, where nothing was drawn (class 0), the 8-bit backdrop — a photo
    (H, W, 3) or a gradient column (H, 1, 3) — through the backdrop's gains. ``behind`` None: a flat backdrop,
    which the clear colour already is."""
    # Pillow, in C over whole rows: dropping alpha 0.5 ms a 512² frame (numpy's strided copy: 2.9), the table
    # and the masked paste faster than numpy's takes and masked copy over 3-byte pixels
    out = Image.fromarray(colour)
    out = out.convert("RGB") if out.mode != "RGB" else out
    if behind is None:
        return np.asarray(out)
    back = Image.fromarray(np.ascontiguousarray(behind)).point(_tables(gain))
    if back.size != out.size:  # the column, repeated across (nearest: each pixel a copy)
        back = back.resize(out.size, Image.Resampling.NEAREST)
    # a 0/255 mask: Pillow's blend is exact at both ends, so each pixel is one or the other
    out.paste(back, (0, 0), Image.fromarray(np.multiply(classes == 0, 255, dtype=np.uint8)))
    return np.asarray(out)


def shade(pixels: np.ndarray, s: Sample, mask: np.ndarray | None = None,
          behind: np.ndarray | None = None) -> np.ndarray:
    """The numpy twin of the gains the dataset's draw applies (tests compare the two): a picture drawn without
    them (``pixels``, RGB or RGBA) with the backdrop behind the head, the light's colour on the head, then
    exposure and white balance over the whole frame, each as 256-entry tables (the same float32 arithmetic per
    value as multiplying the frame). The draw applies them before its colours are rounded to 8 bits, so the two
    differ by at most a level. Returns (H, W, 3) uint8."""
    gain, lit = gains(s)
    frame = Image.fromarray(np.ascontiguousarray(pixels))
    frame = frame.convert("RGB") if frame.mode != "RGB" else frame
    if mask is None:
        return np.asarray(frame.point(_tables(gain)))
    out = np.array(frame.point(_tables(lit)))
    back = frame.point(_tables(gain)) if behind is None else Image.fromarray(np.ascontiguousarray(behind)).point(
        _tables(gain))
    back_pixels = np.broadcast_to(np.asarray(back), out.shape)
    return np.where((mask == 0)[..., None], back_pixels, out)


def encode(pixels: np.ndarray, suffix: str) -> bytes:
    buf = io.BytesIO()
    if suffix == ".jpg":
        Image.fromarray(pixels).save(buf, format="JPEG", quality=92)
    else:
        return encode_png(pixels)  # one filter for every row, fast deflate: speed over a few % of size
    return buf.getvalue()


class Head:
    """One identity loaded in the worker's context: renderer (colour, mask and depth in one draw), the normals
    pass when asked, and where its 68 points are. ``renderer``: the last head's, switched to this one (its
    context, framebuffer and compiled programs kept: ≈ 0.1 s less per head than a new one)."""

    def __init__(self, job: Job, k: int, renderer: HeadlessRenderer | None = None) -> None:
        from engine.ecs.components import DeformState
        from engine.scene.build import load_scene
        from game.headless import HeadlessRenderer

        self.scene = load_scene(job.scenes[k])
        spec = self.scene.spec
        if not job.wrinkles:
            spec.wrinkles = replace(spec.wrinkles, enabled=False)
        self.config: DatasetConfig = load_config(Path(job.config) if job.config else None, spec)
        self.identity = json.loads(job.identities[k])
        if renderer is None:
            renderer = HeadlessRenderer(self.scene, job.width, job.height, job.samples, job.mode)
            from engine.gl.passes import ClassTarget  # after HeadlessRenderer chose headless GL

            # the colour draw writes the mask too (a second, integer attachment) and its depth buffer gives the
            # landmarks' visibility: no second draw of the head per image
            renderer.target.delete()
            renderer.target = ClassTarget(job.width, job.height, samples=job.samples)
        else:
            renderer.switch(self.scene)
        self.renderer = renderer
        self.frame = HeadFrame.of(self.scene.mesh, spec.landmarks, spec.path.name)
        self.landmarks, classes = head_labels(self.scene, self.config, self.frame)
        from engine.gl.passes import LabelPass, ShapePass

        self.renderer.gl.write_classes(classes)
        self.renderer.gl.blend_mipmaps = False  # ≈ 3.7 ms an image; docs/datasets.md, "Speed"
        self.renderer.settings.shadows = job.shadows
        self.renderer.settings.occlusion = job.occlusion
        self.normals = (LabelPass(self.renderer.gl, classes, job.width, job.height)
                        if "normals" in job.passes else None)
        names = self.config.class_names()
        self.occluder_class = names.index(OCCLUDER_CLASS) if OCCLUDER_CLASS in names else 0
        self.shapes = ShapePass() if self.occluder_class else None
        self.state = self.renderer.app.get(DeformState)

    @property
    def target(self) -> ClassTarget:
        return self.renderer.target  # type: ignore[return-value]

    def release(self) -> HeadlessRenderer:
        """This head's own GL parts freed; the renderer stays, for the next head."""
        if self.normals is not None:
            self.normals.delete()
        if self.shapes is not None:
            self.shapes.delete()
        return self.renderer

    def close(self) -> None:
        self.release().close()


@functools.cache
def _curves() -> list[Curve]:
    return load_curves()  # the same file for every head a worker loads


def head_labels(scene: Scene, config: DatasetConfig, frame: HeadFrame) -> tuple[np.ndarray | None, np.ndarray]:
    """Where the head's 68 points are (position indices; None for a scene without mimika's landmark names, which
    still makes images, masks and AU labels) and each render vertex's mask class: ≈ 30 ms a head, kept in the
    scene's cache under everything they derive from."""
    mesh, spec = scene.mesh, scene.spec
    objects = spec.select if spec.select is not None else [g.part for g in mesh.groups]
    curves = _curves()
    placed = all(isinstance(spec.landmarks.get(n), tuple) for n in needed_landmarks(curves))
    parts = sorted(mesh.part_positions.items())
    codes = [source_digest(m.__file__) for m in _LABEL_MODULES]
    key = key_of(b"dataset-head-1", *(code or "" for code in codes), repr(curves),
                 repr(config.classes), repr(sorted(frame.landmarks.items())), frame.axes, frame.units_per_cm,
                 repr(objects), placed, mesh.rest, mesh.vertex_pos, mesh.vertex_uv, repr([n for n, _ in parts]),
                 *[a for _, a in parts])

    def compute() -> dict[str, np.ndarray]:
        points = locate(curves, mesh, frame, objects) if placed else np.zeros(0, np.int64)
        return {"landmarks": points, "classes": vertex_classes(config.classes, mesh, frame)}

    found = cached(cache_beside(spec.path) if all(codes) else None, key, compute)
    return (found["landmarks"] if placed else None), found["classes"]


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
            renderer = self.head.release() if self.head is not None else None
            self.head, self.head_index = None, -1  # a head that fails to load leaves none half-made
            try:
                self.head, self.head_index = Head(self.job, k, renderer), k
            except BaseException:
                if renderer is not None:  # it may hold half of the failed head: the next starts afresh
                    renderer.close()
                raise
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
        from engine.deform.evaluate import evaluate_positions, evaluate_positions_at
        from engine.gl.offscreen import render_into

        job = self.job
        head = self._head(job.identity_of(index))
        r = head.renderer
        s = sample(head.config, head.scene.spec.facs, job.seed, index, len(job.photos))
        size = (job.width, job.height)
        r.set_face(s.contractions)
        back_gain, head_gain = gains(s)
        r.set_view(s.view["yaw"], s.view["pitch"], s.view["distance"],
                   exposed(backdrop.clear_colour(s.backdrop, job.photos, size), back_gain), s.view["roll"])
        cam = r.camera
        light_dirs = None
        rig = DEFAULT_LIGHTS
        if s.lights is not None:  # drawn about the face: into view space for the shader, camera space for the label
            light_dirs = lights.view_directions(s.lights, cam.view(), head.scene.mesh.frame)
            rig = lights.rig(s.lights, light_dirs)
        expose(r.gl, rig, head_gain)
        render_into(r.app, head.target)  # the head: colour, class ids and depth
        view, projection = cam.view(), cam.projection(job.width / job.height)
        k = intrinsics(cam.fov, job.width, job.height)
        state = head.state
        # the 68 points as the shader deformed them, from its numpy twin (only their rows: the mask and depth
        # came from the colour draw); the normals pass needs the whole mesh
        rest = head.scene.mesh.rest
        deformed = deformed_normals = points = None
        if head.normals is not None:  # the deformed triangles' normals, as the colour draw's (normals_tf.vert)
            deformed = evaluate_positions(rest, state.influence, state.contractions)
            deformed_normals = mesh_module.smooth_normals(deformed, head.scene.mesh.triangles)
        if head.landmarks is not None:
            points = (deformed[head.landmarks] if deformed is not None else
                      evaluate_positions_at(rest, state.influence, state.contractions, head.landmarks))
        if s.occluders and head.shapes is not None:  # drawn before the read: they hide what is behind them
            head.target.bind()
            head.shapes.draw(projection, occluder_shapes(s.occluders, view, points, head, head.occluder_class,
                                                         head_gain))
        colour = head.target.read()
        classes = head.target.read_classes()
        window_depth = head.target.read_depth()
        distance = linear_depth(window_depth, projection) if "depth" in job.passes else None
        behind = backdrop.pixels(s.backdrop, job.photos, size)
        name = image_name(index, job.suffix)
        stem = f"{index:06d}"
        label = s.label(f"{IMAGES}/{name}")
        label.update({"landmarks_2d": None, "landmarks_3d": None})
        if s.lights is not None and light_dirs is not None:
            label["lights"] = lights.label(s.lights, light_dirs)
        if points is not None:  # the 68 points ride on the deformed skin; depth-tested
            cam_points = to_camera(view, points)
            uv = project(cam_points, k)
            near = distance if distance is not None else linear_depth_near(window_depth, projection, uv)
            seen = visible(uv, cam_points, near, head.frame.cm(VISIBILITY_CM))
            if s.occluders:  # a point whose own pixel shows an occluder is behind it, however near its edge
                seen &= ~_on_class(uv, classes, head.occluder_class)
            label["landmarks_2d"] = [[round(float(x), 3), round(float(y), 3), int(v)]
                                     for (x, y), v in zip(uv, seen, strict=True)]
            label["landmarks_3d"] = [[round(float(c), 5) for c in p] for p in cam_points]
        label.update({
            "identity": head.identity,
            "pose": pose(view, head.scene.mesh.frame, cam.yaw, cam.pitch, cam.roll),
            "intrinsics": {key: (round(v, 4) if isinstance(v, float) else v) for key, v in k.items()},
            "mask": f"{MASKS}/{stem}.png",
            "bbox": _bbox(classes if not s.occluders else np.where(classes == head.occluder_class, 0, classes)),
        })
        out = Path(job.out)
        files: list[tuple[Path, Any, str]] = [(out / MASKS / f"{stem}.png", classes, "L")]
        if distance is not None:
            scale = head.scene.mesh.size * DEPTH_SCALE
            counts = np.where(np.isfinite(distance), np.clip(np.round(distance / scale), 1, 65535), 0)
            files.append((out / DEPTH / f"{stem}.png", counts.astype(np.uint16), "I;16"))
            label["depth"] = {"path": f"{DEPTH}/{stem}.png", "scale": scale}
        if head.normals is not None:
            head.normals.draw(view, projection, deformed, deformed_normals)
            files.append((out / NORMALS / f"{stem}.png", head.normals.read_normals(), "RGB"))
            label["normals"] = f"{NORMALS}/{stem}.png"
        files.append((out / LABEL_FILES / f"{stem}.json", json.dumps(label, sort_keys=True), "json"))
        # the backdrop, like encoding, goes in on the writer thread while the next image renders
        files.append((out / IMAGES / name, lambda: composite(colour, classes, behind, back_gain), job.suffix))
        return files

    def close(self) -> None:
        self.writer.shutdown(wait=True)
        if self.head is not None:
            self.head.close()


def occluder_shapes(occluders: list[dict[str, Any]], view: np.ndarray, points: np.ndarray | None, head: Head,
                    class_id: int, gain: np.ndarray) -> list[Shape]:
    """The sampled occluders (game.dataset.sampling) as view-space shapes: each over its one of the 68 points
    (deformed, ``points``; a scene without them: over the middle of the mesh, in front of it), moved toward the
    camera along the ray through that point, so it covers the point's pixel; their colours through the head's
    ``gain`` (they are in the light, in front of it)."""
    cm = head.frame.cm
    rest = head.scene.mesh.rest
    middle = 0.5 * (rest.min(axis=0) + rest.max(axis=0))
    shapes = []
    for o in occluders:
        anchor = points[o["point"]] if points is not None else middle
        at = view[:3, :3] @ anchor + view[:3, 3]
        if points is None:  # in front of the whole head
            at = at * (1.0 - 0.5 * head.scene.mesh.size / max(float(np.linalg.norm(at)), 1e-9))
        half = cm(o["size"])
        at[:2] += np.asarray(o["offset"]) * half
        at = at * (1.0 - cm(o["gap"]) / max(float(np.linalg.norm(at)), 1e-9))
        stripes = o["stripes"]
        shapes.append(Shape(o["shape"], (float(at[0]), float(at[1]), float(at[2])), math.radians(o["angle"]),
                            (half, half * o["aspect"]), exposed(o["colour"], gain),
                            exposed(stripes["colour"], gain) if stripes else None,
                            cm(stripes["period"]) if stripes else 1.0,
                            math.radians(stripes["angle"]) if stripes else 0.0, class_id))
    return shapes


def expose(renderer: Renderer, rig: LightRig, gain: np.ndarray) -> None:
    """Light the renderer's next draws with ``rig`` through the head's per-channel ``gain``: exposure and white
    balance in the draw itself, not over the read-back frame (2-4 ms less a 512² image; ``shade`` is the twin)."""
    from engine.gl.renderer import WIRE_COLOUR  # GL: imported once a context chose headless or windowed

    renderer.lights = rig.exposed(tuple(float(g) for g in gain))  # type: ignore[arg-type]
    renderer.wire_colour = (*exposed(WIRE_COLOUR[:3], gain), 1.0)


def exposed(colour: Any, gain: np.ndarray) -> tuple[float, float, float]:
    """An RGB colour in 0..1 through per-channel gains, clipped as the framebuffer clips it."""
    return tuple(min(float(c) * float(g), 1.0) for c, g in zip(colour, gain, strict=True))  # type: ignore[return-value]


def _on_class(uv: np.ndarray, classes: np.ndarray, class_id: int) -> np.ndarray:
    """Which pixel positions (N, 2) fall on a pixel of ``class_id`` (False outside the image)."""
    h, w = classes.shape
    xy = np.nan_to_num(uv, nan=-1.0, posinf=-1.0, neginf=-1.0)
    col, row = np.floor(xy[:, 0]).astype(int), np.floor(xy[:, 1]).astype(int)
    inside = (col >= 0) & (col < w) & (row >= 0) & (row < h)
    out = np.zeros(len(uv), dtype=bool)
    out[inside] = classes[row[inside], col[inside]] == class_id
    return out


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
        elif how == "L":  # the mask
            blob = encode_png(data)
        else:
            buf = io.BytesIO()  # depth (16-bit) or normals (RGB)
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
