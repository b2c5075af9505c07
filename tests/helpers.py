"""Small builders for test inputs: a flat grid OBJ and scene files written into a temporary folder."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def grid_obj(path: Path, n: int = 21, size: float = 2.0, bulge: float = 0.3) -> Path:
    """A gently domed n×n grid facing +Z over [-size/2, size/2]², with UVs; plus a back sheet at z = -1."""
    xs = np.linspace(-size / 2, size / 2, n)
    lines = []
    for sheet, z0 in enumerate((0.0, -1.0)):
        for j in range(n):
            for i in range(n):
                x, y = xs[i], xs[j]
                z = z0 + (bulge * (1 - (x * x + y * y) / (size * size / 2)) if sheet == 0 else 0.0)
                lines.append(f"v {x:.6f} {y:.6f} {z:.6f}")
    for j in range(n):
        for i in range(n):
            lines.append(f"vt {i / (n - 1):.6f} {j / (n - 1):.6f}")
    lines.append("o front")
    for sheet in (0, 1):
        if sheet == 1:
            lines.append("o back")
        base = sheet * n * n
        for j in range(n - 1):
            for i in range(n - 1):
                a = base + j * n + i + 1
                b, c, d = a + 1, a + n + 1, a + n
                ta, tb, tc, td = (v - base for v in (a, b, c, d))
                lines.append(f"f {a}/{ta} {b}/{tb} {c}/{tc} {d}/{td}")
    path.write_text("\n".join(lines) + "\n")
    return path


def write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


GRID_SCENE = """\
mesh:
  obj: grid.obj
  select: [front]
zones:
  - name: rect
    shape: rectangle
    corners: [[-0.5, 0.2, -0.2], [0.5, 0.2, -0.2], [0.5, 0.8, 0.6], [-0.5, 0.8, 0.6]]
    keys: {increase: Q, decrease: A}
  - name: tri
    shape: triangle
    corners: [[0.0, -0.3, 0.6], [0.8, 0.1, -0.2], [0.8, -0.7, -0.2]]
    keys: {increase: R, decrease: F}
  - name: overlap
    shape: rectangle
    corners: [[0.0, -0.6, -0.2], [0.7, -0.6, -0.2], [0.7, 0.5, 0.6], [0.0, 0.5, 0.6]]
"""


def grid_scene(folder: Path, text: str = GRID_SCENE) -> Path:
    grid_obj(folder / "grid.obj")
    return write(folder / "scene.yaml", text)
