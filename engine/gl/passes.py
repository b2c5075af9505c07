"""Label passes for datasets: a class id per pixel, view-space normals and the depth buffer of the same view as
the colour image.

``ClassTarget`` is the framebuffer of the colour pass when the renderer writes class ids too
(``Renderer.write_classes``): colour, an 8-bit integer id per pixel and depth, all from one draw. ``LabelPass``
draws the mesh again (shaders/labels.*) into a plain 8-bit framebuffer, for what the colour draw does not give:
view-space normals. Its mesh comes deformed from the CPU (``engine.deform.evaluate``, the deformation shader's
numpy twin): the positions are needed there anyway for exact 3D landmarks, and on a software renderer re-running
the deformation shader for a second pass would cost about as much as the colour image's own vertex work.
"""

from __future__ import annotations

import ctypes
import math

import numpy as np
from pyglet import gl

from engine.geometry.shapes import Shape
from engine.gl.framebuffer import Offscreen
from engine.gl.meshgpu import _buffer, _gen, set_culling
from engine.gl.program import Uniforms, load_program
from engine.gl.renderer import Renderer

MAX_CLASSES = 255  # ids are written as id / 255 into an 8-bit channel


class ClassTarget(Offscreen):
    """An Offscreen whose colour attachment 1 is an 8-bit unsigned-integer class id per pixel (face.frag's
    CLASS_IDS output). Integer ids are never blended or averaged: a multisampled target resolves them by taking
    one sample per pixel (as GL does for integer formats), colour by averaging, depth by one sample."""

    def _make(self, colour_format: int, samples: int) -> tuple[int, list[int]]:
        fbo, rbos = super()._make(colour_format, samples)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
        rbo = _gen(gl.glGenRenderbuffers)
        gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, rbo)
        if samples > 1:
            gl.glRenderbufferStorageMultisample(gl.GL_RENDERBUFFER, samples, gl.GL_R8UI, self.width, self.height)
        else:
            gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_R8UI, self.width, self.height)
        gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT1, gl.GL_RENDERBUFFER, rbo)
        gl.glDrawBuffers(2, (gl.GLenum * 2)(gl.GL_COLOR_ATTACHMENT0, gl.GL_COLOR_ATTACHMENT1))
        status = gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        if status != gl.GL_FRAMEBUFFER_COMPLETE:
            raise RuntimeError(f"class-id framebuffer incomplete (status 0x{status:x})")
        return fbo, [*rbos, rbo]

    def read(self) -> np.ndarray:
        """Resolve colour, ids and depth (if multisampled), then return the colour as Offscreen.read does;
        read_classes and read_depth then read the same frame."""
        if self.resolve_fbo is not None:
            w, h = self.width, self.height
            gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, self.fbo)
            gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, self.resolve_fbo)
            # one attachment at a time: a blit writes every draw buffer, and float and integer ones never mix
            for i, attachment in enumerate((gl.GL_COLOR_ATTACHMENT0, gl.GL_COLOR_ATTACHMENT1)):
                targets = [gl.GL_NONE, gl.GL_NONE]
                targets[i] = attachment
                gl.glReadBuffer(attachment)
                gl.glDrawBuffers(2, (gl.GLenum * 2)(*targets))
                gl.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
            gl.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, gl.GL_DEPTH_BUFFER_BIT, gl.GL_NEAREST)
            gl.glReadBuffer(gl.GL_COLOR_ATTACHMENT0)
            gl.glDrawBuffers(2, (gl.GLenum * 2)(gl.GL_COLOR_ATTACHMENT0, gl.GL_COLOR_ATTACHMENT1))
        return self._read(gl.GL_COLOR_ATTACHMENT0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.uint8, (4,))

    def read_classes(self) -> np.ndarray:
        """(H, W) uint8 class ids (0: nothing drawn), top row first; after read()."""
        return self._read(gl.GL_COLOR_ATTACHMENT1, gl.GL_RED_INTEGER, gl.GL_UNSIGNED_BYTE, np.uint8, ())

    def read_depth(self) -> np.ndarray:
        """(H, W) float32 window depth in [0, 1] (1 = nothing drawn), top row first; after read()."""
        return self._read(None, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, np.float32, ())

    def _read(self, buffer: int | None, fmt: int, gl_type: int, dtype: type,
              channels: tuple[int, ...]) -> np.ndarray:
        source = self.resolve_fbo if self.resolve_fbo is not None else self.fbo
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, source)
        if buffer is not None:
            gl.glReadBuffer(buffer)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        out = np.empty((self.height, self.width, *channels), dtype=dtype)
        gl.glReadPixels(0, 0, self.width, self.height, fmt, gl_type, out.ctypes.data)
        gl.glReadBuffer(gl.GL_COLOR_ATTACHMENT0)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        return out[::-1].copy()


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
        self.program.use()
        self.u.mat4("u_view", view)
        self.u.mat4("u_projection", projection)
        self.u.int("u_output", 0 if normals is None else 1)
        gl.glBindVertexArray(self.vao)
        for group in renderer.mesh.groups:
            if group.material.opacity >= 0.999:  # see-through parts label what is behind them
                # culled as the colour pass culls: the same pixels are covered
                set_culling(not (renderer.double_sided or group.material.double_sided))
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


class ShapePass:
    """Draws flat shapes facing the camera (engine.geometry.shapes) into the bound framebuffer, depth-tested
    and writing depth, their colour and (into a ClassTarget's attachment 1) their class id: drawn after a face
    and before the read, they cover it in the picture, in the mask and in the depth buffer alike."""

    KIND_IDS = {"disc": 0, "box": 1, "capsule": 2}

    def __init__(self) -> None:
        self.program = load_program("shape.vert", "shape.frag")
        self.u = Uniforms(self.program)
        self.vao = _gen(gl.glGenVertexArrays)  # the corners come from gl_VertexID; core GL still wants a VAO

    def draw(self, projection: np.ndarray, shapes: list[Shape]) -> None:
        if not shapes:
            return
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LEQUAL)
        gl.glDepthMask(gl.GL_TRUE)
        gl.glDisable(gl.GL_BLEND)
        gl.glDisable(gl.GL_CULL_FACE)  # the strip's winding depends on the shape's angle
        self.program.use()
        self.u.mat4("u_projection", projection)
        gl.glBindVertexArray(self.vao)
        for shape in shapes:
            self.u.vec("u_centre", shape.centre)
            gl.glUniform2f(self.u.location("u_axis"), math.cos(shape.angle), math.sin(shape.angle))
            gl.glUniform2f(self.u.location("u_half"), *shape.half)
            self.u.int("u_kind", self.KIND_IDS[shape.kind])
            self.u.vec("u_colour", shape.colour)
            self.u.vec("u_colour2", shape.stripes or shape.colour)
            self.u.int("u_striped", shape.stripes is not None)
            gl.glUniform2f(self.u.location("u_stripe"), *shape.stripe)
            gl.glUniform1ui(self.u.location("u_class"), shape.class_id)
            gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 4)
        gl.glBindVertexArray(0)
        self.program.stop()
        gl.glEnable(gl.GL_BLEND)

    def delete(self) -> None:
        gl.glDeleteVertexArrays(1, ctypes.byref(gl.GLuint(self.vao)))
        self.program.delete()
