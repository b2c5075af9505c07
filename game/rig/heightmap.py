"""Front views of a mesh as height maps: for every pixel of an orthographic view along the face's front axis, the
depth of the frontmost surface and which triangle shows there. Features are found on these images, and the
template head is registered to a new head by matching them, whatever the meshes' vertex order or topology."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from engine.geometry.raster import covered_pixels

Array = np.ndarray


@dataclass
class HeightMap:
    """``depth[row, col]``: frontmost z (frame coordinates) or NaN; ``triangle``: which triangle (or -1).
    Row 0 is the top; pixel (row, col) has its centre at x = x0 + col·step, y = y0 − row·step."""

    depth: Array
    triangle: Array
    bary: Array  # (H, W, 2): the pixel's barycentric weights of its triangle's corners 1 and 2
    x0: float
    y0: float
    step: float

    def xy(self, rows: Array, cols: Array) -> Array:
        return np.column_stack([self.x0 + np.asarray(cols) * self.step, self.y0 - np.asarray(rows) * self.step])

    def pixel(self, xy: Array) -> Array:
        """(col, row) as floats for frame points (x, y)."""
        xy = np.atleast_2d(xy)
        return np.column_stack([(xy[:, 0] - self.x0) / self.step, (self.y0 - xy[:, 1]) / self.step])

    def sample(self, xy: Array, image: Array | None = None) -> Array:
        """Bilinear samples of ``image`` (default: the depth) at frame points; NaN outside the map."""
        image = self.depth if image is None else image
        cr = self.pixel(xy)
        return ndimage.map_coordinates(image, [cr[:, 1], cr[:, 0]], order=1, mode="constant", cval=np.nan)


def render(coords: Array, triangles: Array, x0: float, y0: float, step: float, width: int,
           height: int, chunk: int = 200_000) -> HeightMap:
    """Rasterise ``triangles`` of frame ``coords`` (x right, y up, z front) into a height map of
    ``height`` × ``width`` pixels: a z-buffer that keeps the largest z."""
    depth = np.full(height * width, -np.inf)
    owner = np.full(height * width, -1, dtype=np.int64)
    bary = np.zeros((height * width, 2))
    px = (coords[:, 0] - x0) / step
    py = (y0 - coords[:, 1]) / step
    tri_px, tri_py, tri_z = px[triangles], py[triangles], coords[triangles, 2]
    bounds = [np.clip(f(a, axis=1), -1, n) for f, a, n in ((np.min, tri_px, width), (np.max, tri_px, width),
                                                             (np.min, tri_py, height), (np.max, tri_py, height))]
    counts = (np.maximum(bounds[1] - bounds[0], 0) + 1) * (np.maximum(bounds[3] - bounds[2], 0) + 1)
    # triangles in batches of about ``chunk`` candidate (triangle, pixel) pairs, so memory stays bounded
    label = (np.cumsum(counts) - counts) // chunk
    for group in np.unique(label):
        batch = np.nonzero(label == group)[0]
        tri, col, row, l1, l2 = covered_pixels(tri_px[batch], tri_py[batch], width, height)
        tri = batch[tri]
        z = (1.0 - l1 - l2) * tri_z[tri, 0] + l1 * tri_z[tri, 1] + l2 * tri_z[tri, 2]
        flat = row * width + col
        if len(flat) == 0:
            continue
        # z-buffer: sort by (pixel, z) and keep each pixel's last (largest) entry
        keys = np.lexsort((z, flat))
        flat, z, tri, l1, l2 = flat[keys], z[keys], tri[keys], l1[keys], l2[keys]
        last = np.append(flat[1:] != flat[:-1], True)
        flat, z, tri, l1, l2 = flat[last], z[last], tri[last], l1[last], l2[last]
        better = z > depth[flat]
        depth[flat[better]] = z[better]
        owner[flat[better]] = tri[better]
        bary[flat[better]] = np.column_stack([l1[better], l2[better]])
    depth[~np.isfinite(depth)] = np.nan
    return HeightMap(depth.reshape(height, width), owner.reshape(height, width), bary.reshape(height, width, 2),
                     x0, y0, step)
