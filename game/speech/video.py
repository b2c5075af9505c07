"""Putting the sound into the clip: the rendered MP4 and the WAV muxed by imageio-ffmpeg's bundled ffmpeg."""

from __future__ import annotations

import contextlib
import os
import subprocess
import tempfile
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from engine.core.errors import UsageError
from engine.core.yamlio import default_file_mode
from game.speech.audio import write_wav


def ffmpeg() -> str:
    try:
        import imageio_ffmpeg
    except ImportError:
        raise UsageError("MP4 output needs imageio-ffmpeg: pip install 'mimika[video]' (or write PNG frames)",
                         "--out") from None
    return imageio_ffmpeg.get_ffmpeg_exe()


def write_talking_mp4(frames: Iterable[np.ndarray], out: Path, fps: float, size: tuple[int, int],
                      samples: np.ndarray, rate: int) -> int:
    """H.264 video with an AAC sound track; written beside ``out`` and renamed into place (atomic)."""
    from game.animate import write_mp4

    exe = ffmpeg()
    folder = out.parent if str(out.parent) else Path(".")
    with tempfile.TemporaryDirectory(prefix=".mimika-say-", dir=folder) as tmp:
        video, wav, muxed = Path(tmp) / "video.mp4", Path(tmp) / "speech.wav", Path(tmp) / "talk.mp4"
        count = write_mp4(frames, video, fps, size)
        write_wav(wav, samples, rate)
        cmd = [exe, "-v", "error", "-y", "-i", str(video), "-i", str(wav), "-map", "0:v:0", "-map", "1:a:0",
               "-c:v", "copy", "-c:a", "aac", "-b:a", "128k", str(muxed)]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise UsageError(f"ffmpeg could not add the sound: {done.stderr.strip()[-300:]}", "--out")
        with contextlib.suppress(OSError):
            os.chmod(muxed, default_file_mode())  # the temporary folder's files are private
        os.replace(muxed, out)
    return count


def audio_streams(path: Path) -> list[str]:
    """The 'Stream … Audio: …' lines ffmpeg reports for a file (to check a clip has sound)."""
    done = subprocess.run([ffmpeg(), "-hide_banner", "-i", str(path)], capture_output=True, text=True)
    return [line.strip() for line in done.stderr.splitlines() if "Stream" in line and "Audio" in line]
