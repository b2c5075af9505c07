"""Draws a deformed mesh (and zone overlays) into the bound framebuffer with shaders/face.*."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pyglet import gl

from engine.deform.bounds import DisplacementBound
from engine.deform.influence import MAX_DEFORMERS, MAX_ROTATIONS
from engine.deform.strain import FAMILIES, Wrinkles, skin_origin
from engine.geometry.mesh import MeshData
from engine.geometry.objfile import Material
from engine.geometry.occlusion import mesh_occlusion, with_material_occlusion
from engine.geometry.shadow import CASTER_CELL, casters
from engine.gl.framebuffer import screen_rect
from engine.gl.lights import DEFAULT_LIGHTS, LightRig
from engine.gl.meshgpu import GpuMesh, _buffer, _gen, set_culling, upload
from engine.gl.program import Program, ProgramCache, Uniforms
from engine.gl.shadow import BIAS, ShadowMap, shadow_size

INFLUENCE_UNIT, DIFFUSE_UNIT, NORMAL_UNIT, FANS_UNIT, DEFORMED_UNIT, SHADOW_UNIT = 0, 1, 2, 3, 4, 5
WIRE_COLOUR = (0.1, 0.12, 0.14, 1.0)
OCCLUSION = 1.0  # the editor's: ambient occlusion at full strength (Renderer.occlusion; datasets draw none by default)
MATERIALS_BINDING = 3  # uniform buffer binding point of the material table (0 is pyglet's WindowBlock: the 2D HUD)
ZONE_COLOURS = [(0.95, 0.35, 0.25), (0.25, 0.75, 0.95), (0.35, 0.9, 0.35), (0.95, 0.8, 0.2), (0.8, 0.4, 0.95),
                (0.95, 0.55, 0.75), (0.5, 0.95, 0.85), (0.9, 0.9, 0.9)]


@dataclass
class Batch:
    """One draw: consecutive draw groups that share a material (eyes, ears), with what it needs bound."""

    material: int  # index into the material table
    diffuse: int | None
    normal: int | None
    first: int
    count: int
    blend_textured: bool  # see-through in textured mode (opacity < 1 or a diffuse map with alpha)
    blend_flat: bool  # see-through in clay mode (opacity < 1)
    two_sided: bool = False  # its material is drawn from both sides (culling is off for it)


def material_table(materials: list[Material], maps: list[tuple[bool, bool]]) -> np.ndarray:
    """The std140 array of shaders/materials.glsl's ``Material``: diffuse+opacity, specular+shininess, map
    flags."""
    table = np.zeros((max(len(materials), 1), 12), np.float32)
    for i, (mat, (diffuse, normal)) in enumerate(zip(materials, maps, strict=True)):
        table[i, :4] = (*mat.diffuse, mat.opacity if mat.opacity > 0.0 else 0.15)
        table[i, 4:8] = (*mat.specular, mat.shininess)
        table[i, 8:12].view(np.int32)[:] = (int(diffuse), int(normal), 0, 0)
    return table


def _bind_units(program: Program, u: Uniforms) -> None:
    """Texture units and the material block of one build of the face shaders."""
    u.block("Materials", MATERIALS_BINDING)
    program.use()
    u.int("u_influence", INFLUENCE_UNIT)
    u.int("u_diffuse_map", DIFFUSE_UNIT)
    u.int("u_normal_map", NORMAL_UNIT)
    u.int("u_shadow_map", SHADOW_UNIT)
    program.stop()


def skin_uniforms(mesh: MeshData, wrinkles: Wrinkles) -> dict[str, np.ndarray]:
    """The WRINKLES builds' constant uniforms: the strain frame and line families (deform.glsl), the settings."""
    return {"u_strain_up": mesh.frame[1], "u_strain_front": mesh.frame[2], "u_skin_origin": skin_origin(mesh),
            "u_wrinkle": np.array(wrinkles.uniforms(mesh.size)), "u_skin_families": FAMILIES @ mesh.frame}


def _set_skin(program: Program, u: Uniforms, skin: dict[str, np.ndarray] | None) -> None:
    if skin is None:
        return
    program.use()
    for name, value in skin.items():
        if value.ndim == 2:
            u.vec3s(name, value)
        else:
            u.vec(name, value)
    program.stop()


