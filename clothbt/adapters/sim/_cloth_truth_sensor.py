"""A cloth sensor from the simulated mesh: the ground-truth counterpart of the camera's."""

from __future__ import annotations

from typing import TYPE_CHECKING

import cv2
import numpy as np

from clothbt.adapters._cloth import ClothObservation

if TYPE_CHECKING:
    from ._world import SimWorld

CELL = 0.005  # m, raster cell of the top-down silhouette


class GroundTruthClothSensor:
    """Implements `clothbt.adapters.ClothSensor` from the world's mesh: the silhouette of
    every cloth triangle seen from above, rasterised at `cell` m; the outline of its largest
    region (OpenCV contours), the region's area without holes. Only the part over the table
    top counts (the camera's segmentation sees cloth against the table). Measures at most
    once per physics step."""

    def __init__(self, world: SimWorld, cell: float = CELL):
        self._world = world
        self._cell = float(cell)
        table = world.scene_config.table
        self._centre = np.array(table.position, dtype=float)
        c, s = np.cos(table.yaw), np.sin(table.yaw)
        self._table_to_world = np.array([[c, -s], [s, c]])
        self._half = np.array(table.size, dtype=float) / 2.0
        width, height = np.ceil(np.array(table.size) / self._cell).astype(int)
        self._mask = np.zeros((int(height), int(width)), dtype=np.uint8)
        self._triangles = world.cloth_grid.triangles
        self._last: ClothObservation | None = None

    def cloth(self) -> ClothObservation:
        now = self._world.time
        if self._last is not None and self._last.timestamp == now:
            return self._last
        xy = self._world.cloth_vertices()[:, :2]
        local = (xy - self._centre) @ self._table_to_world + self._half  # table corner frame
        shift = 4
        pixels = np.round((local / self._cell - 0.5) * (1 << shift)).astype(np.int32)
        self._mask[:] = 0
        cv2.fillPoly(self._mask, list(pixels[self._triangles]), 1, cv2.LINE_8, shift)
        contours, _ = cv2.findContours(self._mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        if not contours:
            outline, area = np.zeros((0, 2)), 0.0
        else:
            largest = max(contours, key=cv2.contourArea)
            region = np.zeros_like(self._mask)
            cv2.drawContours(region, [largest], -1, 1, thickness=cv2.FILLED)
            area = float(np.count_nonzero(region)) * self._cell * self._cell
            corners = (largest.reshape(-1, 2).astype(float) + 0.5) * self._cell - self._half
            outline = corners @ self._table_to_world.T + self._centre
            if _signed_area(outline) < 0.0:
                outline = outline[::-1].copy()
        self._last = ClothObservation(now, outline, area)
        return self._last


def _signed_area(polygon: np.ndarray) -> float:
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
