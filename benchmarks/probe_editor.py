"""Run under Xvfb by editor_fps: frame times of a real window, the editor or a bare pyglet program.

``editor``: game.editor.Editor on the default scene (HUD on, antialiasing as ``mimika edit`` chooses it; or
``editor-msaa`` / ``editor-none``), with a system that moves every contraction every frame. ``bare``: a plain
pyglet program (pyglet.graphics.shader + vertex_list_indexed) drawing the same render vertices with a simple lit
shader in a window without multisampling (``bare-msaa``: 4x). Both run an unthrottled
loop (dispatch_events, on_draw, flip); prints one JSON line of per-frame seconds.
"""

from __future__ import annotations

import json
import math
import sys
import tempfile
import time

VERTEX = """#version 330 core
in vec3 position;
in vec3 normal;
uniform mat4 u_mvp;
uniform mat3 u_rot;
out vec3 v_normal;
void main() { v_normal = u_rot * normal; gl_Position = u_mvp * vec4(position, 1.0); }
"""
FRAGMENT = """#version 330 core
in vec3 v_normal;
out vec4 colour;
void main() {
    float key = max(dot(normalize(v_normal), normalize(vec3(-0.45, 0.55, 0.70))), 0.0);
    colour = vec4(vec3(0.72, 0.66, 0.62) * (0.2 + 0.8 * key), 1.0);
}
"""


def _loop(window, frames: int, draw) -> list[float]:
    out = []
    last = time.perf_counter()
    for _ in range(frames):
        window.switch_to()
        window.dispatch_events()
        draw()
        window.flip()
        now = time.perf_counter()
        out.append(now - last)
        last = now
    return out


def editor(frames: int, width: int, height: int, antialias: str = "auto") -> list[float]:
    from benchmarks.synthetic import DEFAULT_SCENE
    from engine.ecs.app import System
    from engine.ecs.world import contraction, names
    from engine.scene.build import load_scene
    from game.editor import Editor

    scene = load_scene(DEFAULT_SCENE)
    ranges = {d.name: d.range for d in scene.spec.deformers}

    class Wiggle(System):
        """Every contraction changes every frame: the worst case for the per-frame upload."""

        name = "bench_wiggle"
        after = ("input",)
        before = ("selection",)

        def __init__(self) -> None:
            self.t = 0.0

        def update(self, app, dt: float) -> None:
            self.t += 1 / 60
            for k, name in enumerate(names()):
                lo, hi = ranges[name]
                con = contraction(name)
                if con is not None:
                    con.set(lo + (hi - lo) * 0.5 * (1 + math.sin(self.t * 3 + k)))

    ed = Editor(scene, width, height, tempfile.mkdtemp(prefix="mimika-shots-"), 0, antialias=antialias)
    ed.app.add_system(Wiggle())
    return _loop(ed.window, frames, ed.on_draw)


def bare(frames: int, width: int, height: int, samples: int = 0) -> list[float]:
    import numpy as np
    import pyglet
    from pyglet import gl
    from pyglet.graphics.shader import Shader, ShaderProgram

    from benchmarks.synthetic import default_scene
    from engine.geometry.camera import OrbitCamera
    from engine.gl.context import create_window

    scene = default_scene()
    mesh = scene.mesh
    window = create_window(width, height, caption="bare pyglet", samples=samples)
    program = ShaderProgram(Shader(VERTEX, "vertex"), Shader(FRAGMENT, "fragment"))
    vp = mesh.vertex_pos
    batch = pyglet.graphics.Batch()
    program.vertex_list_indexed(len(vp), gl.GL_TRIANGLES, mesh.indices.tolist(), batch=batch,
                                position=("f", mesh.rest[vp].astype(np.float32).ravel()),
                                normal=("f", mesh.normals[vp].astype(np.float32).ravel()))
    lo, hi = mesh.rest.min(axis=0), mesh.rest.max(axis=0)
    cam = OrbitCamera(mesh.frame, 0.5 * (lo + hi), mesh.size, 0.0, 0.0, 1.35, 30.0)
    view = cam.view()
    mvp = cam.projection(width / height) @ view
    program.use()
    program["u_mvp"] = tuple(mvp.T.ravel())  # column-major for GL
    program["u_rot"] = tuple(view[:3, :3].T.ravel())

    def draw() -> None:
        gl.glClearColor(0.2, 0.2, 0.22, 1.0)
        window.clear()
        gl.glEnable(gl.GL_DEPTH_TEST)
        program.use()
        batch.draw()

    return _loop(window, frames, draw)


if __name__ == "__main__":
    from engine.gl.context import use_headless

    use_headless(False)
    which, count, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    # bare: no MSAA (the floor); bare-msaa: 4x; editor: antialias auto; editor-msaa / editor-none: forced
    runs = {"bare": lambda: bare(count, w, h), "bare-msaa": lambda: bare(count, w, h, samples=4),
            "editor": lambda: editor(count, w, h), "editor-msaa": lambda: editor(count, w, h, "msaa"),
            "editor-none": lambda: editor(count, w, h, "none")}
    times = runs[which]()
    from pyglet.gl import gl_info

    print(json.dumps({"times": times, "renderer": gl_info.get_renderer()}))
