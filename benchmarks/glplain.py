"""A plain shaded-mesh drawer with no deformation: the baseline that gets CPU-computed positions uploaded.

Raw GL like engine.gl.renderer, so both sides pay the same binding costs; positions and normals live in
dynamic buffers that the baseline overwrites every frame with glBufferSubData.
"""

from __future__ import annotations

import ctypes

import numpy as np
from pyglet import gl

from engine.gl.program import Program, Uniforms

VERTEX = """#version 330 core
in vec3 a_position;
in vec3 a_normal;
uniform mat4 u_view;
uniform mat4 u_projection;
out vec3 v_normal;
void main() {
    v_normal = mat3(u_view) * a_normal;
    gl_Position = u_projection * u_view * vec4(a_position, 1.0);
}
"""

FRAGMENT = """#version 330 core
in vec3 v_normal;
out vec4 frag_colour;
void main() {
    vec3 n = normalize(v_normal);
    float key = max(dot(n, normalize(vec3(-0.45, 0.55, 0.70))), 0.0);
    frag_colour = vec4(vec3(0.72, 0.66, 0.62) * (0.2 + 0.8 * key), 1.0);
}
"""


def _gen(fn) -> int:
    handle = gl.GLuint()
    fn(1, ctypes.byref(handle))
    return handle.value


class PlainMesh:
    def __init__(self, positions: np.ndarray, normals: np.ndarray, indices: np.ndarray) -> None:
        self.program = Program({gl.GL_VERTEX_SHADER: ("plain.vert", VERTEX),
                                gl.GL_FRAGMENT_SHADER: ("plain.frag", FRAGMENT)})
        self.u = Uniforms(self.program)
        self.count = len(indices)
        self.vao = _gen(gl.glGenVertexArrays)
        gl.glBindVertexArray(self.vao)
        self.buffers = {}
        for name, data in (("a_position", positions), ("a_normal", normals)):
            buf = _gen(gl.glGenBuffers)
            arr = np.ascontiguousarray(data, dtype=np.float32)
            gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buf)
            gl.glBufferData(gl.GL_ARRAY_BUFFER, arr.nbytes, arr.ctypes.data, gl.GL_DYNAMIC_DRAW)
            loc = gl.glGetAttribLocation(self.program.id, name.encode())
            gl.glEnableVertexAttribArray(loc)
            gl.glVertexAttribPointer(loc, 3, gl.GL_FLOAT, gl.GL_FALSE, 0, None)
            self.buffers[name] = buf
        self.ebo = _gen(gl.glGenBuffers)
        idx = np.ascontiguousarray(indices, dtype=np.uint32)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, self.ebo)
        gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx.ctypes.data, gl.GL_STATIC_DRAW)
        gl.glBindVertexArray(0)

    def upload(self, positions: np.ndarray, normals: np.ndarray) -> None:
        """The per-frame vertex upload the GPU path avoids: 24 bytes per render vertex."""
        for name, data in (("a_position", positions), ("a_normal", normals)):
            arr = np.ascontiguousarray(data, dtype=np.float32)
            gl.glBindBuffer(gl.GL_ARRAY_BUFFER, self.buffers[name])
            gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, arr.nbytes, arr.ctypes.data)

    def draw(self, view: np.ndarray, projection: np.ndarray) -> None:
        gl.glClearColor(0.2, 0.2, 0.22, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        self.program.use()
        self.u.mat4("u_view", view)
        self.u.mat4("u_projection", projection)
        gl.glBindVertexArray(self.vao)
        gl.glDrawElements(gl.GL_TRIANGLES, self.count, gl.GL_UNSIGNED_INT, None)
        gl.glBindVertexArray(0)
        self.program.stop()

    def delete(self) -> None:
        bufs = [*self.buffers.values(), self.ebo]
        gl.glDeleteBuffers(len(bufs), (gl.GLuint * len(bufs))(*bufs))
        gl.glDeleteVertexArrays(1, ctypes.byref(gl.GLuint(self.vao)))
        self.program.delete()
