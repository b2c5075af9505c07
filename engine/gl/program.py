"""Shader programs from ``shaders/``, with a tiny ``#include "file"`` so deform.glsl is shared verbatim."""

from __future__ import annotations

import ctypes
import re
from pathlib import Path

import numpy as np
from pyglet import gl

SHADER_DIR = Path(__file__).resolve().parents[2] / "shaders"
_INCLUDE = re.compile(r'^\s*#include\s+"([^"]+)"\s*$', re.MULTILINE)


def shader_source(name: str) -> str:
    text = (SHADER_DIR / name).read_text(encoding="utf-8")
    return _INCLUDE.sub(lambda m: shader_source(m.group(1)), text)


class Program:
    """A linked GLSL program. Raw GL because pyglet's uniform introspection rejects ``samplerBuffer``."""

    def __init__(self, sources: dict[int, tuple[str, str]], varyings: list[str] | None = None) -> None:
        """``varyings``: vertex outputs captured by transform feedback, interleaved in one buffer."""
        self.id = gl.glCreateProgram()
        self.user: object | None = None  # whose uniform values it holds (renderers sharing a ProgramCache)
        shaders = []
        for stage, (name, source) in sources.items():
            shader = gl.glCreateShader(stage)
            data = source.encode()
            buf = ctypes.create_string_buffer(data)
            ptr = ctypes.cast(ctypes.pointer(ctypes.pointer(buf)), ctypes.POINTER(ctypes.POINTER(gl.GLchar)))
            gl.glShaderSource(shader, 1, ptr, ctypes.byref(gl.GLint(len(data))))
            gl.glCompileShader(shader)
            ok = gl.GLint()
            gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS, ctypes.byref(ok))
            if not ok.value:
                raise RuntimeError(f"shader {name} failed to compile:\n{_log(shader, gl.glGetShaderInfoLog)}")
            gl.glAttachShader(self.id, shader)
            shaders.append(shader)
        if varyings:
            names = [ctypes.create_string_buffer(v.encode()) for v in varyings]
            array = (ctypes.POINTER(gl.GLchar) * len(names))(
                *(ctypes.cast(n, ctypes.POINTER(gl.GLchar)) for n in names))
            gl.glTransformFeedbackVaryings(self.id, len(names), array, gl.GL_INTERLEAVED_ATTRIBS)
        gl.glLinkProgram(self.id)
        ok = gl.GLint()
        gl.glGetProgramiv(self.id, gl.GL_LINK_STATUS, ctypes.byref(ok))
        for shader in shaders:
            gl.glDetachShader(self.id, shader)
            gl.glDeleteShader(shader)
        if not ok.value:
            names = "/".join(n for n, _ in sources.values())
            raise RuntimeError(f"shader program {names} failed to link:\n{_log(self.id, gl.glGetProgramInfoLog)}")

    def use(self) -> None:
        gl.glUseProgram(self.id)

    def stop(self) -> None:
        gl.glUseProgram(0)

    def delete(self) -> None:
        gl.glDeleteProgram(self.id)


def _log(handle: int, getter) -> str:
    buf = ctypes.create_string_buffer(8192)
    length = gl.GLsizei()
    getter(handle, 8192, ctypes.byref(length), buf)
    return buf.value.decode(errors="replace")


def load_program(vertex: str, fragment: str, defines: dict[str, int] | None = None) -> Program:
    """``defines`` become ``#define NAME VALUE`` lines after each stage's ``#version`` (array sizes)."""
    return Program({gl.GL_VERTEX_SHADER: (vertex, _define(shader_source(vertex), defines)),
                    gl.GL_FRAGMENT_SHADER: (fragment, _define(shader_source(fragment), defines))})


def load_feedback_program(vertex: str, varyings: list[str], defines: dict[str, int] | None = None) -> Program:
    """A vertex-only program whose outputs ``varyings`` are captured (rasterisation off while it runs)."""
    return Program({gl.GL_VERTEX_SHADER: (vertex, _define(shader_source(vertex), defines))}, varyings)


