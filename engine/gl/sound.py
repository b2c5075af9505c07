"""Playing a sound (the editor's speech) through pyglet.media, which lives with the rest of pyglet here.

pyglet.media imports pyglet.gl, which opens a shadow window on first import: a process that has no GL yet (a
plugin driven without a window) stays silent rather than open a display. Without a sound device pyglet plays
silently; the caller's clock goes on either way.
"""

from __future__ import annotations

import io
import sys


def play_wav(wav: bytes) -> object | None:
    """Start playing a WAV held in memory; returns the player (keep it referenced), None where no audio works."""
    if "pyglet.gl" not in sys.modules:
        return None
    try:
        import pyglet.media

        source = pyglet.media.load("speech.wav", file=io.BytesIO(wav), streaming=False)
        return source.play()
    except Exception:  # noqa: BLE001 - no driver, no device, an unreadable stream: the face speaks silently
        return None