# what a renderer deforms with before its first set_deformation: the rest pose (every rotation the identity)
REST = (np.zeros(MAX_DEFORMERS, np.float32), np.tile(np.eye(3, dtype=np.float32), (MAX_ROTATIONS, 1, 1)),
        np.zeros((MAX_ROTATIONS, 3), np.float32))


def _set_deformation(program: Program, u: Uniforms, deformation: tuple[np.ndarray, ...]) -> None:
    program.use()
    u.floats("u_contraction", deformation[0])
    u.mat3s("u_rotation", deformation[1])
    u.vec3s("u_pivot", deformation[2])
    program.stop()


class Renderer:
    def __init__(self, mesh: MeshData, warnings: list[str], double_sided: bool = False,
                 cache: Path | None = None, wrinkles: Wrinkles | None = None,
                 programs: ProgramCache | None = None, receivers: np.ndarray | None = None) -> None:
        """``wrinkles``: skin lines where deformers compress the skin (None or disabled: the plain shaders).
        ``programs``: compiled programs to share with renderers made before or after this one in the same
        context (its owner deletes them); by default this renderer has its own. ``receivers``: the positions
        ambient occlusion darkens (the skin; default every drawn one)."""
        self.mesh = mesh
        self._cache = cache
        self._receivers = receivers
        # ambient occlusion (engine/geometry/occlusion.py): how far it dims the ambient, fill and rim light in
        # what the mesh hides from the sky, 0 none; baked on the first draw that uses it
        self.occlusion = OCCLUSION
        self._occlusion_baked = False
        self._own_programs = programs is None
        self.programs = programs if programs is not None else ProgramCache()
        self.double_sided = double_sided
        self._skin = skin_uniforms(mesh, wrinkles) if wrinkles is not None and wrinkles.enabled else None
        self.gpu = GpuMesh(mesh, warnings, cache, strain=self._skin is not None)
        self.batches, materials, maps = self._batches()
        sizes = {"MAX_MATERIALS": max(len(materials), 1), **({"WRINKLES": 1} if self._skin is not None else {})}
        self._sizes = sizes
        # Every frame is drawn from buffers: transform feedback deforms each render vertex once (deform_tf.vert),
        # a second pass makes the deformed surface's normals (normals_tf.vert), and face.* draws them. A face
        # that holds still skips both passes: the muscle loop is most of a frame's vertex work, and at 1M
        # vertices on a software GPU most of the frame.
        skin = self._skin is not None
        self._stride = 7 if skin else 3  # floats per deformed vertex: the position (+ the 4 skin-line weights)
        self.feedback = self.programs.feedback("deform_tf.vert", ["tf_position", *(["tf_lines"] if skin else [])],
                                               {"WRINKLES": 1} if skin else None)
        self.feedback_u = Uniforms(self.feedback)
        _bind_units(self.feedback, self.feedback_u)
        _set_skin(self.feedback, self.feedback_u, self._skin)
        self.normals = self.programs.feedback("normals_tf.vert", ["tf_normal"])
        self.normals_u = Uniforms(self.normals)
        self.normals.use()
        self.normals_u.int("u_fans", FANS_UNIT)
        self.normals_u.int("u_deformed", DEFORMED_UNIT)
        self.normals.stop()
        self._deformed = _buffer(np.zeros((self.gpu.vertex_count, self._stride), np.float32), gl.GL_DYNAMIC_COPY)
        self._deformed_normals = _buffer(np.zeros((self.gpu.vertex_count, 3), np.float32), gl.GL_DYNAMIC_COPY)
        self._deformed_texture = _gen(gl.glGenTextures)
        gl.glBindTexture(gl.GL_TEXTURE_BUFFER, self._deformed_texture)
        gl.glTexBuffer(gl.GL_TEXTURE_BUFFER, gl.GL_R32F, self._deformed)
        gl.glBindTexture(gl.GL_TEXTURE_BUFFER, 0)
        # the per-material values go up once, not per frame: a draw sets one index
        self._materials_ubo = _gen(gl.glGenBuffers)
        table = material_table(materials, maps)
        gl.glBindBuffer(gl.GL_UNIFORM_BUFFER, self._materials_ubo)
        gl.glBufferData(gl.GL_UNIFORM_BUFFER, table.nbytes, table.ctypes.data, gl.GL_STATIC_DRAW)
        gl.glBindBuffer(gl.GL_UNIFORM_BUFFER, 0)
        self._class_buffer = 0  # with write_classes: the per-vertex class ids of the CLASS_IDS build
        self.cast_shadows = True  # False: the face build without the shadow lookups, and no shadow pass
        self._make_face_program()
        # the key light's shadows: the opaque parts' depth from the light, drawn when the face, the camera or
        # the key changed (engine/gl/shadow.py), over a box that holds the face however its muscles move it
        self.shadows = ShadowMap()
        self._shadow_program = self.programs.get("shadow.vert", "shadow.frag")
        self._shadow_u = Uniforms(self._shadow_program)
        self._shadow_vao = self.gpu.vao_for(self._shadow_program.id)
        self._bind_deformed(self._shadow_vao, self._shadow_program)
        self._casters: np.ndarray | None = None  # made on the first shadow drawn (datasets may draw none)
        self._casters_ebo = 0
        drawn = mesh.rest[np.unique(mesh.triangles)] if len(mesh.triangles) else mesh.rest[:1]
        margin = 0.1 * mesh.size
        self._shadow_box = (drawn.min(axis=0) - margin, drawn.max(axis=0) + margin)
        self._shadow_key: tuple | None = None
        self.overlay = self.programs.get("overlay.vert", "overlay.frag")
        self.overlay_u = Uniforms(self.overlay)
        self._deformation: tuple[np.ndarray, ...] = REST  # the last set_deformation's arrays
        self._captured: tuple[int, tuple[np.ndarray, ...] | None] = (-2, None)  # (influence version,
        # deformation) the buffers hold
        self._overlay_vao = _gen(gl.glGenVertexArrays)
        self._overlay_vbo = _buffer(np.zeros((1, 3), np.float32), gl.GL_DYNAMIC_DRAW)
        self._overlays: list[tuple[int, int]] = []  # (first vertex, count) per zone polygon
        self._highlight_ebo = _buffer(np.zeros(1, np.uint32), gl.GL_DYNAMIC_DRAW)
        self._highlight_count = 0
        self._mesh_bound: tuple[int, DisplacementBound | None] = (-2, None)  # (influence version, bound)
        self._overlay_box: tuple[np.ndarray, np.ndarray] | None = None
        self._last_view: tuple[np.ndarray, np.ndarray, bool] | None = None  # view, projection, zones shown
        self.lights: LightRig = DEFAULT_LIGHTS  # set before a draw to light it otherwise (datasets do)
        self.wire_colour = WIRE_COLOUR  # the wireframe's lines (datasets scale it with their exposure)
        # False: textures are sampled bilinearly within the nearest mipmap level instead of blending two levels
        # (trilinear): ≈ 11 % of a 512² frame on llvmpipe, pixels within a few levels (datasets use it)
        self.blend_mipmaps = True
        self._sampler = 0

    def write_classes(self, vertex_class: np.ndarray) -> None:
        """From now on every draw also writes a class id per pixel into colour attachment 1 of the bound
        framebuffer (an 8-bit unsigned-integer one, e.g. engine.gl.passes.ClassTarget): ``vertex_class`` (one
        whole number 0-255 per render vertex), each triangle taking its last vertex's. The draw that makes the
        colour makes the mask, so a dataset needs no second pass. Only see-through batches leave the ids (and
        depth) of what is behind them. The face programs are replaced by builds with that output (the editor
        never calls this: its shader stays as it is)."""
        vertex_class = np.ascontiguousarray(vertex_class, dtype=np.float32)
        if vertex_class.shape != (self.gpu.vertex_count,):
            raise ValueError(f"{vertex_class.shape} classes for {self.gpu.vertex_count} render vertices")
        if self._class_buffer:
            upload(self._class_buffer, vertex_class)
            return
        self._class_buffer = _buffer(vertex_class)
        # (the plain build stays alive in the cache: a freed program id could come back for a new one and find
        # the old VAO)
        self._make_face_program()

    def _bind_classes(self, vao: int, program: Program) -> None:
        gl.glBindVertexArray(vao)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, self._class_buffer)
        loc = gl.glGetAttribLocation(program.id, b"a_class")
        gl.glEnableVertexAttribArray(loc)
        gl.glVertexAttribPointer(loc, 1, gl.GL_FLOAT, gl.GL_FALSE, 0, None)
        gl.glBindVertexArray(0)

    def _make_face_program(self) -> None:
        """The face.* build for this renderer (with class ids once write_classes was called) and its vertex
        array: the deformed buffers' positions, normals (and skin lines), the mesh's own uvs and tangents."""
        defines = {**self._sizes, **({"CLASS_IDS": 1} if self._class_buffer else {}),
                   **({"SHADOWS": 1} if self.cast_shadows else {})}
        self._face_shadows = self.cast_shadows
        self.face = self.programs.get("face.vert", "face.frag", defines)
        self.face_u = Uniforms(self.face)
        _bind_units(self.face, self.face_u)
        _set_skin(self.face, self.face_u, self._skin)
        self._face_vao = self.gpu.vao_for(self.face.id)
        self._bind_deformed(self._face_vao, self.face)
        if self._class_buffer:
            self._bind_classes(self._face_vao, self.face)

    def _bind_deformed(self, vao: int, program: Program) -> None:
        """Point ``program``'s position, normal and skin-line inputs in ``vao`` at the deformed buffers."""
        gl.glBindVertexArray(vao)
        stride = 4 * self._stride
        for name, buffer, offset, size, step in ((b"a_position", self._deformed, 0, 3, stride),
                                                 (b"a_lines", self._deformed, 12, 4, stride),
                                                 (b"a_normal", self._deformed_normals, 0, 3, 12)):
            loc = gl.glGetAttribLocation(program.id, name)
            if loc >= 0:
                gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buffer)
                gl.glEnableVertexAttribArray(loc)
                gl.glVertexAttribPointer(loc, size, gl.GL_FLOAT, gl.GL_FALSE, step, ctypes.c_void_p(offset))
        loc = gl.glGetAttribLocation(program.id, b"a_rest")
        if loc >= 0:  # the lines stay fixed to the skin: their phase comes from the rest position
            self.gpu.bind_rest(loc)
        gl.glBindVertexArray(0)

    def _batches(self) -> tuple[list[Batch], list[Material], list[tuple[bool, bool]]]:
        materials: list[Material] = []
        maps: list[tuple[bool, bool]] = []
        index: dict[str, int] = {}
        batches: list[Batch] = []
        for group in self.mesh.groups:
            mat = group.material
            diffuse, normal = self.gpu.textures.get(mat.name, (None, None))
            if mat.name not in index:
                index[mat.name] = len(materials)
                materials.append(mat)
                maps.append((diffuse is not None, normal is not None))
            last = batches[-1] if batches else None
            if last is not None and last.material == index[mat.name] and last.first + last.count == group.first:
                last.count += group.count
                continue
            flat = mat.opacity < 0.999
            batches.append(Batch(index[mat.name], diffuse, normal, group.first, group.count,
                                 flat or mat.name in self.gpu.see_through, flat, mat.double_sided))
        return batches, materials, maps

    def set_highlight(self, positions: np.ndarray) -> None:
        """Mark the render vertices of these welded positions, drawn as points when selection is shown."""
        vertices = np.nonzero(np.isin(self.mesh.vertex_pos, positions))[0].astype(np.uint32)
        upload(self._highlight_ebo, vertices, gl.GL_DYNAMIC_DRAW)
        self._highlight_count = len(vertices)

    def set_deformation(self, contractions: np.ndarray, rotations: np.ndarray, pivots: np.ndarray) -> None:
        """The per-frame upload: O(deformers) numbers, never vertex arrays, and only when they changed."""
        new = tuple(np.array(a, dtype=np.float32) for a in (contractions, rotations, pivots))
        old = self._deformation
        if old is REST or any(a.shape != b.shape or not np.array_equal(a, b) for a, b in zip(new, old, strict=True)):
            self._deformation = new

    def _capture(self) -> None:
        """Deform every render vertex once into the buffers (no rasterisation) and make the deformed surface's
        normals, if they do not hold this face already."""
        key = (self.gpu.influence_version, self._deformation)
        if self._captured[0] == key[0] and self._captured[1] is key[1]:
            return
        if self.feedback.user is not self:  # another renderer's mesh constants may be in it (a shared cache)
            _set_skin(self.feedback, self.feedback_u, self._skin)
            self.feedback.user = self
        _set_deformation(self.feedback, self.feedback_u, self._deformation)
        gl.glEnable(gl.GL_RASTERIZER_DISCARD)
        self.feedback.use()
        self.gpu.bind_influence(INFLUENCE_UNIT)
        self._feed(self.feedback, self._deformed)
        self.normals.use()
        self.normals_u.int("u_stride", self._stride)
        self.gpu.bind_fans(FANS_UNIT)
        gl.glActiveTexture(gl.GL_TEXTURE0 + DEFORMED_UNIT)
        gl.glBindTexture(gl.GL_TEXTURE_BUFFER, self._deformed_texture)
        self._feed(self.normals, self._deformed_normals)
        self.normals.stop()
        gl.glDisable(gl.GL_RASTERIZER_DISCARD)
        self._captured = key

    def _feed(self, program: Program, target: int) -> None:
        """One transform-feedback pass of ``program`` (in use) over every render vertex into ``target``."""
        gl.glBindVertexArray(self.gpu.vao_for(program.id))
        gl.glBindBufferBase(gl.GL_TRANSFORM_FEEDBACK_BUFFER, 0, target)
        gl.glBeginTransformFeedback(gl.GL_POINTS)
        gl.glDrawArrays(gl.GL_POINTS, 0, self.gpu.vertex_count)
        gl.glEndTransformFeedback()
        gl.glBindBufferBase(gl.GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0)
        gl.glBindVertexArray(0)

    def key_direction(self, view: np.ndarray) -> np.ndarray:
        """The key light's direction (toward the light) in mesh coordinates for this view."""
        d = np.asarray(view, dtype=np.float64)[:3, :3].T @ np.asarray(self.lights.uniforms()["u_key_dir"])
        return d / np.linalg.norm(d)

    @property
    def shadow_offset(self) -> float:
        """Two of the map's texels in mesh units (its side is the box's diagonal): how far out along the normal
        face.vert looks a point up."""
        return 2.0 * float(np.linalg.norm(self._shadow_box[1] - self._shadow_box[0])) / max(self.shadows.size, 1)

    @property
    def shadow_casters(self) -> np.ndarray:
        """(T, 3) render-vertex triangles the shadow map is drawn with: the opaque parts', clustered
        (engine/geometry/shadow.py casters), uploaded to the shadow pass's index buffer on first use."""
        if self._casters is None:
            mesh = self.mesh
            opaque = [mesh.indices[b.first:b.first + b.count] for b in self.batches
                      if not (b.blend_textured or b.blend_flat)]
            self._casters = casters(mesh.rest[mesh.vertex_pos], np.concatenate(opaque) if opaque else
                                    np.zeros(0, np.uint32), CASTER_CELL * mesh.size)
            self._casters_ebo = _buffer(np.ascontiguousarray(self._casters, dtype=np.uint32).ravel())
            gl.glBindVertexArray(self._shadow_vao)
            gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, self._casters_ebo)
            gl.glBindVertexArray(0)
        return self._casters

    def _draw_shadows(self, view: np.ndarray, viewport: tuple[int, int, int, int]) -> None:
        """The shadow map for this frame's face and key light, at the bound ``viewport``'s size, unless it holds
        them already."""
        size = shadow_size(viewport[2], viewport[3])
        if size != self.shadows.size:
            self.shadows.resize(size)
            self._shadow_key = None
        direction = self.key_direction(view)
        key = (self._captured, tuple(np.round(direction, 6)))
        if self._shadow_key is not None and self._shadow_key[0] is key[0] and self._shadow_key[1] == key[1]:
            return
        groups = [(0, self.shadow_casters.size)] if self.shadow_casters.size else []
        gl.glDepthMask(gl.GL_TRUE)
        self.shadows.draw(self._shadow_program, self._shadow_u, self._shadow_vao, direction, *self._shadow_box,
                          groups, cull=not self.double_sided, viewport=viewport)
        self._shadow_key = key

    def deformed(self) -> tuple[np.ndarray, np.ndarray]:
        """(positions, normals) per render vertex as the last frame drew them, read back (tests, twins)."""
        self._capture()
        n = self.gpu.vertex_count
        out = []
        for buffer, cols in ((self._deformed, self._stride), (self._deformed_normals, 3)):
            data = np.zeros((n, cols), np.float32)
            gl.glBindBuffer(gl.GL_COPY_READ_BUFFER, buffer)
            gl.glGetBufferSubData(gl.GL_COPY_READ_BUFFER, 0, data.nbytes, data.ctypes.data_as(ctypes.c_void_p))
            gl.glBindBuffer(gl.GL_COPY_READ_BUFFER, 0)
            out.append(data)
        return out[0], out[1]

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
        self._overlay_box = (data.min(axis=0), data.max(axis=0)) if polygons else None
        first = 0
        for poly in polygons:
            self._overlays.append((first, len(poly)))
            first += len(poly)

    def draw(self, view: np.ndarray, projection: np.ndarray, mode: str, show_zones: bool,
             background: tuple[float, float, float], show_selection: bool = False) -> None:
        self._last_view = (view, projection, show_zones)
        bound = (gl.GLint * 4)()
        gl.glGetIntegerv(gl.GL_VIEWPORT, bound)
        viewport = (bound[0], bound[1], bound[2], bound[3])
        # the passes before the draw set their own state: the draw's is set after them
        self._capture()
        if self.occlusion > 0.0 and not self._occlusion_baked:
            self._bake_occlusion()
        if self.cast_shadows != self._face_shadows:  # --no-shadows or a dataset: the build without lookups
            self._make_face_program()
        if self.cast_shadows:
            self._draw_shadows(view, viewport)
        gl.glClearColor(*background, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        if self._class_buffer:  # glClear leaves an integer attachment undefined: class 0 (nothing drawn)
            gl.glClearBufferuiv(gl.GL_COLOR, 1, (gl.GLuint * 4)(0, 0, 0, 0))
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LEQUAL)
        # the far side of a closed head is hidden anyway: not shading it saves about a third of a frame
        set_culling(not self.double_sided)
        # opaque draws replace what is behind them: blending them would give the same pixels at a cost
        gl.glDisable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        program, self._u, vao = self.face, self.face_u, self._face_vao
        if program.user is not self:  # another renderer's values may be in it (a shared ProgramCache)
            _set_skin(program, self._u, self._skin)
            program.user = self
        program.use()
        self._u.mat4("u_view", view)
        self._u.mat4("u_projection", projection)
        if self.cast_shadows:
            self._u.mat4("u_shadow", self.shadows.matrix)
            self._u.float("u_shadow_bias", BIAS)
            self._u.float("u_shadow_texel", 0.75 / self.shadows.size)
            self._u.float("u_shadow_offset", self.shadow_offset)
            gl.glActiveTexture(gl.GL_TEXTURE0 + SHADOW_UNIT)
            gl.glBindTexture(gl.GL_TEXTURE_2D, self.shadows.texture)
        if self._skin is not None:  # the skin lines' view-dependent uniforms (shaders/face.*)
            self._u.float("u_pixels", 0.5 * float(projection[1, 1]) * viewport[3])
            self._u.vec3s("u_skin_view", self._skin["u_skin_families"] @ np.asarray(view)[:3, :3].T)
        self._u.float("u_occlusion", self.occlusion)
        for name, value in self.lights.uniforms().items():  # a dozen numbers: cheaper than tracking changes
            if isinstance(value, float):
                self._u.float(name, value)
            else:
                self._u.vec(name, value)
        gl.glBindBufferBase(gl.GL_UNIFORM_BUFFER, MATERIALS_BINDING, self._materials_ubo)
        gl.glBindVertexArray(vao)
        self._bound: dict[int, int | None] = {}
        if mode == "wireframe":
            opaque = [b for b in self.batches if not b.blend_flat]
            self._u.int("u_mode", 2)
            self._draw_batches(opaque)
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
            gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
            gl.glPolygonOffset(-1.0, -1.0)
            self._u.int("u_mode", 1)
            self._u.vec("u_wire_colour", self.wire_colour)
            self._draw_batches(opaque)
            gl.glDisable(gl.GL_POLYGON_OFFSET_LINE)
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        else:
            textured = mode == "textured"
            self._u.int("u_mode", 0 if textured else 2)
            see_through = [b for b in self.batches if (b.blend_textured if textured else b.blend_flat)]
            self._draw_batches([b for b in self.batches if b not in see_through])
            if see_through:  # the transparent pass only when something is see-through
                gl.glEnable(gl.GL_BLEND)
                gl.glDepthMask(gl.GL_FALSE)
                if self._class_buffer:  # a see-through part labels what is behind it, as it keeps its depth
                    gl.glColorMaski(1, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
                self._draw_batches(see_through)
                if self._class_buffer:
                    gl.glColorMaski(1, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
                gl.glDepthMask(gl.GL_TRUE)
        gl.glEnable(gl.GL_BLEND)
        if show_selection and self._highlight_count:
            self._draw_highlight()
        gl.glBindVertexArray(0)
        program.stop()
        gl.glDisable(gl.GL_CULL_FACE)
        if show_zones and self._overlays:
            self._draw_overlays(view, projection)

    def _bake_occlusion(self) -> None:
        mesh = self.mesh
        drawn = np.unique(mesh.triangles)
        receivers = drawn if self._receivers is None else np.intersect1d(self._receivers, drawn)
        baked = mesh_occlusion(mesh.rest, mesh.triangles, mesh.normals, receivers, self._cache)
        self.gpu.set_occlusion(with_material_occlusion(baked, mesh))
        self._occlusion_baked = True

    def screen_rect(self, width: int, height: int) -> tuple[int, int, int, int] | None:
        """The pixels (x, y, width, height) the last ``draw`` can have covered at this framebuffer size, from a
        bound of the deformed mesh (engine.deform.bounds) and the zone overlays it drew; None: all of them."""
        if self._last_view is None:
            return None
        view, projection, show_zones = self._last_view
        version = self.gpu.influence_version
        if self._mesh_bound[0] != version:  # once per selection, on the first frame that asks
            influence = self.gpu.influence
            self._mesh_bound = (version, DisplacementBound(self.mesh.rest, influence) if influence is not None
                                else None)
        bound = self._mesh_bound[1]
        if bound is None or self._deformation is REST:
            lo, hi = self.mesh.rest.min(axis=0), self.mesh.rest.max(axis=0)
        else:
            lo, hi = bound.boxes(self._deformation[0], self._deformation[1])
        if show_zones and self._overlay_box is not None:
            lo, hi = np.vstack([lo, self._overlay_box[0]]), np.vstack([hi, self._overlay_box[1]])
        return screen_rect(lo, hi, view, projection, width, height)

    def _draw_highlight(self) -> None:
        """The selected vertices as points, deformed by the same shader as the skin."""
        self._u.int("u_mode", 1)
        self._u.vec("u_wire_colour", (1.0, 0.85, 0.1, 1.0))
        gl.glPointSize(4.0)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, self._highlight_ebo)
        gl.glDrawElements(gl.GL_POINTS, self._highlight_count, gl.GL_UNSIGNED_INT, None)
        gl.glPointSize(1.0)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, self.gpu.index_buffer)

    def _draw_batches(self, batches: list[Batch]) -> None:
        if not self.blend_mipmaps:  # a sampler object overrides the textures' own filter on these units
            if not self._sampler:
                self._sampler = _gen(gl.glGenSamplers)
                for name, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_NEAREST),
                                    (gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR), (gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT),
                                    (gl.GL_TEXTURE_WRAP_T, gl.GL_REPEAT)):
                    gl.glSamplerParameteri(self._sampler, name, value)
            for unit in (DIFFUSE_UNIT, NORMAL_UNIT):
                gl.glBindSampler(unit, self._sampler)
        for batch in batches:
            self._u.int("u_material", batch.material)
            if not self.double_sided:  # (draw culls back faces then: a two-sided material turns it off)
                set_culling(not batch.two_sided)
            for unit, texture in ((DIFFUSE_UNIT, batch.diffuse), (NORMAL_UNIT, batch.normal)):
                if texture is not None and self._bound.get(unit) != texture:
                    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
                    gl.glBindTexture(gl.GL_TEXTURE_2D, texture)
                    self._bound[unit] = texture
            self.gpu.draw_group(batch.first, batch.count)
        if not self.blend_mipmaps:
            for unit in (DIFFUSE_UNIT, NORMAL_UNIT):
                gl.glBindSampler(unit, 0)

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
        bufs = [self._overlay_vbo, self._highlight_ebo, self._materials_ubo]
        if self._class_buffer:
            bufs.append(self._class_buffer)
        bufs += [self._deformed, self._deformed_normals, *([self._casters_ebo] if self._casters_ebo else [])]
        self.shadows.delete()
        gl.glDeleteTextures(1, ctypes.byref(gl.GLuint(self._deformed_texture)))
        if self._own_programs:
            self.programs.delete()
        for buf in bufs:
            gl.glDeleteBuffers(1, ctypes.byref(gl.GLuint(buf)))
        if self._sampler:
            gl.glDeleteSamplers(1, ctypes.byref(gl.GLuint(self._sampler)))
        gl.glDeleteVertexArrays(1, ctypes.byref(gl.GLuint(self._overlay_vao)))
