"""Assembling an app from a scene, and rendering it offscreen — shared by the editor, the CLI and tests."""

from __future__ import annotations

import numpy as np

from engine.components import Viewport
from engine.ecs import App
from engine.scene import Scene
from engine.systems import InputSystem, SelectionSystem
from engine.world import populate


def make_app(scene: Scene) -> App:
    """An app with the scene's entities and the CPU systems (input, selection); GL systems come separately."""
    app = App()
    populate(app, scene)
    app.add_system(InputSystem())
    app.add_system(SelectionSystem())
    return app


def render_offscreen(app: App, width: int, height: int, frames: int = 1, dt: float = 1 / 60,
                     samples: int = 4) -> np.ndarray:
    """Run the app's systems for ``frames`` frames into a fixed-size framebuffer; return RGBA (H, W, 4)."""
    from pyglet import gl

    from engine.gl.framebuffer import Offscreen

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
