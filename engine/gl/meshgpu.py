"""A MeshData on the GPU: static vertex buffers, the influence buffer texture, material textures.

Upload happens once per mesh (vertices) and once per selection (influence); a frame only draws.
"""

from __future__ import annotations

import ctypes
import io
from pathlib import Path

import numpy as np
from PIL import Image
from pyglet import gl

from engine.core.cache import cached, key_of, source_digest
from engine.deform import strain
from engine.deform.influence import Influence
from engine.geometry.mesh import MeshData, normal_fans


def _gen(fn) -> int:
    handle = gl.GLuint()
    fn(1, ctypes.byref(handle))
    return handle.value


def _buffer(data: np.ndarray, usage: int = gl.GL_STATIC_DRAW) -> int:
    """A buffer object filled with ``data``. Uploads go through COPY_WRITE: binding ELEMENT_ARRAY here would
    rewire whatever vertex array (ours or pyglet's HUD) happens to be bound."""
    buf = _gen(gl.glGenBuffers)
    upload(buf, data, usage)
    return buf


def set_culling(cull: bool) -> None:
    """Back faces culled or drawn."""
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_BACK)
    else:
        gl.glDisable(gl.GL_CULL_FACE)


def upload(buf: int, data: np.ndarray, usage: int = gl.GL_STATIC_DRAW) -> None:
    gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, buf)
    gl.glBufferData(gl.GL_COPY_WRITE_BUFFER, max(data.nbytes, 4), data.ctypes.data if data.nbytes else None, usage)
    gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, 0)


_CACHE_FORMAT = b"mimika-rgba-1"


def decode_image(path: Path, cache: Path | None = None) -> np.ndarray:
    """The image as (H, W, 4) uint8 RGBA, bottom row first (OBJ's UV origin). With ``cache`` (a folder, see
    engine.core.cache) the decoded pixels are kept under the file's content hash."""
    data = Path(path).read_bytes()

    def decode() -> dict[str, np.ndarray]:
        with Image.open(io.BytesIO(data)) as img:
            return {"rgba": np.asarray(img.convert("RGBA"), dtype=np.uint8)[::-1].copy()}

    rgba = cached(cache, key_of(_CACHE_FORMAT, data), decode)["rgba"]
    if rgba.dtype != np.uint8 or rgba.ndim != 3 or rgba.shape[2] != 4:  # a sound entry of another shape
        rgba = decode()["rgba"]
    return rgba


def load_texture(path: Path, warnings: list[str], cache: Path | None = None) -> tuple[int | None, bool]:
    """An RGBA8 mipmapped texture, rows flipped for OBJ's bottom-left UV origin, and whether any texel is
    see-through (alpha < 1: lash cards, occlusion shells are blended); (None, False) on failure."""
    try:
        rgba = decode_image(path, cache)
    except (OSError, ValueError, Image.DecompressionBombError) as exc:
        warnings.append(f"{path}: cannot read texture ({exc}); using a flat material")
        return None, False
    translucent = int(rgba[..., 3].min()) < 255
    tex = _gen(gl.glGenTextures)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    _mipmapped(rgba, path, cache)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_REPEAT)
    return tex, translucent


_MIPMAP_FORMAT = b"mimika-mipmaps-1"


def _levels(width: int, height: int) -> list[tuple[int, int]]:
    """Sizes of a full mipmap chain, down to 1×1."""
    out = [(width, height)]
    while out[-1] != (1, 1):
        w, h = out[-1]
        out.append((max(w // 2, 1), max(h // 2, 1)))
    return out


def _mipmapped(rgba: np.ndarray, path: Path, cache: Path | None) -> None:
    """Fill the bound texture with ``rgba`` and its mipmaps. The driver makes them (glGenerateMipmap); with a
    cache folder its levels are read back once and kept under the image's content and the renderer's name, so
    later runs upload the driver's own bytes: the same pixels, without the ~80 ms llvmpipe spends compiling its
    mipmap shader in every new process (a twentieth of a `mimika render`, issue 16)."""
    h, w = rgba.shape[:2]

    def generate() -> dict[str, np.ndarray]:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, w, h, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        rgba.ctypes.data)
        gl.glGenerateMipmap(gl.GL_TEXTURE_2D)
        made["here"] = True
        if cache is None:
            return {}
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        out = {}
        for level, (lw, lh) in enumerate(_levels(w, h)[1:], start=1):
            pixels = np.empty((lh, lw, 4), np.uint8)
            gl.glGetTexImage(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels.ctypes.data)
            out[f"level{level}"] = pixels
        return out

    made = {"here": False}
    if cache is None:
        generate()
        return
    from pyglet.gl import gl_info

    key = key_of(_MIPMAP_FORMAT, _CACHE_FORMAT, gl_info.get_renderer(), gl_info.get_version_string(),
                 Path(path).read_bytes())
    levels = cached(cache, key, generate)
    sizes = _levels(w, h)
    if made["here"]:
        return
    if sorted(levels) != sorted(f"level{i}" for i in range(1, len(sizes))) or any(
            levels[f"level{i}"].shape != (lh, lw, 4) or levels[f"level{i}"].dtype != np.uint8
            for i, (lw, lh) in enumerate(sizes[1:], start=1)):
        generate()  # a sound entry of another shape (another image under a colliding name): make them here
        return
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, w, h, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, rgba.ctypes.data)
    for level, (lw, lh) in enumerate(sizes[1:], start=1):
        pixels = np.ascontiguousarray(levels[f"level{level}"])
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA8, lw, lh, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        pixels.ctypes.data)


