"""Ground truth for the cloth sensor: the cloth's footprint on the table top, seen from
straight above (every triangle projected onto the table plane, their union clipped to the
table), as an outline and an area."""

from __future__ import annotations

import math

import cv2
import numpy as np

from clothbt.config import TableConfig

from ._cloth_mesh import ClothGrid

FOOTPRINT_CELL = 0.002  # m per raster cell


def cloth_footprint(
    vertices: np.ndarray, grid: ClothGrid, table: TableConfig, cell: float = FOOTPRINT_CELL
) -> tuple[np.ndarray, float]:
    """(outline (n, 2) m in the world, counter-clockwise; area m^2, holes filled) of the
    largest part of the cloth's footprint on the table top; ((0, 2), 0.0) if none."""
    centre = np.asarray(table.position, float)
    c, s = math.cos(table.yaw), math.sin(table.yaw)
    to_table = np.array([[c, s], [-s, c]])  # world -> table frame
    half = np.asarray(table.size, float) / 2.0
    width, height = (int(v) for v in np.ceil(np.asarray(table.size) / cell))
    local = (vertices[:, :2] - centre) @ to_table.T + half  # m from the table's corner
    shift = 4
    pixels = np.round((local / cell - 0.5) * (1 << shift)).astype(np.int32)
    mask = np.zeros((height, width), np.uint8)
    cv2.fillPoly(mask, list(pixels[grid.triangles]), 255, lineType=cv2.LINE_8, shift=shift)
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not contours:
        return np.zeros((0, 2)), 0.0
    largest = max(contours, key=cv2.contourArea).reshape(-1, 2).astype(float)
    # contour points are boundary cells' centres: the region reaches half a cell further
    xy_table = (largest + 0.5) * cell - half
    outline = xy_table @ to_table + centre
    x, y = outline[:, 0], outline[:, 1]
    area = 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    if area < 0:
        outline, area = outline[::-1], -area
    filled = np.zeros_like(mask)
    cv2.drawContours(filled, [largest.astype(np.int32)], -1, 255, thickness=cv2.FILLED)
    return np.ascontiguousarray(outline), float(np.count_nonzero(filled)) * cell * cell
