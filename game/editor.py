"""The editor window: the scene's systems drive a pyglet window; keys contract the face, the mouse moves the
camera, P saves a screenshot rendered offscreen at the window's size."""

from __future__ import annotations

import time
from pathlib import Path

from engine.scene import Scene


def run_editor(scene: Scene, width: int, height: int, screenshot_dir: Path, frames: int = 0) -> int:
    from engine.gl.context import use_headless

    use_headless(False)
    editor = Editor(scene, width, height, screenshot_dir, frames)
    return editor.run()


class Editor:
    def __init__(self, scene: Scene, width: int, height: int, screenshot_dir: Path, frames: int) -> None:
        import pyglet
        from pyglet.window import key, mouse

        from engine.components import KeyState, RenderSettings, Viewport
        from engine.gl.context import create_window
        from engine.gl.systems import add_gl_systems
        from engine.runtime import make_app
        from game.hud import Hud

        self.pyglet, self.key, self.mouse = pyglet, key, mouse
        self.scene = scene
        self.window = create_window(width, height, caption=f"mimika — {scene.spec.path.name}")
        self.app = make_app(scene)
        self.renderer = add_gl_systems(self.app)
        self.keys = self.app.get(KeyState)
        self.settings = self.app.get(RenderSettings)
        self.viewport = Viewport(*self.window.get_framebuffer_size())
        self.app.insert(self.viewport)
        self.hud = Hud(self.window)
        self.screenshot_dir = screenshot_dir
        self.quit_after = frames
        self.frame = 0
        self.last = time.perf_counter()
        self.fps = 0.0
        self.want_screenshot = False
        self.window.push_handlers(self)

    # -- frame -----------------------------------------------------------------------------------------------
    def on_draw(self) -> None:
        from pyglet import gl

        from engine.systems import deformers

        now = time.perf_counter()
        dt = min(now - self.last, 0.1)  # a stall (window drag, breakpoint) must not jump the face
        self.last = now
        self.fps = 0.9 * self.fps + 0.1 * (1.0 / dt) if dt > 0 else self.fps
        self.viewport.width, self.viewport.height = self.window.get_framebuffer_size()
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        gl.glViewport(0, 0, self.viewport.width, self.viewport.height)
        self.app.step(dt)
        if self.want_screenshot:
            self.want_screenshot = False
            self._screenshot()
        gl.glViewport(0, 0, self.viewport.width, self.viewport.height)
        gl.glDisable(gl.GL_DEPTH_TEST)
        from engine.world import contraction

        items = [(d.spec, contraction(d.spec.name).value) for d in deformers()]
        self.hud.update(items, self.fps, self.settings.mode, self.settings.show_zones, self.app.messages)
        self.hud.draw()
        self.frame += 1
        if self.quit_after and self.frame == self.quit_after:
            # Closing inside on_draw would change pyglet's window set while it iterates over it.
            self.pyglet.clock.schedule_once(lambda _dt: self.window.close(), 0)

    def _screenshot(self) -> None:
        from engine.runtime import render_offscreen
        from game.screenshots import save_screenshot

        pixels = render_offscreen(self.app, self.viewport.width, self.viewport.height, frames=1, dt=0.0)
        try:
            path = save_screenshot(pixels, self.screenshot_dir)
            self.app.report(f"saved {path}")
        except OSError as exc:
            self.app.report(f"screenshot not saved: {exc.strerror or exc} ({self.screenshot_dir})")

    # -- keyboard --------------------------------------------------------------------------------------------
    def _name(self, symbol: int) -> str:
        name = self.key.symbol_string(symbol)
        return name[1:] if name.startswith("_") and name[1:].isdigit() else name

    def on_key_press(self, symbol: int, modifiers: int):
        from engine.world import camera, reset

        name = self._name(symbol)
        self.keys.held.add(name)
        if name == "X":
            reset()
        elif name == "P":
            self.want_screenshot = True
        elif name == "C":
            self.settings.mode = "wireframe"
        elif name == "V":
            self.settings.mode = "textured"
        elif name == "B":
            self.settings.mode = "clay"
        elif name == "N":
            self.settings.show_zones = True
        elif name == "M":
            self.settings.show_zones = False
        elif name == "H":
            self.hud.visible = not self.hud.visible
        elif name == "HOME":
            camera().reset()
        elif symbol == self.key.ESCAPE:
            self.pyglet.clock.schedule_once(lambda _dt: self.window.close(), 0)
        return self.pyglet.event.EVENT_HANDLED

    def on_key_release(self, symbol: int, modifiers: int):
        self.keys.held.discard(self._name(symbol))
        return self.pyglet.event.EVENT_HANDLED

    def on_deactivate(self) -> None:
        self.keys.held.clear()  # a key released while another window had focus must not stay held

    # -- mouse -----------------------------------------------------------------------------------------------
    def on_mouse_drag(self, x: int, y: int, dx: int, dy: int, buttons: int, modifiers: int) -> None:
        from engine.world import camera

        cam = camera()
        if buttons & self.mouse.LEFT:
            cam.rotate(dx, dy)
        elif buttons & self.mouse.RIGHT:
            cam.zoom(dy / 20.0)
        elif buttons & self.mouse.MIDDLE:
            cam.pan(dx, dy, self.window.height)

    def on_mouse_scroll(self, x: int, y: int, scroll_x: float, scroll_y: float) -> None:
        from engine.world import camera

        camera().zoom(scroll_y)

    def on_close(self) -> None:
        self.app.stop()

    def run(self) -> int:
        start = time.perf_counter()
        self.pyglet.app.run(1 / 60)
        elapsed = time.perf_counter() - start
        print(f"frames: {self.frame}, mean fps: {self.frame / elapsed if elapsed > 0 else 0.0:.1f}")
        return 0
