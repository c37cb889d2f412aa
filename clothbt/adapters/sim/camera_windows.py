"""Where in the image the markers can be: one small window per marker.

Rendering only these windows instead of the whole frame is what makes a simulated camera
affordable (TinyRenderer's cost grows with the pixels drawn). A window is the image box
of the cloth vertices around a marker, so it contains every pixel the marker could cover
whatever the cloth's shape; what the window shows (the marker, a fold covering it, the
gripper) is rendered, so detection still decides whether and where the marker is seen.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from clothbt.perception import PinholeCamera

from ._cloth_mesh import ClothGrid
from .camera_truth import interpolate, surface_points


@dataclass(frozen=True)
class PixelWindow:
    """Pixels col0 <= col < col1, row0 <= row < row1 of the full image."""

    col0: int
    row0: int
    col1: int
    row1: int

    @property
    def width(self) -> int:
        return self.col1 - self.col0

    @property
    def height(self) -> int:
        return self.row1 - self.row0

    def overlaps(self, other: PixelWindow) -> bool:
        return not (
            other.col0 >= self.col1
            or other.col1 <= self.col0
            or other.row0 >= self.row1
            or other.row1 <= self.row0
        )

    def union(self, other: PixelWindow) -> PixelWindow:
        return PixelWindow(
            min(self.col0, other.col0),
            min(self.row0, other.row0),
            max(self.col1, other.col1),
            max(self.row1, other.row1),
        )


class MarkerWindows:
    """Plans the windows from the cloth's current vertex positions.

    Each marker's square (with its quiet zone), `marker_extent_uv` wide in (u, v) around
    its centre in `marker_uv`, is mapped on the mesh piece by piece: inside a triangle
    the map is affine, so the square's image is bounded by the images of its corners,
    of the points where its sides cross triangle edges and of the mesh vertices inside
    it. Those points are fixed in uv; their positions are interpolated from the mesh
    every frame and projected. `margin_px` pads each window against rounding.
    The grid is `ClothGrid`'s: vertex (i, j) at uv (i / (nx-1), j / (ny-1)), cells split
    along one of their diagonals (both families of diagonal lines are crossed: extra
    points on the square's outline never loosen the bound).
    """

    def __init__(
        self,
        grid: ClothGrid,
        marker_uv: Mapping[int, Sequence[float]],
        marker_extent_uv: Sequence[float],
        margin_px: int = 2,
    ):
        half = 0.5 * np.asarray(marker_extent_uv, dtype=float)
        self._points: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        for marker, centre in marker_uv.items():
            samples = _outline_samples(grid, np.asarray(centre, dtype=float), half)
            self._points[int(marker)] = surface_points(grid.uv, grid.triangles, samples)
        self.margin_px = int(margin_px)

    def windows(self, vertex_positions: np.ndarray, camera: PinholeCamera) -> list[PixelWindow]:
        """Disjoint windows (clipped to the image) covering every marker's square;
        a marker entirely outside the image gets none."""
        found: list[PixelWindow] = []
        for indices, weights in self._points.values():
            pixels, in_front = camera.project(interpolate(vertex_positions, indices, weights))
            if not in_front.any():
                continue
            if not in_front.all():  # part of the square behind the camera: the whole image
                found.append(PixelWindow(0, 0, camera.width, camera.height))
                continue
            low = np.floor(pixels.min(axis=0)).astype(int) - self.margin_px
            high = np.ceil(pixels.max(axis=0)).astype(int) + 1 + self.margin_px
            window = PixelWindow(
                max(0, int(low[0])),
                max(0, int(low[1])),
                min(camera.width, int(high[0])),
                min(camera.height, int(high[1])),
            )
            if window.width > 0 and window.height > 0:
                found.append(window)
        return _merge_overlapping(found)


def _outline_samples(grid: ClothGrid, centre: np.ndarray, half: np.ndarray) -> np.ndarray:
    """uv points whose images bound the image of the square `centre` +- `half`."""
    low = np.clip(centre - half, 0.0, 1.0)
    high = np.clip(centre + half, 0.0, 1.0)
    corners = np.array([low, [high[0], low[1]], high, [low[0], high[1]]])
    cells = np.array([grid.nx - 1, grid.ny - 1], dtype=float)  # uv -> grid units
    points = [corners]
    for a, b in zip(corners, np.roll(corners, -1, axis=0), strict=True):
        # crossings with the lines i = const, j = const and the diagonals i -+ j = const
        ga, gb = a * cells, b * cells
        lines = ((ga[0], gb[0]), (ga[1], gb[1]), (ga[0] - ga[1], gb[0] - gb[1]),
                 (ga[0] + ga[1], gb[0] + gb[1]))  # fmt: skip
        for fa, fb in lines:
            if abs(fb - fa) < 1e-12:
                continue
            lo, hi = sorted((fa, fb))
            for k in range(int(np.ceil(lo)), int(np.floor(hi)) + 1):
                t = (k - fa) / (fb - fa)
                points.append((a + t * (b - a))[None])
    inside = np.all((grid.uv >= low - 1e-12) & (grid.uv <= high + 1e-12), axis=1)
    points.append(grid.uv[inside])
    return np.concatenate(points)


def _merge_overlapping(windows: list[PixelWindow]) -> list[PixelWindow]:
    merged = list(windows)
    changed = True
    while changed:
        changed = False
        for i in range(len(merged)):
            for j in range(i + 1, len(merged)):
                if merged[i].overlaps(merged[j]):
                    merged[i] = merged[i].union(merged.pop(j))
                    changed = True
                    break
            if changed:
                break
    return merged
