"""Rendering a timeline and/or a turntable to frames, and writing them as a PNG sequence, GIF or MP4.

The frame loop (``animation_frames``) is shared by every output: it drives the render command's own app (so
plugins, --expression, --au and --set apply) into one reused framebuffer, yielding RGBA frames one at a time.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import tempfile
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image

from engine.core.errors import UsageError
from engine.core.yamlio import atomic_write_bytes
from engine.ecs.app import App, System
from engine.face.animation import Timeline
from game.options import check_output, check_pattern, parse_number

CLIP_SUFFIXES = (".gif", ".mp4")
TURNTABLE_SECONDS = 4.0  # one turn, when there is no timeline to set the length


@dataclass
class Shot:
    """What to film: a timeline (or one still face), optionally while the camera turns once around the head."""

    timeline: Timeline | None
    fps: float
    turntable: bool

    @property
    def frame_count(self) -> int:
        if self.timeline is not None:
            return int(math.floor(self.timeline.duration * self.fps + 1e-9)) + 1
        return max(int(round(TURNTABLE_SECONDS * self.fps)), 1)

    def poses(self) -> Iterator[tuple[int, dict[str, float], float]]:
        """(frame, animated contractions, yaw offset in degrees). A turntable never repeats its first view."""
        n = self.frame_count
        for i in range(n):
            values = self.timeline.sample(i / self.fps) if self.timeline is not None else {}
            yield i, values, (360.0 * i / n if self.turntable else 0.0)


def animation_frames(app, shot: Shot, size: tuple[int, int], samples: int,
                     base_pose: Callable[[], object] = lambda: None) -> Iterator[np.ndarray]:
    """RGBA frames of ``app`` (a running app with GL systems). ``base_pose`` sets the still part of the face
    (command-line expression, AUs, --set) before each frame's animated contractions are applied on top."""
    from engine.ecs.components import Viewport
    from engine.ecs.world import camera, set_contraction
    from engine.gl.framebuffer import Offscreen
    from engine.gl.offscreen import render_into

    cam = camera()
    yaw0 = cam.yaw
    target = Offscreen(*size, samples=samples)
    app.insert(Viewport(*size))
    try:
        for _, values, yaw in shot.poses():
            base_pose()
            for name, value in values.items():
                set_contraction(name, value)
            cam.yaw = yaw0 + yaw
            render_into(app, target, 1 / shot.fps)
            yield target.read()
    finally:
        target.delete()


def write_pattern(frames: Iterable[np.ndarray], pattern: str) -> list[Path]:
    """``frames/f_%04d.png`` → one image per frame, each written atomically."""
    from game.screenshots import encode

    written = []
    for i, frame in enumerate(frames):
        path = Path(pattern % i)
        atomic_write_bytes(path, encode(frame, path.suffix))
        written.append(path)
    return written


def write_gif(frames: Iterable[np.ndarray], out: Path, fps: float) -> int:
    """An endlessly looping GIF; one shared palette keeps skin tones from flickering between frames."""
    images = [Image.fromarray(np.ascontiguousarray(f[..., :3])) for f in frames]
    if not images:
        return 0
    palette = images[len(images) // 2].quantize(colors=255, method=Image.Quantize.MEDIANCUT)
    quantized = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in images]
    buf = io.BytesIO()
    quantized[0].save(buf, format="GIF", save_all=True, append_images=quantized[1:], loop=0,
                      duration=int(round(1000.0 / fps)), optimize=False, disposal=1)
    atomic_write_bytes(out, buf.getvalue())
    return len(images)


def write_mp4(frames: Iterable[np.ndarray], out: Path, fps: float, size: tuple[int, int]) -> int:
    """H.264 through imageio-ffmpeg's bundled ffmpeg, into a temporary file renamed at the end (atomic)."""
    try:
        import imageio_ffmpeg
    except ImportError:
        raise UsageError("MP4 output needs imageio-ffmpeg: pip install 'mimika[video]' (or write a .gif)",
                         "--out") from None

    width, height = size[0] - size[0] % 2, size[1] - size[1] % 2  # yuv420p needs even sizes: drop a row/column
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".mp4", dir=out.parent)
    os.close(fd)
    count = 0
    try:
        writer = imageio_ffmpeg.write_frames(tmp, (width, height), fps=fps, codec="libx264", pix_fmt_out="yuv420p",
                                             quality=7, macro_block_size=2, ffmpeg_log_level="error")
        writer.send(None)
        for frame in frames:
            writer.send(np.ascontiguousarray(frame[:height, :width, :3]))
            count += 1
        writer.close()
        os.replace(tmp, out)
    finally:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
    return count


def render_clip(app, shot: Shot, out: str, size: tuple[int, int], samples: int,
                base_pose: Callable[[], object] = lambda: None) -> str:
    """Render ``shot`` to a .gif, .mp4 or printf-style image pattern; returns a one-line summary for the CLI."""
    frames = animation_frames(app, shot, size, samples, base_pose)
    path = Path(out)
    suffix = path.suffix.lower()
    try:
        if suffix == ".gif":
            n = write_gif(frames, path, shot.fps)
            return f"wrote {path} ({n} frames, {path.stat().st_size / 1e6:.2f} MB)"
        if suffix == ".mp4":
            n = write_mp4(frames, path, shot.fps, size)
            return f"wrote {path} ({n} frames at {shot.fps:g} fps)"
        paths = write_pattern(frames, out)
    except OSError as exc:
        raise UsageError(f"cannot write '{out}': {exc.strerror or exc}", "--out") from None
    return f"wrote {len(paths)} frames {paths[0]} … {paths[-1]}"


def check_clip(args, out: Path, clip: bool) -> None:
    """Option checks of ``render`` for a clip (.gif/.mp4) or a turntable, before any scene is loaded."""
    if clip:
        check_output(out, "--out", CLIP_SUFFIXES)
    else:
        check_pattern(args.out)
    if args.fps is not None:
        parse_number(args.fps, "--fps", 1, 120)
    if args.animate is not None and not Path(args.animate).is_file():
        raise UsageError(f"file '{args.animate}' not found", "--animate")
    if clip and args.animate is None and not args.turntable:
        raise UsageError("a .gif or .mp4 needs --animate TIMELINE.yaml or --turntable", "--out")


def render_command_clip(app, args, size: tuple[int, int], base_pose: Callable[[], object]) -> str:
    from engine.ecs.components import SceneState

    facs = app.get(SceneState).scene.spec.facs
    timeline = Timeline.load(args.animate, facs) if args.animate is not None else None
    fps = (parse_number(args.fps, "--fps", 1, 120) if args.fps is not None
           else timeline.fps if timeline is not None else 30.0)
    return render_clip(app, Shot(timeline, fps, args.turntable), args.out, size, args.samples, base_pose)


class TimelinePlayer(System):
    """Plays a timeline in a running app, looping (``mimika edit --animate``): every frame sets the contractions
    the timeline animates; keys and presets still drive the rest."""

    name = "timeline"
    after = ("input",)
    before = ("selection",)

    def __init__(self, timeline: Timeline) -> None:
        self.timeline = timeline
        self.t = 0.0

    def update(self, app: App, dt: float) -> None:
        from engine.ecs.world import set_contraction

        self.t += dt
        length = self.timeline.duration
        for name, value in self.timeline.sample(self.t % length if length > 0 else 0.0).items():
            set_contraction(name, value)

