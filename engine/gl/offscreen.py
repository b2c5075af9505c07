"""Rendering an app offscreen: its systems run into a fixed-size framebuffer and the pixels come back."""

from __future__ import annotations

import numpy as np
from pyglet import gl

from engine.ecs.app import App
from engine.ecs.components import Viewport
from engine.gl.framebuffer import Offscreen


def render_offscreen(app: App, width: int, height: int, frames: int = 1, dt: float = 1 / 60,
                     samples: int = 4) -> np.ndarray:
    """Run the app's systems for ``frames`` frames into a new framebuffer; return RGBA (H, W, 4)."""
    target = Offscreen(width, height, samples=samples)
    app.insert(Viewport(width, height))
    try:
        for _ in range(max(frames, 1)):
            target.bind()
            app.step(dt)
        gl.glFinish()
        return target.read()
    finally:
        target.delete()


def render_into(app: App, target: Offscreen, dt: float = 1 / 60) -> None:
    """One step of the app's systems into ``target``, finished (the pixels can be read)."""
    target.bind()
    app.step(dt)
    gl.glFinish()
