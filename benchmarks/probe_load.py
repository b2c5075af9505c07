"""Run in a fresh interpreter by load_select: times the default scene from file to first rendered frame.

Prints one JSON line: seconds for imports, scene load (YAML + OBJ + mesh + bases), GL context, app + GPU
upload, and the first frame (systems run once: selection packs, deformation uploads, render; then glFinish).
"""

from __future__ import annotations

import json
import sys
import time

T0 = time.perf_counter()


def main(scene_path: str, width: int, height: int) -> None:
    from engine.gl.context import use_headless

    use_headless(True)
    from engine.scene.build import load_scene

    t_import = time.perf_counter()
    scene = load_scene(scene_path)
    t_load = time.perf_counter()
    from engine.gl.context import create_window

    window = create_window(16, 16, visible=False, samples=0)
    t_context = time.perf_counter()
    from engine.ecs.runtime import make_app
    from engine.gl.offscreen import render_offscreen
    from engine.gl.systems import add_gl_systems

    app = make_app(scene)
    add_gl_systems(app)
    t_app = time.perf_counter()
    render_offscreen(app, width, height, frames=1)  # ends with glFinish + readback
    t_frame = time.perf_counter()
    print(json.dumps({"import": t_import - T0, "load": t_load - t_import, "context": t_context - t_load,
                      "app": t_app - t_context, "frame": t_frame - t_app}))
    app.stop()
    window.close()


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))
