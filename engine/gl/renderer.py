"""Draws a deformed mesh (and zone overlays) into the bound framebuffer with shaders/face.*."""

from __future__ import annotations

import ctypes

import numpy as np
from pyglet import gl

from engine.geometry.mesh import MeshData
from engine.gl.meshgpu import GpuMesh, _buffer, _gen, upload
from engine.gl.program import Uniforms, load_program

INFLUENCE_UNIT, DIFFUSE_UNIT, NORMAL_UNIT = 0, 1, 2
ZONE_COLOURS = [(0.95, 0.35, 0.25), (0.25, 0.75, 0.95), (0.35, 0.9, 0.35), (0.95, 0.8, 0.2), (0.8, 0.4, 0.95),
                (0.95, 0.55, 0.75), (0.5, 0.95, 0.85), (0.9, 0.9, 0.9)]


class Renderer:
    def __init__(self, mesh: MeshData, warnings: list[str], double_sided: bool = False) -> None:
        self.mesh = mesh
        self.double_sided = double_sided
        self.gpu = GpuMesh(mesh, warnings)
        self.face = load_program("face.vert", "face.frag")
        self.face_u = Uniforms(self.face)
        self.overlay = load_program("overlay.vert", "overlay.frag")
        self.overlay_u = Uniforms(self.overlay)
        self.face.use()
        self.face_u.int("u_influence", INFLUENCE_UNIT)
        self.face_u.int("u_diffuse_map", DIFFUSE_UNIT)
        self.face_u.int("u_normal_map", NORMAL_UNIT)
        self.face.stop()
        self._overlay_vao = _gen(gl.glGenVertexArrays)
        self._overlay_vbo = _buffer(np.zeros((1, 3), np.float32), gl.GL_DYNAMIC_DRAW)
        self._overlays: list[tuple[int, int]] = []  # (first vertex, count) per zone polygon
        self._highlight_ebo = _buffer(np.zeros(1, np.uint32), gl.GL_DYNAMIC_DRAW)
        self._highlight_count = 0

    def set_highlight(self, positions: np.ndarray) -> None:
        """Mark the render vertices of these welded positions, drawn as points when selection is shown."""
        vertices = np.nonzero(np.isin(self.mesh.vertex_pos, positions))[0].astype(np.uint32)
        upload(self._highlight_ebo, vertices, gl.GL_DYNAMIC_DRAW)
        self._highlight_count = len(vertices)

    def set_deformation(self, contractions: np.ndarray, rotations: np.ndarray, pivots: np.ndarray) -> None:
        """The per-frame upload: O(deformers) numbers, never vertex arrays."""
        self.face.use()
        self.face_u.floats("u_contraction", contractions)
        self.face_u.mat3s("u_rotation", rotations)
        self.face_u.vec3s("u_pivot", pivots)
        self.face.stop()

    def set_overlays(self, polygons: list[np.ndarray]) -> None:
        """Zone shapes as convex polygons in mesh space (drawn as fans plus outlines)."""
        data = np.concatenate(polygons).astype(np.float32) if polygons else np.zeros((1, 3), np.float32)
        upload(self._overlay_vbo, data, gl.GL_DYNAMIC_DRAW)
        gl.glBindVertexArray(self._overlay_vao)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, self._overlay_vbo)
        loc = gl.glGetAttribLocation(self.overlay.id, b"a_position")
        gl.glEnableVertexAttribArray(loc)
        gl.glVertexAttribPointer(loc, 3, gl.GL_FLOAT, gl.GL_FALSE, 0, None)
        gl.glBindVertexArray(0)
        self._overlays = []
        first = 0
        for poly in polygons:
            self._overlays.append((first, len(poly)))
            first += len(poly)

    def draw(self, view: np.ndarray, projection: np.ndarray, mode: str, show_zones: bool,
             background: tuple[float, float, float], show_selection: bool = False) -> None:
        gl.glClearColor(*background, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LEQUAL)
        if self.double_sided:
            gl.glDisable(gl.GL_CULL_FACE)
        else:  # the far side of a closed head is hidden anyway: not shading it saves about a third of a frame
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(gl.GL_BACK)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        self.face.use()
        self.face_u.mat4("u_view", view)
        self.face_u.mat4("u_projection", projection)
        self.gpu.bind_influence(INFLUENCE_UNIT)
        gl.glBindVertexArray(self.gpu.vao_for(self.face.id))
        if mode == "wireframe":
            self.face_u.int("u_mode", 2)
            self._draw_groups(transparent=False)
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
            gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
            gl.glPolygonOffset(-1.0, -1.0)
            self.face_u.int("u_mode", 1)
            self.face_u.vec("u_wire_colour", (0.1, 0.12, 0.14, 1.0))
            self._draw_groups(transparent=False)
            gl.glDisable(gl.GL_POLYGON_OFFSET_LINE)
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        else:
            self.face_u.int("u_mode", 0 if mode == "textured" else 2)
            self._draw_groups(transparent=False)
            gl.glDepthMask(gl.GL_FALSE)
            self._draw_groups(transparent=True)
            gl.glDepthMask(gl.GL_TRUE)
        if show_selection and self._highlight_count:
            self._draw_highlight()
        gl.glBindVertexArray(0)
        self.face.stop()
        gl.glDisable(gl.GL_CULL_FACE)
        if show_zones and self._overlays:
            self._draw_overlays(view, projection)

    def _draw_highlight(self) -> None:
        """The selected vertices as points, deformed by the same shader as the skin."""
        self.face_u.int("u_mode", 1)
        self.face_u.vec("u_wire_colour", (1.0, 0.85, 0.1, 1.0))
        gl.glPointSize(4.0)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, self._highlight_ebo)
        gl.glDrawElements(gl.GL_POINTS, self._highlight_count, gl.GL_UNSIGNED_INT, None)
        gl.glPointSize(1.0)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, self.gpu.index_buffer)

    def _draw_groups(self, transparent: bool) -> None:
        for group in self.mesh.groups:
            mat = group.material
            diffuse, normal = self.gpu.textures.get(mat.name, (None, None))
            if (mat.opacity < 0.999) != transparent:
                continue
            self.face_u.vec("u_diffuse", mat.diffuse)
            self.face_u.vec("u_specular", mat.specular)
            self.face_u.float("u_shininess", mat.shininess)
            self.face_u.float("u_opacity", mat.opacity if mat.opacity > 0.0 else 0.15)
            self.face_u.int("u_has_diffuse_map", diffuse is not None)
            self.face_u.int("u_has_normal_map", normal is not None)
            if diffuse is not None:
                gl.glActiveTexture(gl.GL_TEXTURE0 + DIFFUSE_UNIT)
                gl.glBindTexture(gl.GL_TEXTURE_2D, diffuse)
            if normal is not None:
                gl.glActiveTexture(gl.GL_TEXTURE0 + NORMAL_UNIT)
                gl.glBindTexture(gl.GL_TEXTURE_2D, normal)
            self.gpu.draw_group(group.first, group.count)

    def _draw_overlays(self, view: np.ndarray, projection: np.ndarray) -> None:
        self.overlay.use()
        self.overlay_u.mat4("u_view", view)
        self.overlay_u.mat4("u_projection", projection)
        gl.glBindVertexArray(self._overlay_vao)
        gl.glDisable(gl.GL_DEPTH_TEST)  # an editing aid: always visible, even where the skin bulges over it
        for i, (first, count) in enumerate(self._overlays):
            r, g, b = ZONE_COLOURS[i % len(ZONE_COLOURS)]
            self.overlay_u.vec("u_colour", (r, g, b, 0.35))
            gl.glDrawArrays(gl.GL_TRIANGLE_FAN, first, count)
            self.overlay_u.vec("u_colour", (r, g, b, 0.95))
            gl.glDrawArrays(gl.GL_LINE_LOOP, first, count)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glBindVertexArray(0)
        self.overlay.stop()

    def delete(self) -> None:
        self.gpu.delete()
        for buf in (self._overlay_vbo, self._highlight_ebo):
            gl.glDeleteBuffers(1, ctypes.byref(gl.GLuint(buf)))
        gl.glDeleteVertexArrays(1, ctypes.byref(gl.GLuint(self._overlay_vao)))