class ProgramCache:
    """Programs compiled once per context and kept: a renderer made for the next mesh in the same context (a
    dataset's next identity) reuses them, and with them what llvmpipe compiled for their first draws (≈ 50 ms a
    head). Whoever made the cache deletes it, after the renderers that used it."""

    def __init__(self) -> None:
        self._programs: dict[tuple, Program] = {}

    def get(self, vertex: str, fragment: str, defines: dict[str, int] | None = None) -> Program:
        key = (vertex, fragment, tuple(sorted((defines or {}).items())))
        if key not in self._programs:
            self._programs[key] = load_program(vertex, fragment, defines)
        return self._programs[key]

    def feedback(self, vertex: str, varyings: list[str], defines: dict[str, int] | None = None) -> Program:
        key = (vertex, tuple(varyings), tuple(sorted((defines or {}).items())))
        if key not in self._programs:
            self._programs[key] = load_feedback_program(vertex, varyings, defines)
        return self._programs[key]

    def delete(self) -> None:
        for program in self._programs.values():
            program.delete()
        self._programs = {}


def _define(source: str, defines: dict[str, int] | None) -> str:
    if not defines:
        return source
    version, _, rest = source.partition("\n")
    return "\n".join([version, *(f"#define {k} {v}" for k, v in defines.items()), rest])


class Uniforms:
    """Raw uniform setters for arrays and matrices (pyglet's per-element path is slow for 128-float arrays)."""

    def __init__(self, program: Program) -> None:
        self.program = program
        self._locations: dict[str, int] = {}

    def location(self, name: str) -> int:
        if name not in self._locations:
            self._locations[name] = gl.glGetUniformLocation(self.program.id, name.encode())
        return self._locations[name]

    def floats(self, name: str, values: np.ndarray) -> None:
        loc = self.location(name)
        if loc >= 0 and len(values):
            data = np.ascontiguousarray(values, dtype=np.float32)
            gl.glUniform1fv(loc, len(data), data.ctypes.data_as(ctypes.POINTER(gl.GLfloat)))

    def vec3s(self, name: str, values: np.ndarray) -> None:
        loc = self.location(name)
        if loc >= 0 and len(values):
            data = np.ascontiguousarray(values, dtype=np.float32)
            gl.glUniform3fv(loc, len(data), data.ctypes.data_as(ctypes.POINTER(gl.GLfloat)))

    def mat3s(self, name: str, values: np.ndarray) -> None:
        loc = self.location(name)
        if loc >= 0 and len(values):
            data = np.ascontiguousarray(values, dtype=np.float32)  # row-major, so transpose=True
            gl.glUniformMatrix3fv(loc, len(data), gl.GL_TRUE, data.ctypes.data_as(ctypes.POINTER(gl.GLfloat)))

    def mat4(self, name: str, value: np.ndarray) -> None:
        loc = self.location(name)
        if loc >= 0:
            data = np.ascontiguousarray(value, dtype=np.float32)
            gl.glUniformMatrix4fv(loc, 1, gl.GL_TRUE, data.ctypes.data_as(ctypes.POINTER(gl.GLfloat)))

    def block(self, name: str, binding: int) -> None:
        """Bind the uniform block ``name`` to a buffer binding point (no-op if the program has none)."""
        index = gl.glGetUniformBlockIndex(self.program.id, name.encode())
        if index != gl.GL_INVALID_INDEX:
            gl.glUniformBlockBinding(self.program.id, index, binding)

    def int(self, name: str, value: int) -> None:
        loc = self.location(name)
        if loc >= 0:
            gl.glUniform1i(loc, int(value))

    def float(self, name: str, value: float) -> None:
        loc = self.location(name)
        if loc >= 0:
            gl.glUniform1f(loc, float(value))

    def vec(self, name: str, value) -> None:
        loc = self.location(name)
        if loc < 0:
            return
        v = [float(x) for x in value]
        (gl.glUniform3f if len(v) == 3 else gl.glUniform4f)(loc, *v)
