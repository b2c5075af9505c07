"""Fixed-size offscreen framebuffers: renders and screenshots independent of window and screen size."""

from __future__ import annotations

import ctypes

import numpy as np
from pyglet import gl


def _gen(fn) -> int:
    handle = gl.GLuint()
    fn(1, ctypes.byref(handle))
    return handle.value


class Offscreen:
    """Colour + depth renderbuffers, optionally multisampled (resolved into a plain one on read)."""

    def __init__(self, width: int, height: int, samples: int = 0, float_colour: bool = False) -> None:
        self.width, self.height = width, height
        self.samples = samples
        self.float_colour = float_colour
        colour_format = gl.GL_RGBA32F if float_colour else gl.GL_RGBA8
        self.fbo, self._rbos = self._make(colour_format, samples)
        self.resolve_fbo, self._resolve_rbos = (self._make(colour_format, 0) if samples > 1 else (None, []))

    def _make(self, colour_format: int, samples: int) -> tuple[int, list[int]]:
        fbo = _gen(gl.glGenFramebuffers)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
        rbos = []
        attachments = ((colour_format, gl.GL_COLOR_ATTACHMENT0), (gl.GL_DEPTH_COMPONENT24, gl.GL_DEPTH_ATTACHMENT))
        for fmt, attach in attachments:
            rbo = _gen(gl.glGenRenderbuffers)
            gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, rbo)
            if samples > 1:
                gl.glRenderbufferStorageMultisample(gl.GL_RENDERBUFFER, samples, fmt, self.width, self.height)
            else:
                gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, fmt, self.width, self.height)
            gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, attach, gl.GL_RENDERBUFFER, rbo)
            rbos.append(rbo)
        status = gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        if status != gl.GL_FRAMEBUFFER_COMPLETE:
            raise RuntimeError(f"offscreen framebuffer incomplete (status 0x{status:x})")
        return fbo, rbos

    def bind(self) -> None:
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, self.fbo)
        gl.glViewport(0, 0, self.width, self.height)

    def read(self) -> np.ndarray:
        """Top-row-first pixels: (H, W, 4) uint8, or float32 for a float framebuffer."""
        source = self.fbo
        if self.resolve_fbo is not None:
            gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, self.fbo)
            gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, self.resolve_fbo)
            gl.glBlitFramebuffer(0, 0, self.width, self.height, 0, 0, self.width, self.height,
                                 gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
            source = self.resolve_fbo
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, source)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        dtype, gl_type = (np.float32, gl.GL_FLOAT) if self.float_colour else (np.uint8, gl.GL_UNSIGNED_BYTE)
        out = np.empty((self.height, self.width, 4), dtype=dtype)
        gl.glReadPixels(0, 0, self.width, self.height, gl.GL_RGBA, gl_type, out.ctypes.data)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        return out[::-1].copy()

    def delete(self) -> None:
        rbos = self._rbos + self._resolve_rbos
        gl.glDeleteRenderbuffers(len(rbos), (gl.GLuint * len(rbos))(*rbos))
        fbos = [f for f in (self.fbo, self.resolve_fbo) if f]
        gl.glDeleteFramebuffers(len(fbos), (gl.GLuint * len(fbos))(*fbos))
