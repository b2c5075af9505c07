"""WAV files in and out (16-bit PCM, mono or stereo mixed down), resampling and the loudness envelope."""

from __future__ import annotations

import io
import wave
from pathlib import Path

import numpy as np

from engine.core.errors import UsageError
from engine.core.yamlio import atomic_write_bytes


def read_wav(path: Path, option: str = "--audio") -> tuple[np.ndarray, int]:
    """int16 mono samples and the sample rate; anything but a readable 8/16/32-bit PCM WAV is refused."""
    if not path.is_file():
        raise UsageError(f"file '{path}' not found", option)
    try:
        with wave.open(str(path), "rb") as f:
            width, channels, rate, count = f.getsampwidth(), f.getnchannels(), f.getframerate(), f.getnframes()
            raw = f.readframes(count)
    except (wave.Error, EOFError, OSError) as exc:
        raise UsageError(f"'{path}' is not a PCM WAV file ({exc}); convert it, e.g. "
                         "ffmpeg -i IN -ac 1 -ar 16000 OUT.wav", option) from None
    if width not in (1, 2, 4):
        raise UsageError(f"'{path}': {8 * width}-bit samples are not supported (8, 16 or 32-bit PCM)", option)
    data = np.frombuffer(raw, dtype={1: np.uint8, 2: np.int16, 4: np.int32}[width]).astype(np.float64)
    if width == 1:
        data = (data - 128.0) * 256.0
    elif width == 4:
        data /= 65536.0
    data = data[: len(data) - len(data) % channels].reshape(-1, channels).mean(axis=1)
    if len(data) < rate // 10:
        raise UsageError(f"'{path}' holds {len(data) / max(rate, 1):.3f} s of sound; speech needs at least 0.1 s",
                         option)
    return np.clip(data, -32768, 32767).astype(np.int16), rate


def wav_bytes(samples: np.ndarray, rate: int) -> bytes:
    buf = io.BytesIO()
    with wave.open(buf, "wb") as f:
        f.setnchannels(1)
        f.setsampwidth(2)
        f.setframerate(rate)
        f.writeframes(np.ascontiguousarray(samples, dtype=np.int16).tobytes())
    return buf.getvalue()


def write_wav(path: Path, samples: np.ndarray, rate: int) -> None:
    atomic_write_bytes(path, wav_bytes(samples, rate))


def resample(samples: np.ndarray, rate: int, target: int) -> np.ndarray:
    """int16 samples at ``target`` Hz (polyphase, so no aliasing into the recogniser's band)."""
    if rate == target:
        return samples
    from math import gcd

    from scipy.signal import resample_poly

    g = gcd(rate, target)
    out = resample_poly(samples.astype(np.float64), target // g, rate // g)
    return np.clip(out, -32768, 32767).astype(np.int16)


def envelope(samples: np.ndarray, rate: int, times: np.ndarray, window: float = 0.03) -> np.ndarray:
    """RMS loudness around each time (seconds), normalised to the loudest."""
    x = samples.astype(np.float64)
    half = max(int(window * rate / 2), 1)
    out = np.zeros(len(times))
    for i, t in enumerate(times):
        c = int(t * rate)
        seg = x[max(c - half, 0): c + half]
        out[i] = np.sqrt(np.mean(seg * seg)) if len(seg) else 0.0
    return out / max(out.max(), 1e-9)
