"""One headless GL context, app and framebuffer that render many faces: animations, turntables, dataset workers.

``engine.gl.offscreen.render_offscreen`` makes a framebuffer per call; rendering thousands of frames, this keeps one
and only changes contractions and the camera between frames (the influence is uploaded once).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from contextlib import contextmanager

import numpy as np

from engine.ecs.app import App
from engine.scene.build import Scene


@contextmanager
def command_app(scene: Scene, trust: bool, plugins: bool) -> Iterator[App]:
    """The app a one-shot command (``render``, ``say``) renders with: a hidden EGL context, GL systems and the
    scene's plugins; the context closes on the way out, whatever happens."""
    from engine.gl.context import use_headless

    use_headless(True)
    from engine.ecs.plugins import add_plugins
    from engine.ecs.runtime import make_app
    from engine.gl.context import create_window
    from engine.gl.systems import add_gl_systems

    window = create_window(16, 16, visible=False, samples=0)
    try:
        app = make_app(scene)
        add_gl_systems(app)
        add_plugins(app, scene.spec.path, scene.spec.systems, trust=trust, entry_points=plugins)
        yield app
    finally:
        window.close()


class HeadlessRenderer:
    """Owns a hidden EGL context: create it in the process (or Ray actor) that renders, never before a fork.
    ``switch`` puts another scene in the same context, keeping the framebuffer and the compiled programs."""

    def __init__(self, scene: Scene, width: int, height: int, samples: int = 4, mode: str = "textured") -> None:
        from engine.gl.context import use_headless

        use_headless(True)
        from engine.gl.context import create_window
        from engine.gl.framebuffer import Offscreen
        from engine.gl.program import ProgramCache

        self.window = create_window(16, 16, visible=False, samples=0)
        self.programs = ProgramCache()
        self.size = (width, height)
        self.mode = mode
        self.target = Offscreen(width, height, samples=samples)
        self._load(scene)

    def _load(self, scene: Scene) -> None:
        from engine.ecs.components import RenderSettings, Viewport
        from engine.ecs.runtime import make_app
        from engine.ecs.world import camera
        from engine.gl.systems import add_gl_systems

        self.scene = scene
        self.app = make_app(scene)
        self.gl = add_gl_systems(self.app, self.programs)  # the Renderer: label passes draw its mesh
        self.app.insert(Viewport(*self.size))
        self.settings = self.app.get(RenderSettings)
        self.settings.mode = self.mode
        self.camera = camera()
        self.home = (self.camera.yaw, self.camera.pitch, self.camera.distance)
        self.default_background = self.settings.background

    def switch(self, scene: Scene) -> None:
        """Render ``scene`` from now on: its mesh, textures and deformers replace the last one's, in the same
        context and framebuffer; the view and face start from the new scene's own."""
        self.app.stop()
        self.gl.delete()
        self._load(scene)

    def set_face(self, values: Mapping[str, float]) -> None:
        """Contractions from neutral (deformers not named go to 0); each is clamped to its range."""
        from engine.ecs.world import reset, set_contractions

        self.app.activate()
        reset()
        set_contractions(values)

    def set_view(self, yaw: float | None = None, pitch: float | None = None, distance: float | None = None,
                 background: tuple[float, float, float] | None = None, roll: float = 0.0) -> None:
        """Camera relative to the scene's own view: yaw/pitch in degrees added to it, distance as a factor,
        roll in degrees about the viewing axis."""
        y0, p0, d0 = self.home
        self.camera.yaw = y0 + (yaw or 0.0)
        self.camera.pitch = max(-89.0, min(89.0, p0 + (pitch or 0.0)))
        self.camera.distance = d0 * (distance if distance is not None else 1.0)
        self.camera.roll = roll
        self.settings.background = background if background is not None else self.default_background

    def render(self) -> np.ndarray:
        """RGBA (H, W, 4) uint8 of the current face and view."""
        from engine.gl.offscreen import render_into

        render_into(self.app, self.target)
        return self.target.read()

    def close(self) -> None:
        self.target.delete()
        self.app.stop()
        self.gl.delete()
        self.programs.delete()
        self.window.close()

    def __enter__(self) -> HeadlessRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
