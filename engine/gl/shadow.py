"""The key light's shadow map: a depth texture the renderer draws from the light before each frame whose face,
camera or key light changed, and face.frag looks up (engine/geometry/shadow.py is the numpy twin)."""

from __future__ import annotations

import ctypes

import numpy as np
from pyglet import gl

from engine.geometry.shadow import FACTOR, UNITS, light_matrix
from engine.gl.meshgpu import _gen, set_culling
from engine.gl.program import Program, Uniforms

SIZES = (256, 1024)  # texels a side, about as many as the frame has pixels across, within these (shadow_size)
# window-depth units subtracted in the lookup: about 1 % of the head's depth over a texel-wide slope, enough to
# keep a lit surface from shadowing itself, not enough to let light through the nose
BIAS = 0.002
# to NDC: the map's window coordinates are what light_matrix gives, clip space is twice that less one
TO_NDC = np.array([[2.0, 0, 0, -1], [0, 2, 0, -1], [0, 0, 2, -1], [0, 0, 0, 1]])


def shadow_size(width: int, height: int) -> int:
    """The map's side for a frame: the power of two at or above its larger side, within SIZES (a 512² dataset
    image gets 512, the 1280×720 editor 1024: the map's cost grows with its texels, its detail is wasted beyond
    the frame's)."""
    side = 1 << max(int(max(width, height, 1)) - 1, 1).bit_length()
    return min(max(side, SIZES[0]), SIZES[1])


class ShadowMap:
    def __init__(self) -> None:
        self.size = 0
        self.texture = _gen(gl.glGenTextures)
        self.fbo = _gen(gl.glGenFramebuffers)
        self.matrix = np.eye(4)  # the last draw's light_matrix (window coordinates)

    def resize(self, size: int) -> None:
        """Give the map ``size`` texels a side (its depths are undefined until the next draw)."""
        if size == self.size:
            return
        self.size = size
        gl.glBindTexture(gl.GL_TEXTURE_2D, self.texture)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT32F, size, size, 0, gl.GL_DEPTH_COMPONENT,
                        gl.GL_FLOAT, None)
        for name, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR),
                            (gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE), (gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE),
                            (gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_REF_TO_TEXTURE),
                            (gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_LEQUAL)):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, name, value)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
        previous = gl.GLint()
        gl.glGetIntegerv(gl.GL_DRAW_FRAMEBUFFER_BINDING, ctypes.byref(previous))
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, self.fbo)
        gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_TEXTURE_2D, self.texture, 0)
        gl.glDrawBuffer(gl.GL_NONE)
        gl.glReadBuffer(gl.GL_NONE)
        status = gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, previous.value)
        if status != gl.GL_FRAMEBUFFER_COMPLETE:
            raise RuntimeError(f"shadow framebuffer incomplete (status 0x{status:x})")

    def draw(self, program: Program, u: Uniforms, vao: int, direction: np.ndarray, lo: np.ndarray, hi: np.ndarray,
             groups: list[tuple[int, int]], cull: bool, viewport: tuple[int, int, int, int]) -> None:
        """Depth of ``groups`` (first, count of the bound index buffer's entries) drawn by ``program`` with
        ``vao``, seen from the light toward -``direction`` (mesh coordinates), into the map, with ``cull`` the
        triangles wound away from the light left out; the bound framebuffer is kept and ``viewport`` (the bound
        one) set again."""
        previous = gl.GLint()
        gl.glGetIntegerv(gl.GL_DRAW_FRAMEBUFFER_BINDING, ctypes.byref(previous))
        self.matrix = light_matrix(direction, lo, hi)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, self.fbo)
        gl.glViewport(0, 0, self.size, self.size)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LESS)
        # only the faces turned to the light can be the nearest it sees (half the triangles); a mesh wound either
        # way (double_sided): both sides cast
        set_culling(cull)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)  # slopes to the light a little deeper: no acne
        gl.glPolygonOffset(FACTOR, UNITS)
        program.use()
        u.mat4("u_light", TO_NDC @ self.matrix)
        gl.glBindVertexArray(vao)
        for first, count in groups:
            gl.glDrawElements(gl.GL_TRIANGLES, count, gl.GL_UNSIGNED_INT, ctypes.c_void_p(first * 4))
        gl.glBindVertexArray(0)
        program.stop()
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, previous.value)
        gl.glViewport(*viewport)

    def read(self) -> np.ndarray:
        """(size, size) float depths, row 0 at the map's y = 0 (tests, twins)."""
        out = np.zeros((self.size, self.size), np.float32)
        gl.glBindTexture(gl.GL_TEXTURE_2D, self.texture)
        gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, out.ctypes.data)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
        return out

    def delete(self) -> None:
        gl.glDeleteFramebuffers(1, ctypes.byref(gl.GLuint(self.fbo)))
        gl.glDeleteTextures(1, ctypes.byref(gl.GLuint(self.texture)))