class GpuMesh:
    ATTRIBUTES = ("a_position", "a_normal", "a_uv", "a_tangent", "a_occlusion", "a_span")

    def __init__(self, mesh: MeshData, warnings: list[str], cache: Path | None = None, strain: bool = False) -> None:
        """``cache``: the folder for decoded textures (see decode_image) and entry strains, or None. ``strain``:
        the influence texels carry each linear entry's skin strain (shaders' WRINKLES builds)."""
        self.mesh = mesh
        self.strain = strain
        self._cache = cache
        self._wrinkles: np.ndarray | None = None
        vp = mesh.vertex_pos
        self.vertex_count = len(vp)
        self._arrays = {
            "a_position": (mesh.rest[vp].astype(np.float32), 3),
            "a_normal": (mesh.normals[vp].astype(np.float32), 3),
            "a_uv": (mesh.vertex_uv.astype(np.float32), 2),
            "a_tangent": (mesh.vertex_tangent.astype(np.float32), 4),
            "a_occlusion": (np.zeros(len(vp), np.float32), 1),  # set_occlusion: baked on first use
        }
        self._buffers = {name: _buffer(data) for name, (data, _) in self._arrays.items()}
        self._span_buffer = _buffer(np.zeros((self.vertex_count, 2), np.int32), gl.GL_DYNAMIC_DRAW)
        self.index_buffer = _buffer(mesh.indices)
        # the triangles around each vertex, for the exact normals of a deformed face (shaders/normals_tf.vert)
        fan_spans, fan_pairs = normal_fans(vp, mesh.indices)
        self._fan_buffer = _buffer(fan_spans)
        self._fan_tbo = _buffer(fan_pairs if len(fan_pairs) else np.zeros((1, 2), np.int32))
        self._fan_texture = _gen(gl.glGenTextures)
        gl.glBindTexture(gl.GL_TEXTURE_BUFFER, self._fan_texture)
        gl.glTexBuffer(gl.GL_TEXTURE_BUFFER, gl.GL_RG32I, self._fan_tbo)
        gl.glBindTexture(gl.GL_TEXTURE_BUFFER, 0)
        self._vaos: dict[int, int] = {}
        self.influence_tbo = _gen(gl.glGenBuffers)
        self.influence_texture = _gen(gl.glGenTextures)
        self.influence_version = -1
        self.influence: Influence | None = None
        self.upload_influence(None)
        self.textures: dict[str, tuple[int | None, int | None]] = {}
        self.see_through: set[str] = set()  # materials whose diffuse map has alpha < 1 somewhere
        for group in mesh.groups:
            mat = group.material
            if mat.name in self.textures:
                continue
            diffuse, translucent = (load_texture(mat.diffuse_map, warnings, cache) if mat.diffuse_map
                                    else (None, False))
            normal = load_texture(mat.normal_map, warnings, cache)[0] if mat.normal_map else None
            self.textures[mat.name] = (diffuse, normal)
            if translucent:
                self.see_through.add(mat.name)

    def vao_for(self, program_id: int) -> int:
        """One VAO per program, bound by the attribute locations that program kept."""
        if program_id in self._vaos:
            return self._vaos[program_id]
        vao = _gen(gl.glGenVertexArrays)
        gl.glBindVertexArray(vao)
        for name, (_, size) in self._arrays.items():
            loc = gl.glGetAttribLocation(program_id, name.encode())
            if loc < 0:
                continue
            gl.glBindBuffer(gl.GL_ARRAY_BUFFER, self._buffers[name])
            gl.glEnableVertexAttribArray(loc)
            gl.glVertexAttribPointer(loc, size, gl.GL_FLOAT, gl.GL_FALSE, 0, None)
        for name, buffer in ((b"a_span", self._span_buffer), (b"a_fan", self._fan_buffer)):
            loc = gl.glGetAttribLocation(program_id, name)
            if loc >= 0:
                gl.glBindBuffer(gl.GL_ARRAY_BUFFER, buffer)
                gl.glEnableVertexAttribArray(loc)
                gl.glVertexAttribIPointer(loc, 2, gl.GL_INT, 0, None)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, self.index_buffer)
        gl.glBindVertexArray(0)
        self._vaos[program_id] = vao
        return vao

    def set_occlusion(self, per_position: np.ndarray) -> None:
        """Upload the ambient occlusion of each mesh position (engine.geometry.occlusion) to its render vertices."""
        upload(self._buffers["a_occlusion"],
               np.ascontiguousarray(np.asarray(per_position, dtype=np.float32)[self.mesh.vertex_pos]))

    def bind_rest(self, location: int) -> None:
        """The rest positions as attribute ``location`` of the bound vertex array."""
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, self._buffers["a_position"])
        gl.glEnableVertexAttribArray(location)
        gl.glVertexAttribPointer(location, 3, gl.GL_FLOAT, gl.GL_FALSE, 0, None)

    def upload_influence(self, influence: Influence | None, wrinkles: np.ndarray | None = None) -> None:
        """The once-per-selection upload: per-vertex spans and the packed entries. ``wrinkles``: per deformer
        (uniform slot) the scale of its strain in the line shading (a scene's ``wrinkles:`` key; default 1)."""
        self._wrinkles = wrinkles
        self.influence_version += 1  # what was deformed with the old influence is stale now
        self.influence = influence  # kept for what bounds the deformed mesh (Renderer.screen_rect)
        if influence is None:
            spans = np.zeros((self.vertex_count, 2), np.int32)
            texels = np.zeros((3, 4), np.float32)
        else:
            spans = np.ascontiguousarray(influence.span[self.mesh.vertex_pos], dtype=np.int32)
            texels = influence.texels(self._strains(influence) if self.strain else None)
            if len(texels) == 0:
                texels = np.zeros((3, 4), np.float32)
        gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, self._span_buffer)
        gl.glBufferSubData(gl.GL_COPY_WRITE_BUFFER, 0, spans.nbytes, spans.ctypes.data)
        gl.glBindBuffer(gl.GL_COPY_WRITE_BUFFER, 0)
        gl.glBindBuffer(gl.GL_TEXTURE_BUFFER, self.influence_tbo)
        gl.glBufferData(gl.GL_TEXTURE_BUFFER, texels.nbytes, texels.ctypes.data, gl.GL_STATIC_DRAW)
        gl.glBindTexture(gl.GL_TEXTURE_BUFFER, self.influence_texture)
        gl.glTexBuffer(gl.GL_TEXTURE_BUFFER, gl.GL_RGBA32F, self.influence_tbo)
        gl.glBindBuffer(gl.GL_TEXTURE_BUFFER, 0)

    def _strains(self, influence: Influence) -> np.ndarray:
        """engine.deform.strain.entry_strains for this mesh, through the cache folder (a few tenths of a second
        on a 35k-position head, paid once per selection otherwise)."""
        mesh = self.mesh
        arrays = (influence.position, influence.deformer, influence.kind, influence.delta, mesh.rest,
                  mesh.triangles, mesh.normals, mesh.frame)

        def compute() -> dict[str, np.ndarray]:
            return {"strain": strain.entry_strains(influence, mesh.rest, mesh.triangles, mesh.normals,
                                                   mesh.frame[1], mesh.frame[2])}

        code = source_digest(strain.__file__)
        if self._cache is None or code is None:
            out = compute()["strain"]
        else:
            out = cached(self._cache, key_of(b"entry-strain-1", code, *arrays), compute)["strain"]
            out = out if out.shape == (len(influence.position), 3) else compute()["strain"]
        scale = self._wrinkles
        if scale is not None and len(scale) and not np.all(scale == 1.0):
            at = np.minimum(influence.deformer.astype(np.int64), len(scale) - 1)
            out = (out * scale[at][:, None]).astype(np.float32)
        return out

    def bind_influence(self, unit: int) -> None:
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glBindTexture(gl.GL_TEXTURE_BUFFER, self.influence_texture)

    def bind_fans(self, unit: int) -> None:
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glBindTexture(gl.GL_TEXTURE_BUFFER, self._fan_texture)

    def draw_group(self, first: int, count: int, mode: int = gl.GL_TRIANGLES) -> None:
        gl.glDrawElements(mode, count, gl.GL_UNSIGNED_INT, ctypes.c_void_p(first * 4))

    def delete(self) -> None:
        bufs = [*self._buffers.values(), self._span_buffer, self.index_buffer, self.influence_tbo,
                self._fan_buffer, self._fan_tbo]
        gl.glDeleteBuffers(len(bufs), (gl.GLuint * len(bufs))(*bufs))
        texs = [self.influence_texture, self._fan_texture] + [t for pair in self.textures.values() for t in pair if t]
        gl.glDeleteTextures(len(texs), (gl.GLuint * len(texs))(*texs))
        if self._vaos:
            vaos = list(self._vaos.values())
            gl.glDeleteVertexArrays(len(vaos), (gl.GLuint * len(vaos))(*vaos))
