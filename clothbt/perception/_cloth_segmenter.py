"""The cloth's region in an overhead image, segmented against the table top (OpenCV).

Within the table top's image (known from the camera's calibration and the table's
geometry), a pixel is cloth when its colour differs from the table's by more than
`min_difference` in CIE Lab (OpenCV's 8-bit scale) along a, b or half the lightness
(shading changes lightness more than hue), whichever differs most. The table's colour is
measured in every image, as the median of a band `ring_m` wide just inside the table's edge
(most of which the cloth leaves bare), unless it is given. Speckle is opened away and seams
closed; the largest region, its holes filled (markers, creases), is the cloth; its outer
contour, half a pixel out (contours run through the boundary pixels' centres) and
back-projected onto the table plane, is the outline.

Anything over the table that is not table-coloured counts as cloth: look with the arm out
of the camera's view (the robot's survey pose).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from ._errors import PerceptionError
from ._pinhole import PinholeCamera


@dataclass(frozen=True)
class ClothRegion:
    """The cloth seen in one image. `outline_xy` (n, 2) m on the plane, counter-clockwise
    seen from above (world z up), empty when no cloth is seen; `area_m2` what it encloses;
    `outline_px` (n, 2) the same points in the image (OpenCV pixel convention)."""

    outline_xy: np.ndarray
    area_m2: float
    outline_px: np.ndarray

    @classmethod
    def empty(cls) -> ClothRegion:
        return cls(np.zeros((0, 2)), 0.0, np.zeros((0, 2)))


def polygon_area(points_xy: np.ndarray) -> float:
    """Signed area (m^2) of a closed polygon: positive when counter-clockwise."""
    x, y = points_xy[:, 0], points_xy[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


class ClothSegmenter:
    """Finds the cloth on the table top `table_corners_xy` ((4, 2) m, world) at
    `plane_height` (m, world z of the cloth's top: table top plus cloth thickness) in
    images of `camera`."""

    def __init__(
        self,
        camera: PinholeCamera,
        table_corners_xy: np.ndarray,
        plane_height: float,
        *,
        table_colour_bgr: tuple[int, int, int] | None = None,
        min_difference: int = 18,
        ring_m: float = 0.03,
        min_area_m2: float = 0.005,
        simplify_px: float = 0.5,
    ):
        corners = np.asarray(table_corners_xy, dtype=float).reshape(-1, 2)
        if len(corners) < 3:
            raise PerceptionError("the table top needs at least 3 corners")
        self.camera = camera
        self.plane_height = float(plane_height)
        self.min_difference = int(min_difference)
        self.min_area_m2 = float(min_area_m2)
        self.simplify_px = float(simplify_px)
        top = np.column_stack([corners, np.full(len(corners), self.plane_height)])
        pixels, in_front = camera.project(top)
        if not in_front.all():
            raise PerceptionError("the table top is not in front of the camera")
        size = np.array([camera.width, camera.height])
        low = np.clip(np.floor(pixels.min(axis=0)).astype(int) - 1, 0, size)
        high = np.clip(np.ceil(pixels.max(axis=0)).astype(int) + 2, 0, size)
        if np.any(high - low < 2):
            raise PerceptionError("the table top is outside the camera's image")
        self.roi = (int(low[0]), int(low[1]), int(high[0]), int(high[1]))  # col0 row0 col1 row1
        shape = (self.roi[3] - self.roi[1], self.roi[2] - self.roi[0])
        top_mask = np.zeros(shape, np.uint8)
        polygon = np.round((pixels - low) * 16).astype(np.int32)  # 4 bits of sub-pixel
        cv2.fillPoly(top_mask, [polygon], 255, lineType=cv2.LINE_8, shift=4)
        self._table = np.asarray(cv2.erode(top_mask, np.ones((3, 3), np.uint8)))  # edges mix
        ring_px = max(2, round(ring_m * self._pixels_per_metre(pixels)))
        inner = cv2.erode(self._table, np.ones((2 * ring_px + 1,) * 2, np.uint8))
        ring = np.flatnonzero(((self._table > 0) & (inner == 0)).ravel())
        self._ring = ring[:: max(1, len(ring) // 4000)]  # a few thousand pixels are plenty
        self._table_lab: np.ndarray | None = None
        if table_colour_bgr is not None:
            bgr = np.asarray(table_colour_bgr, np.uint8).reshape(1, 1, 3)
            self._table_lab = cv2.cvtColor(bgr, cv2.COLOR_BGR2LAB).reshape(3)
        self._open = np.ones((3, 3), np.uint8)
        self._close = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5))

    def _pixels_per_metre(self, table_px: np.ndarray) -> float:
        middle = table_px.mean(axis=0, keepdims=True)
        centre = self.camera.back_project_to_plane(middle, self.plane_height)[0]
        shifted = centre + np.array([0.1, 0.0, 0.0])
        pixels, _ = self.camera.project(np.array([centre, shifted]))
        return float(np.linalg.norm(pixels[1] - pixels[0]) / 0.1)

    def table_colour_lab(self, lab_roi: np.ndarray) -> np.ndarray:
        """(3,) uint8 Lab (OpenCV 8-bit scale) of the table in this image."""
        if self._table_lab is not None:
            return self._table_lab
        return np.median(lab_roi.reshape(-1, 3)[self._ring], axis=0).astype(np.uint8)

    def mask(self, image: np.ndarray) -> np.ndarray:
        """uint8 (h, w) of the table's region of interest: 255 where cloth is."""
        col0, row0, col1, row1 = self.roi
        if image.shape[:2] != (self.camera.height, self.camera.width):
            raise PerceptionError(
                f"image is {image.shape[1]}x{image.shape[0]}, the camera "
                f"{self.camera.width}x{self.camera.height}"
            )
        roi = image[row0:row1, col0:col1]
        if roi.ndim == 2:
            roi = cv2.cvtColor(roi, cv2.COLOR_GRAY2BGR)
        lab = cv2.cvtColor(roi, cv2.COLOR_BGR2LAB)
        table = self.table_colour_lab(lab)
        scalar = (float(table[0]), float(table[1]), float(table[2]), 0.0)
        # a 4-tuple is OpenCV's Scalar (the stubs know only arrays)
        lightness, a, b = cv2.split(cv2.absdiff(lab, scalar))  # type: ignore[call-overload]
        difference = cv2.max(cv2.max(cv2.multiply(lightness, 0.5), a), b)
        _, cloth = cv2.threshold(difference, self.min_difference, 255, cv2.THRESH_BINARY)
        cloth = cv2.bitwise_and(cloth, self._table)
        cloth = cv2.morphologyEx(cloth, cv2.MORPH_OPEN, self._open)
        return cv2.morphologyEx(cloth, cv2.MORPH_CLOSE, self._close)

    def segment(self, image: np.ndarray) -> ClothRegion:
        """The largest cloth region of `image` (BGR or grey uint8, the camera's size)."""
        contours, _ = cv2.findContours(self.mask(image), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        if not contours:
            return ClothRegion.empty()
        largest = max(contours, key=cv2.contourArea)
        if self.simplify_px > 0:
            largest = cv2.approxPolyDP(largest, self.simplify_px, closed=True)
        if len(largest) < 3:
            return ClothRegion.empty()
        pixels = largest.reshape(-1, 2).astype(float) + np.array(self.roi[:2], float)
        pixels = _pushed_out(pixels, 0.5)  # contours run through the boundary pixels' centres
        points = self.camera.back_project_to_plane(pixels, self.plane_height)
        if not np.all(np.isfinite(points)):
            return ClothRegion.empty()
        outline = points[:, :2]
        area = polygon_area(outline)
        if area < 0:
            outline, pixels, area = outline[::-1], pixels[::-1], -area
        if area < self.min_area_m2:
            return ClothRegion.empty()
        return ClothRegion(np.ascontiguousarray(outline), area, np.ascontiguousarray(pixels))


def _pushed_out(polygon_px: np.ndarray, distance_px: float) -> np.ndarray:
    """The closed polygon with each vertex moved `distance_px` outwards, along the mean of
    its two edges' outward normals."""
    previous, following = np.roll(polygon_px, 1, axis=0), np.roll(polygon_px, -1, axis=0)
    edges_in, edges_out = polygon_px - previous, following - polygon_px
    normals = []
    for edge in (edges_in, edges_out):
        length = np.maximum(np.linalg.norm(edge, axis=1, keepdims=True), 1e-9)
        normals.append(np.column_stack([edge[:, 1], -edge[:, 0]]) / length)
    normal = normals[0] + normals[1]
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-9)
    outward = 1.0 if polygon_area(polygon_px) > 0 else -1.0  # image y points down
    return polygon_px + outward * distance_px * normal
