"""An orbit camera around a target, in the scene frame, and the matrices it gives (row-major numpy)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


def perspective(fov_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    f = 1.0 / math.tan(math.radians(fov_deg) / 2.0)
    return np.array([
        [f / aspect, 0, 0, 0],
        [0, f, 0, 0],
        [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
        [0, 0, -1, 0],
    ])


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray) -> np.ndarray:
    f = target - eye
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


@dataclass
class OrbitCamera:
    """yaw: degrees toward the head's left side (+right axis); pitch: degrees from above; distance in sizes."""

    frame: np.ndarray  # rows right, up, front
    target: np.ndarray
    size: float
    yaw: float = 0.0
    pitch: float = 0.0
    distance: float = 1.6
    fov: float = 30.0
    home: dict = field(default_factory=dict)
    roll: float = 0.0  # degrees about the viewing axis: the picture turns counter-clockwise (datasets vary it)

    def __post_init__(self) -> None:
        self.home = {"yaw": self.yaw, "pitch": self.pitch, "distance": self.distance, "target": self.target.copy()}

    def reset(self) -> None:
        self.yaw, self.pitch, self.distance = self.home["yaw"], self.home["pitch"], self.home["distance"]
        self.target = self.home["target"].copy()

    def eye(self) -> np.ndarray:
        right, up, front = self.frame
        y, p = math.radians(self.yaw), math.radians(self.pitch)
        direction = math.cos(p) * (math.sin(y) * right + math.cos(y) * front) + math.sin(p) * up
        return self.target + self.distance * self.size * direction

    def view(self) -> np.ndarray:
        m = look_at(self.eye(), self.target, self.frame[1])
        if self.roll:
            c, s = math.cos(math.radians(self.roll)), math.sin(math.radians(self.roll))
            m = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) @ m
        return m

    def projection(self, aspect: float) -> np.ndarray:
        d = self.distance * self.size
        return perspective(self.fov, aspect, max(d - self.size, d * 0.05), d + 2 * self.size)

    def rotate(self, dx_pixels: float, dy_pixels: float) -> None:
        self.yaw -= dx_pixels * 0.4
        self.pitch = max(-89.0, min(89.0, self.pitch - dy_pixels * 0.4))

    def zoom(self, steps: float) -> None:
        self.distance = max(0.3, min(8.0, self.distance * (0.9 ** steps)))

    def pan(self, dx_pixels: float, dy_pixels: float, viewport_height: int) -> None:
        view = self.view()
        scale = 2.0 * self.distance * self.size * math.tan(math.radians(self.fov) / 2) / max(viewport_height, 1)
        self.target = self.target - view[0, :3] * dx_pixels * scale - view[1, :3] * dy_pixels * scale


def front_target(points: np.ndarray, frame: np.ndarray, size: float) -> np.ndarray:
    """The default point a camera looks at: the middle of the points' box seen from the front, on the front-most
    surface there (the face, not the box's centre, which lies inside the head: ~10 cm behind ICT's face)."""
    coords = points @ np.ascontiguousarray(frame.T)
    centre = 0.5 * (coords.min(axis=0) + coords.max(axis=0))
    across = np.hypot(coords[:, 0] - centre[0], coords[:, 1] - centre[1])
    radius = 0.03 * size
    near = across <= radius
    while not near.any():  # a hole in the middle (a mask, a ring): widen until some surface is met
        radius *= 2.0
        near = across <= radius
    centre[2] = coords[near, 2].max()
    return centre @ frame
