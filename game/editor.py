"""The editor window: the scene's systems drive a window (engine.gl.window); keys contract the face, the mouse moves the
camera, P saves a screenshot rendered offscreen at the window's size, the scene file reloads on save."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from engine.core.errors import MimikaError
from engine.ecs.app import App
from engine.ecs.components import DeformState, KeyEvents, KeyState, RenderSettings, SceneState, Viewport
from engine.ecs.plugins import add_plugins
from engine.ecs.reload import ReloadStatus, SceneWatcher
from engine.ecs.runtime import make_app
from engine.ecs.world import apply_face, camera, contraction, deformers, reset
from engine.face.animation import Timeline
from engine.face.facs import EXPRESSION_PREFIX
from engine.face.save import save_expression
from engine.geometry.camera import OrbitCamera
from engine.scene.build import Scene
from game.keymap import reserved
from game.options import View


def run_editor(scene: Scene, width: int, height: int, screenshot_dir: Path, frames: int = 0,
               trust: bool = False, plugins: bool = True, faces_file: Path = Path("expressions.yaml"),
               view: View | None = None, timeline: Timeline | None = None, antialias: str = "auto",
               say: str | None = None) -> int:
    from engine.gl.context import use_headless

    use_headless(False)  # before anything imports pyglet.gl: a real window (GLX)
    editor = Editor(scene, width, height, screenshot_dir, frames, trust, plugins, faces_file, antialias)
    if timeline is not None:
        from game.animate import TimelinePlayer

        editor.app.add_system(TimelinePlayer(timeline))
        editor.animating = True
    if say is not None:  # F12 speaks the line (game.speech.player)
        from game.speech.player import SpeechPlayer

        player = SpeechPlayer(say)
        editor.app.add_system(player)
        editor.plugin_keys.update({k: f"{v} (speech)" for k, v in player.keys.items()})
        editor.animating = True  # redraw every frame: the face moves on the sound's clock
    if view is not None:
        view.apply(camera(), editor.app.get(RenderSettings))
    return editor.run()


class Editor:
    def __init__(self, scene: Scene, width: int, height: int, screenshot_dir: Path, frames: int,
                 trust: bool = False, plugins: bool = True, faces_file: Path = Path("expressions.yaml"),
                 antialias: str = "auto") -> None:
        from engine.gl import window as win
        from engine.gl.context import create_window
        from engine.gl.systems import add_gl_systems
        from game.hud import Hud
        from game.panel_view import PanelView
        from game.zone_draw_view import ZoneTool

        self.win = win
        self.window = create_window(width, height, caption=f"mimika — {scene.spec.path.name}", samples=0)
        self.app = make_app(scene)
        self.renderer = add_gl_systems(self.app)
        from engine.gl.framebuffer import WindowTarget

        self.target = WindowTarget(antialias)  # MSAA on a GPU, FXAA on a software renderer (docs/benchmarks.md)
        self.app.add_system(SceneWatcher(reserved()))
        add_plugins(self.app, scene.spec.path, scene.spec.systems, trust=trust, entry_points=plugins)
        self.plugin_keys = check_plugin_keys(self.app)
        self.keys = self.app.get(KeyState)
        self.events = self.app.get(KeyEvents)
        self.settings = self.app.get(RenderSettings)
        self.viewport = Viewport(*self.window.get_framebuffer_size())
        self.app.insert(self.viewport)
        self.hud = Hud(self.window)
        self.panel = PanelView(self.window, self.app)  # every zone, muscle, AU and expression (game.panel)
        self.zone_tool = ZoneTool(self.app)  # Z: draw a zone on the face (game.zone_draw)
        self.message_scroll = 0
        self._drag_owned = False  # a left drag that began on the panel sets a value instead of rotating
        self.screenshot_dir = screenshot_dir
        self.quit_after = frames
        self.frame = 0
        self.last = time.perf_counter()
        self.fps = 0.0
        self.fps_shown, self.fps_shown_at = 0.0, 0.0
        self.steady_since: tuple[int, float] | None = None  # (frame, time) once start-up is over
        self.want_screenshot = False
        self.animating = False  # a timeline plays: every frame is new
        self.changed = True
        self._last_signature: tuple = ()
        self.faces_file = faces_file
        self.preset_intensity = 1.0
        self.last_preset: str | None = None
        self.window.push_handlers(self)

    # -- frame -----------------------------------------------------------------------------------------------
    def on_draw(self) -> None:
        if self.quit_after and self.frame >= self.quit_after:
            return  # closing: --frames N draws exactly N frames
        now = time.perf_counter()
        dt = min(now - self.last, 0.25)  # a stall (window drag, breakpoint) must not jump the face
        self.last = now
        self.fps = 0.9 * self.fps + 0.1 * (1.0 / dt) if dt > 0 else self.fps
        if now - self.fps_shown_at > 0.5:  # the HUD relayouts its text on change: not every frame for a digit
            self.fps_shown, self.fps_shown_at = self.fps, now
        self.viewport.width, self.viewport.height = self.window.get_framebuffer_size()
        self.target.begin(self.viewport.width, self.viewport.height)
        self.panel.update(self.keys.held, dt)
        self.app.step(dt)
        # FXAA only where the face can be (a bound of the deformed mesh; the flat rest is copied, same pixels)
        rect = self.renderer.screen_rect(*self.target.size) if self.target.method == "fxaa" else None
        self.target.present(rect=rect)
        self.events.pressed.clear()
        if self.want_screenshot:
            self.want_screenshot = False
            self._screenshot()
        self.win.overlay_pass(self.viewport.width, self.viewport.height)
        from game.hud import hud_lines

        items = [(d.spec, contraction(d.spec.name).value) for d in deformers()]
        status = self.app.try_get(ReloadStatus)
        if self.hud.visible:
            self.hud.update(hud_lines(items, self.fps_shown, self.settings, self.app.messages,
                                      status.error if status else None, self.plugin_keys, self._presets(),
                                      self.preset_intensity, self.message_scroll, self.panel.summary()))
        self.hud.draw()
        self.panel.visible = self.hud.visible
        self.panel.draw()
        self.zone_tool.draw(self.viewport.width, self.viewport.height)
        signature = self._signature()
        self.changed = signature != self._last_signature  # something moved: draw the next frame too
        self._last_signature = signature
        self.frame += 1
        if self.frame == 30:
            self.steady_since = (self.frame, time.perf_counter())
        if self.quit_after and self.frame == self.quit_after:
            self._close_soon()

    def _wants_frame(self) -> bool:
        """Draw at full rate only while something can change: --frames, held keys, a timeline, a pending
        screenshot, or a last frame that differed from the one before (plugins, reloads, value gauges)."""
        return bool(self.quit_after or self.keys.held or self.animating or self.want_screenshot or self.changed)

    def _signature(self) -> tuple:
        state = self.app.get(DeformState)
        values = state.contractions.tobytes() if state.contractions is not None else b""
        return (state.version, values, camera().view().tobytes(), repr(vars(self.settings)),
                len(self.app.messages), self.hud.visible, self.viewport.width, self.viewport.height)

    def _close_soon(self) -> None:
        self.win.close_soon(self.window)

    def _screenshot(self) -> None:
        from engine.gl.offscreen import render_offscreen
        from game.screenshots import save_screenshot

        pixels = render_offscreen(self.app, self.viewport.width, self.viewport.height, frames=1, dt=0.0)
        try:
            path = save_screenshot(pixels, self.screenshot_dir)
            self.app.report(f"saved {path}")
        except OSError as exc:
            self.app.report(f"screenshot not saved: {exc.strerror or exc} ({self.screenshot_dir})")

    # -- keyboard --------------------------------------------------------------------------------------------
    def _name(self, symbol: int) -> str:
        return self.win.key_name(symbol)

    def on_key_press(self, symbol: int, modifiers: int):
        name = self._name(symbol)
        shift = bool(modifiers & self.win.MOD_SHIFT)
        if self.panel.typing:  # the filter takes every key: nothing else sees it
            self.panel.key(name, shift)
            return self.win.EVENT_HANDLED
        if self.zone_tool.key(name):
            return self.win.EVENT_HANDLED
        if self.panel.key(name, shift):
            if name in ("PAGEUP", "PAGEDOWN"):
                self.keys.held.add(name)  # held: the panel moves the selected control every frame
            return self.win.EVENT_HANDLED
        self.keys.held.add(name)
        self.events.pressed.append(name)
        bound = next((d.spec.name for d in deformers() if name in (d.spec.increase, d.spec.decrease)), None)
        if bound is not None:
            self.settings.highlight = bound  # the zone being worked on, for L (show its vertices)
        actions = {
            "X": self._reset,
            "P": lambda: setattr(self, "want_screenshot", True),
            "C": lambda: setattr(self.settings, "mode", "wireframe"),
            "V": lambda: setattr(self.settings, "mode", "textured"),
            "B": lambda: setattr(self.settings, "mode", "clay"),
            "N": lambda: setattr(self.settings, "show_zones", True),
            "M": lambda: setattr(self.settings, "show_zones", False),
            "H": lambda: setattr(self.hud, "visible", not self.hud.visible),
            "L": lambda: setattr(self.settings, "show_selection", not self.settings.show_selection),
            "HOME": lambda: camera().reset(),
            "PERIOD": self._frame_in_use,
        }
        presets = self._presets()
        if name in actions:
            actions[name]()
        elif name.isdigit() and name != "0" and int(name) <= len(presets):
            self._apply_preset(presets[int(name) - 1])
        elif name == "0":
            self._reset()
            self.last_preset = None
        elif name in ("BRACKETLEFT", "BRACKETRIGHT"):
            step = 1 if name == "BRACKETLEFT" else -1
            self.message_scroll = max(0, min(len(self.app.messages) - 1, self.message_scroll + step))
        elif name in ("MINUS", "EQUAL"):
            step = -0.25 if name == "MINUS" else 0.25
            self.preset_intensity = min(1.5, max(0.25, self.preset_intensity + step))
            self.app.report(f"preset intensity {self.preset_intensity:.2f}")
            if self.last_preset:
                self._apply_preset(self.last_preset)
        elif name == "F5":
            self._save_face()
        elif symbol == self.win.ESCAPE:
            self._close_soon()
        return self.win.EVENT_HANDLED

    def _frame_in_use(self) -> None:
        name = self.settings.highlight
        item = next((d for d in deformers() if d.spec.name == name and d.basis is not None), None)
        if item is None or item.basis.count == 0:
            self.app.report("nothing to frame: key a zone or muscle first")
            return
        frame_on(camera(), self.app.get(SceneState).scene.mesh.rest[item.basis.index])

    def _presets(self) -> list[str]:
        return list(self.app.get(SceneState).scene.spec.facs.expressions)[:9]

    def _apply_preset(self, name: str) -> None:
        facs = self.app.get(SceneState).scene.spec.facs
        try:
            apply_face(facs, {EXPRESSION_PREFIX + name: self.preset_intensity})
        except MimikaError as exc:
            self.app.report(f"expression '{name}' not applied: {exc}")
            return
        self.panel.forget_terms()
        self.last_preset = name
        self.app.report(f"expression {name} at {self.preset_intensity:.2f}")

    def _reset(self) -> None:
        reset()
        self.panel.forget_terms()

    def _save_face(self) -> None:
        """F5: the current face, as muscle/zone values, into the user's expressions file (atomic, comments kept)."""
        values = {d.spec.name: round(contraction(d.spec.name).value, 4) for d in deformers()
                  if abs(contraction(d.spec.name).value) > 1e-6}
        name = time.strftime("face_%Y%m%d_%H%M%S")
        try:
            save_expression(self.faces_file, name, values)
        except (MimikaError, OSError) as exc:
            self.app.report(f"face not saved: {exc}")
            return
        self.app.report(f"saved expression '{name}' ({len(values)} values) to {self.faces_file}")

    def on_text(self, text: str) -> None:
        self.panel.text(text)

    def on_key_release(self, symbol: int, modifiers: int):
        self.keys.held.discard(self._name(symbol))
        return self.win.EVENT_HANDLED

    def on_deactivate(self) -> None:
        self.keys.held.clear()  # a key released while another window had focus must not stay held

    # -- mouse -----------------------------------------------------------------------------------------------
    def on_mouse_press(self, x: int, y: int, button: int, modifiers: int) -> None:
        self._drag_owned = button == self.win.LEFT and self.panel.press(x, y)
        if self._drag_owned or button != self.win.LEFT:
            return
        width, height = self.viewport.width, self.viewport.height
        scale = width / max(self.window.width, 1)  # window points -> framebuffer pixels (HiDPI)
        if self.zone_tool.click(x * scale, y * scale, width, height):
            return
        picked = self.zone_tool.zone_at(x * scale, y * scale, width, height)
        if picked is not None:
            self.panel.model.select(picked)
            self.settings.highlight = picked
            self.app.report(f"selected zone {picked}")

    def on_mouse_release(self, x: int, y: int, button: int, modifiers: int) -> None:
        self.panel.release()
        self._drag_owned = False

    def on_mouse_drag(self, x: int, y: int, dx: int, dy: int, buttons: int, modifiers: int) -> None:
        if self._drag_owned and self.panel.drag(x, y):
            return
        cam = camera()
        if buttons & self.win.LEFT:
            cam.rotate(dx, dy)
        elif buttons & self.win.RIGHT:
            cam.zoom(dy / 20.0)
        elif buttons & self.win.MIDDLE:
            cam.pan(dx, dy, self.window.height)

    def on_mouse_scroll(self, x: int, y: int, scroll_x: float, scroll_y: float) -> None:
        if not self.panel.scroll(x, y, scroll_y):
            camera().zoom(scroll_y)

    def on_close(self) -> None:
        self.app.stop()

    def run(self) -> int:
        start = time.perf_counter()
        self.win.run_on_demand(self.window, self._wants_frame, 1 / 60)
        end = time.perf_counter()
        first, since = self.steady_since or (0, start)  # after the first 30 frames (shader JIT, first uploads)
        if self.frame - first < 10:  # too short a run to leave the start-up out
            first, since = 0, start
        frames, elapsed = self.frame - first, end - since
        # frames per second after start-up (shader compiles, first uploads), when the run is long enough
        print(f"{self.frame} frames, {end - start:.2f} s, {frames / elapsed if elapsed > 0 else 0.0:.1f} fps")
        return 0


def frame_on(cam: OrbitCamera, points: np.ndarray) -> None:
    """Look at the points' centre from the current direction, close enough that they fill most of the view."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    cam.target = 0.5 * (lo + hi)
    radius = max(0.5 * float(np.linalg.norm(hi - lo)), 1e-3 * cam.size)
    cam.distance = float(np.clip(1.6 * radius / (cam.size * math.tan(math.radians(cam.fov) / 2)), 0.15, 8.0))


def check_plugin_keys(app: App) -> dict[str, str]:
    """Plugin key bindings for the HUD; one that clashes with the editor's or the scene's keys is reported."""
    taken = reserved()
    for d in deformers():
        for key in (d.spec.increase, d.spec.decrease):
            if key:
                taken[key] = f"'{d.spec.name}'"
    out: dict[str, str] = {}
    for system in app.systems:
        for key, action in getattr(system, "keys", {}).items():
            if key in taken:
                app.report(f"plugin '{system.name}' key {key} clashes with {taken[key]}; the editor's binding wins")
            else:
                taken[key] = out[key] = f"{action} ({system.name})"
    return out
