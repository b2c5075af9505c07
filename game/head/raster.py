"""Rasterising a triangle mesh into texture space: which 3D skin point each texel shows.

A direct barycentric rasteriser (numpy, vectorised over triangle/texel pairs) is ~50x faster than scattered
interpolation over the UVs and follows the mesh's own triangles (including the seam copies) exactly.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from engine.geometry.raster import covered_pixels

Array = np.ndarray


def rasterize(corner_uv: Array, corner_values: Array, size: int) -> Array:
    """Interpolate per-corner values over UV triangles into a (size, size, C) image (row 0 = v 1).

    corner_uv: (F, 3, 2) texture coordinates, corner_values: (F, 3, C). Texels no triangle covers (outside
    the UV island, e.g. past the seam) take the value of the nearest covered texel.
    """
    # triangles across the u seam carry u > 1 on some corners: draw them once more shifted by -1 so the
    # texels just right of u = 0 are covered too
    wraps = corner_uv[..., 0].max(axis=1) > 1.0
    if wraps.any():
        shifted = corner_uv[wraps] - [1.0, 0.0]
        corner_uv = np.concatenate([corner_uv, shifted])
        corner_values = np.concatenate([corner_values, corner_values[wraps]])
    px = corner_uv[..., 0] * size - 0.5  # texel centres at integer coordinates
    py = (1.0 - corner_uv[..., 1]) * size - 0.5
    tri, tx, ty, l1, l2 = covered_pixels(px, py, size, size)
    lam = np.column_stack([1.0 - l1 - l2, l1, l2])
    vals = np.einsum("nk,nkc->nc", lam, corner_values[tri])
    channels = corner_values.shape[2]
    out = np.zeros((size, size, channels))
    covered = np.zeros((size, size), bool)
    # shared edges write the same value twice; last write wins, which is deterministic
    out[ty, tx] = vals
    covered[ty, tx] = True
    if not covered.all():
        _, (iy, ix) = ndimage.distance_transform_edt(~covered, return_indices=True)
        out = out[iy, ix]
    return out
