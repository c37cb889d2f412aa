"""Planar frames of a generated scene: table and cloth, both rectangles with a yaw."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def rotation(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True)
class Rectangle:
    """A rectangle in the world plane: `centre` (m), `yaw` (rad) of its local x axis,
    `size` (m) along its local x and y."""

    centre: np.ndarray
    yaw: float
    size: np.ndarray

    def to_world(self, local_xy: np.ndarray) -> np.ndarray:
        """(..., 2) local points -> world."""
        return np.asarray(local_xy, float) @ rotation(self.yaw).T + self.centre

    def to_local(self, world_xy: np.ndarray) -> np.ndarray:
        return (np.asarray(world_xy, float) - self.centre) @ rotation(self.yaw)

    def vector_to_world(self, local_vector: np.ndarray) -> np.ndarray:
        return np.asarray(local_vector, float) @ rotation(self.yaw).T

    def corners(self) -> np.ndarray:
        """(4, 2) world corners, counter-clockwise from local (-x, -y)."""
        hx, hy = 0.5 * self.size
        return self.to_world(np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]]))

    def inside_by(self, world_xy: np.ndarray) -> np.ndarray:
        """m by which points lie inside the rectangle (< 0: outside), per point."""
        local = self.to_local(world_xy)
        return np.min(0.5 * self.size - np.abs(local), axis=-1)


def uv_to_cloth(uv: np.ndarray, cloth_size: np.ndarray) -> np.ndarray:
    """uv (..., 2) -> cloth-frame xy (m), origin at the cloth centre (clothbt.config)."""
    return (np.asarray(uv, float) - 0.5) * cloth_size


def cloth_to_uv(local_xy: np.ndarray, cloth_size: np.ndarray) -> np.ndarray:
    return np.asarray(local_xy, float) / cloth_size + 0.5
