"""What the editor's control panel costs per frame at 1280×720 (headless EGL, llvmpipe): the hand-drawn pyglet panel
(game.panel_view over engine.gl.window.ListPanel) against the same rows as Dear ImGui sliders (imgui-bundle with
its programmable-pipeline OpenGL renderer), when imgui-bundle and PyOpenGL can be imported (they are not mimika
dependencies: `pip install imgui-bundle PyOpenGL` to compare). Every value changes every frame (the worst case:
the pyglet text is relaid out each frame), and each frame ends with glFinish so the GPU work is counted.

    python -m benchmarks.panel_cost [FRAMES]
"""

from __future__ import annotations

import os
import statistics
import sys
import time

WIDTH, HEIGHT = 1280, 720
WARMUP = 10


def _time(frames: int, draw) -> list[float]:
    from pyglet import gl

    times = []
    for i in range(frames + WARMUP):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        start = time.perf_counter()
        draw(i)
        gl.glFinish()
        if i >= WARMUP:
            times.append(time.perf_counter() - start)
    return times


def main(frames: int = 120) -> None:
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from engine.gl.context import create_window, use_headless

    use_headless(True)
    from engine.ecs.runtime import make_app
    from engine.gl.window import overlay_pass
    from engine.scene.build import load_scene
    from game import DEFAULT_SCENE
    from game.keymap import reserved
    from game.panel_view import PanelView

    window = create_window(WIDTH, HEIGHT, samples=0)
    app = make_app(load_scene(DEFAULT_SCENE, reserved()))
    view = PanelView(window, app)
    view.update(set(), 0.0)
    model = view.model
    overlay_pass(WIDTH, HEIGHT)

    def pyglet_frame(i: int) -> None:
        model.set(model.current(), 0.5 * (1 + (i % 20) / 20 - 0.5))
        view.draw()

    results = {"pyglet (game.panel_view)": _time(frames, pyglet_frame)}
    model.set(model.current(), 0.0)
    results["pyglet, values unchanged"] = _time(frames, lambda i: view.draw())
    rows = model.rows(view.view.rows_that_fit())[0]
    try:
        results["imgui-bundle sliders"] = _imgui(frames, len(rows))
    except ImportError as exc:
        print(f"imgui-bundle not measured: {exc}", file=sys.stderr)
    print(f"panel of {len(rows)} rows at {WIDTH}×{HEIGHT}, {frames} frames, median ms per frame [quartiles]")
    for name, times in results.items():
        q = statistics.quantiles([t * 1e3 for t in times], n=4)
        print(f"  {name:<28} {statistics.median(times) * 1e3:7.2f} ms  [{q[0]:.2f}, {q[2]:.2f}]")


def _imgui(frames: int, rows: int) -> list[float]:
    from imgui_bundle import imgui
    from imgui_bundle.python_backends.opengl_backend_programmable import ProgrammablePipelineRenderer

    imgui.create_context()
    io = imgui.get_io()
    io.display_size = (WIDTH, HEIGHT)
    renderer = ProgrammablePipelineRenderer()
    values = [0.0] * rows

    def frame(i: int) -> None:
        io.delta_time = 1 / 60
        imgui.new_frame()
        imgui.set_next_window_pos((WIDTH - 320, 8))
        imgui.set_next_window_size((312, HEIGHT - 16))
        imgui.begin("controls")
        for k in range(rows):
            values[k] = 0.5 * (1 + ((i + k) % 20) / 20 - 0.5)
            imgui.slider_float(f"control {k}", values[k], -1.0, 1.0)
        imgui.end()
        imgui.render()
        renderer.render(imgui.get_draw_data())

    return _time(frames, frame)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 120)
