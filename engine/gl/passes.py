"""Label passes for datasets: a class id per pixel, view-space normals and the depth buffer of the same view as
the colour image (shaders/labels.*), drawn into a plain 8-bit framebuffer.

The mesh comes deformed from the CPU (``engine.deform.evaluate``, the deformation shader's numpy twin): the
positions are needed there anyway for exact 3D landmarks, and on a software renderer re-running the
deformation shader for a second pass would cost about as much as the colour image's own vertex work.
"""

from __future__ import annotations

import ctypes

import numpy as np
from pyglet import gl

from engine.gl.framebuffer import Offscreen
from engine.gl.meshgpu import _buffer, _gen
from engine.gl.program import Uniforms, load_program
from engine.gl.renderer import Renderer

MAX_CLASSES = 255  # ids are written as id / 255 into an 8-bit channel


class LabelPass:
    """Draws the renderer's mesh, deformed positions given per draw, with a class per render vertex."""

    def __init__(self, renderer: Renderer, vertex_class: np.ndarray, width: int, height: int) -> None:
        if len(vertex_class) != renderer.gpu.vertex_count:
            raise ValueError(f"{len(vertex_class)} classes for {renderer.gpu.vertex_count} render vertices")
        if vertex_class.size and (vertex_class.min() < 0 or vertex_class.max() > MAX_CLASSES):
            raise ValueError(f"class ids must lie in 0..{MAX_CLASSES}")
        self.renderer = renderer
        self.program = load_program("labels.vert", "labels.frag")
        self.u = Uniforms(self.program)
        n = renderer.gpu.vertex_count
        zeros = np.zeros((n, 3), np.float32)
        self._buffers = {"a_position": _buffer(zeros, gl.GL_STREAM_DRAW), "a_normal": _buffer(zeros, gl.GL_STREAM_DRAW),
                         "a_class": _buffer(np.ascontiguousarray(vertex_class, dtype=np.float32))}
        self.vao = _gen(gl.glGenVertexArrays)
        gl.glBindVertexArray(self.vao)
        for name, buf in self._buffers.items():
            loc = gl.glGetAttribLocation(self.program.id, name.encode())
            if loc < 0:
                continue
            gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buf)
            gl.glEnableVertexAttribArray(loc)
            gl.glVertexAttribPointer(loc, 1 if name == "a_class" else 3, gl.GL_FLOAT, gl.GL_FALSE, 0, None)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, renderer.gpu.index_buffer)  # recorded in our own VAO
        gl.glBindVertexArray(0)
        self.target = Offscreen(width, height, samples=0)

    def _upload(self, name: str, per_position: np.ndarray) -> None:
        data = np.ascontiguousarray(per_position[self.renderer.mesh.vertex_pos], dtype=np.float32)
        gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, self._buffers[name])
        gl.glBufferSubData(gl.GL_COPY_WRITE_BUFFER, 0, data.nbytes, data.ctypes.data)
        gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, 0)

    def draw(self, view: np.ndarray, projection: np.ndarray, positions: np.ndarray,
             normals: np.ndarray | None = None) -> None:
        """Clear to class 0 and draw every opaque group from deformed ``positions`` (P, 3), writing class ids,
        or view-space normals when ``normals`` (P, 3) are given."""
        renderer = self.renderer
        self._upload("a_position", positions)
        if normals is not None:
            self._upload("a_normal", normals)
        self.target.bind()
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LEQUAL)
        gl.glDisable(gl.GL_BLEND)
        if renderer.double_sided:
            gl.glDisable(gl.GL_CULL_FACE)
        else:  # as the colour pass culls: the same pixels are covered
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(gl.GL_BACK)
        self.program.use()
        self.u.mat4("u_view", view)
        self.u.mat4("u_projection", projection)
        self.u.int("u_output", 0 if normals is None else 1)
        gl.glBindVertexArray(self.vao)
        for group in renderer.mesh.groups:
            if group.material.opacity >= 0.999:  # see-through parts label what is behind them
                renderer.gpu.draw_group(group.first, group.count)
        gl.glBindVertexArray(0)
        self.program.stop()
        gl.glDisable(gl.GL_CULL_FACE)
        gl.glEnable(gl.GL_BLEND)

    def read_classes(self) -> np.ndarray:
        """(H, W) uint8 class ids, top row first (the red channel only: a quarter of the bytes)."""
        return self._read(gl.GL_RED, gl.GL_UNSIGNED_BYTE, np.uint8, ())

    def read_normals(self) -> np.ndarray:
        """(H, W, 3) uint8: view-space normal * 127.5 + 127.5 (x right, y up, z toward the camera)."""
        return self._read(gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.uint8, (3,))

    def read_depth(self) -> np.ndarray:
        """(H, W) float32 window depth in [0, 1] (1 = nothing drawn), top row first."""
        return self._read(gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, np.float32, ())

    def _read(self, fmt: int, gl_type: int, dtype: type, channels: tuple[int, ...]) -> np.ndarray:
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, self.target.fbo)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        out = np.empty((self.target.height, self.target.width, *channels), dtype=dtype)
        gl.glReadPixels(0, 0, self.target.width, self.target.height, fmt, gl_type, out.ctypes.data)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        return out[::-1].copy()

    def delete(self) -> None:
        self.target.delete()
        bufs = list(self._buffers.values())
        gl.glDeleteBuffers(len(bufs), (gl.GLuint * len(bufs))(*bufs))
        gl.glDeleteVertexArrays(1, ctypes.byref(gl.GLuint(self.vao)))
        self.program.delete()
