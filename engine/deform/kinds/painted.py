"""A painted zone: the weight of every vertex comes from a file a paint tool wrote, not from a shape — a greyscale
image in the mesh's UV space (white moves fully, black not at all; transparent counts as black), or one weight
per OBJ vertex. The painted skin moves along one direction, as the ellipse and polygon zones do."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from engine.core.errors import SceneError
from engine.core.schema import Field, FileRef
from engine.deform.basis import Basis
from engine.deform.registry import ZONES, BuildContext, DeformerType, register
from engine.deform.zone import MOTION_FIELDS, motion_basis

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".webp")
VERTEX_SUFFIXES = (".txt", ".csv", ".npy")


def read_image(path: Path) -> np.ndarray:
    """(H, W) weights in [0, 1] from an image: its luminance times its alpha, 16-bit greys at full depth."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as image:
            image.load()
            if image.mode in ("I;16", "I;16B", "I;16L", "I"):
                grey = np.asarray(image, dtype=np.float64) / (65535.0 if image.mode.startswith("I;16") else
                                                               max(float(np.asarray(image).max()), 1.0))
                alpha = np.ones_like(grey)
            else:
                rgba = image.convert("LA") if image.mode in ("L", "LA", "P", "1") else image.convert("RGBA")
                data = np.asarray(rgba, dtype=np.float64) / 255.0
                if rgba.mode == "LA":
                    grey, alpha = data[..., 0], data[..., 1]
                else:
                    grey = data[..., :3] @ np.array([0.2126, 0.7152, 0.0722])
                    alpha = data[..., 3]
    except (OSError, UnidentifiedImageError, ValueError) as exc:
        raise SceneError(f"cannot read the weight image: {exc}", path) from None
    return np.clip(grey * alpha, 0.0, 1.0)


def sample(image: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Bilinear lookup at texture coordinates (v up, image row 0 at the top, repeating as GL_REPEAT does)."""
    h, w = image.shape
    x = np.mod(uv[:, 0], 1.0) * w - 0.5
    y = np.mod(1.0 - uv[:, 1], 1.0) * h - 0.5
    x0, y0 = np.floor(x).astype(np.int64), np.floor(y).astype(np.int64)
    fx, fy = x - x0, y - y0
    x0, x1 = np.mod(x0, w), np.mod(x0 + 1, w)
    y0, y1 = np.mod(y0, h), np.mod(y0 + 1, h)
    top = image[y0, x0] * (1.0 - fx) + image[y0, x1] * fx
    bottom = image[y1, x0] * (1.0 - fx) + image[y1, x1] * fx
    return top * (1.0 - fy) + bottom * fy


def image_weights(image: np.ndarray, uv: np.ndarray, vertex_pos: np.ndarray, positions: int) -> np.ndarray:
    """Weight per position: the largest over its render vertices (a UV seam's copies share the position)."""
    weight = np.zeros(positions)
    np.maximum.at(weight, vertex_pos, sample(image, uv.astype(np.float64)))
    return weight


def read_vertex_weights(path: Path, count: int) -> np.ndarray:
    """One weight in [0, 1] per OBJ vertex (``v`` line order): ``.npy``, or text with one number a line
    (``#`` comments and blank lines skipped)."""
    if path.suffix.lower() == ".npy":
        try:
            values = np.load(path, allow_pickle=False)
        except (OSError, ValueError) as exc:
            raise SceneError(f"cannot read the weight file: {exc}", path) from None
        if values.ndim != 1 or not np.issubdtype(values.dtype, np.number):
            raise SceneError(f"a .npy weight file must hold one number per vertex, got shape {values.shape}",
                             path)
        lines = None
    else:
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise SceneError(f"cannot read the weight file: {exc}", path) from None
        numbers, lines = [], []
        for number, raw in enumerate(text.splitlines(), start=1):
            item = raw.split("#", 1)[0].strip().rstrip(",")
            if not item:
                continue
            try:
                numbers.append(float(item))
            except ValueError:
                raise SceneError(f"expected one weight (a number from 0 to 1) per line, got '{item[:40]}'", path,
                                 number) from None
            lines.append(number)
        values = np.asarray(numbers, dtype=np.float64)
    values = np.asarray(values, dtype=np.float64)
    bad = np.nonzero(~np.isfinite(values) | (values < 0.0) | (values > 1.0))[0]
    if len(bad):
        raise SceneError(f"weights must lie between 0 and 1, got {values[bad[0]]}", path,
                         lines[bad[0]] if lines else None)
    if len(values) != count:
        raise SceneError(f"the weight file has {len(values)} weights, but the OBJ has {count} vertices (one "
                         "weight per 'v' line, in order)", path)
    return values


def painted_weights(params: dict[str, Any], ctx: BuildContext) -> tuple[np.ndarray, np.ndarray]:
    """(position indices, weights > 0) of the candidates the file paints."""
    ref: FileRef = params["weights"]
    mesh = ctx.mesh
    if ref.path.suffix.lower() in VERTEX_SUFFIXES:
        weight = read_vertex_weights(ref.path, len(mesh.rest))
    else:
        if not np.any(mesh.vertex_uv):
            raise ctx.fail("'weights' is an image, but the mesh has no texture coordinates (vt); give one weight "
                           "per vertex instead (.txt or .npy)", params["__lines__"].get("weights", params["__line__"]))
        weight = image_weights(read_image(ref.path), mesh.vertex_uv, mesh.vertex_pos, len(mesh.rest))
    index = ctx.candidates(params["objects"])
    weight = weight[index]
    keep = weight > params["threshold"]
    if not keep.any():
        raise ctx.fail(f"the painted zone selects no vertex: '{ref.text}' is black (or below 'threshold') "
                       "over every vertex the zone may select (check the file and 'objects')", params["__line__"])
    return index[keep], weight[keep]


def _build(params: dict[str, Any], ctx: BuildContext) -> Basis:
    index, weight = painted_weights(params, ctx)
    height = float(np.ptp(ctx.to_frame(ctx.mesh.rest[index])[:, 1]))
    return motion_basis(params, ctx, index, weight, max(height, 1e-3 * ctx.mesh.size))


def _outline(params: dict[str, Any], ctx: BuildContext) -> np.ndarray:
    """The convex hull, seen from the front, of the vertices painted at least half way (on the skin)."""
    from scipy.spatial import ConvexHull, QhullError

    index, weight = painted_weights(params, ctx)
    strong = index[weight >= 0.5 * weight.max()]
    points = ctx.mesh.rest[strong]
    try:
        hull = ConvexHull(ctx.to_frame(points)[:, :2])
    except (QhullError, ValueError):  # fewer than 3 points or all in a line: the painted vertices themselves
        return points if len(points) >= 3 else ctx.mesh.rest[index[:3]]
    return points[hull.vertices]


PAINTED = register(DeformerType(
    "painted", ZONES,
    {"weights": Field("path", "greyscale image in the mesh's UV space (white moves fully, black not at all) or a "
                      "file of one weight per OBJ vertex (.txt, .npy); relative to the scene file",
                      required=True, extra={"suffixes": IMAGE_SUFFIXES + VERTEX_SUFFIXES}),
     "threshold": Field("float", "vertices painted at or below this weight are not selected", default=0.0,
                        extra={"min": 0.0, "max": 0.99}),
     "objects": Field("str_list", "objects whose vertices the zone may select (default: mesh.select)"),
     **MOTION_FIELDS},
    _build,
    "Painted: each vertex moves along 'direction' by the weight a paint tool gave it (an image in UV space or "
    "one weight per vertex).",
    outline=_outline,
))
