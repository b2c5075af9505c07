"""Read back what the vertex shader computes: every render vertex drawn as one point into a float target."""

from __future__ import annotations

import math

import numpy as np
from pyglet import gl

from engine.gl.framebuffer import Offscreen
from engine.gl.program import Uniforms, load_program
from engine.gl.renderer import INFLUENCE_UNIT, Renderer


def capture(renderer: Renderer, contractions: np.ndarray, rotations: np.ndarray,
            pivots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Deformed (positions, normals) per render vertex, as the GPU computes them with shaders/deform.glsl."""
    program = load_program("capture.vert", "capture.frag")
    u = Uniforms(program)
    n = renderer.gpu.vertex_count
    width = min(n, 1024)
    height = math.ceil(n / width)
    target = Offscreen(width, height, float_colour=True)
    out = []
    try:
        program.use()
        u.int("u_influence", INFLUENCE_UNIT)
        u.int("u_width", width)
        u.int("u_height", height)
        u.floats("u_contraction", contractions)
        u.mat3s("u_rotation", rotations)
        u.vec3s("u_pivot", pivots)
        renderer.gpu.bind_influence(INFLUENCE_UNIT)
        gl.glBindVertexArray(renderer.gpu.vao_for(program.id))
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glDisable(gl.GL_BLEND)
        gl.glPointSize(1.0)  # one pixel per vertex, whatever point size the last draw left behind
        for normal in (False, True):
            target.bind()
            gl.glClearColor(0, 0, 0, 0)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            u.int("u_output_normal", normal)
            gl.glDrawArrays(gl.GL_POINTS, 0, n)
            pixels = target.read()[::-1].reshape(-1, 4)  # read() is top-row first; ids count from the bottom
            out.append(pixels[:n, :3].astype(np.float64))
        gl.glBindVertexArray(0)
        program.stop()
    finally:
        target.delete()
        program.delete()
        gl.glEnable(gl.GL_DEPTH_TEST)
    return out[0], out[1]
