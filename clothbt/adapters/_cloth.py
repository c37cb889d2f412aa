"""The cloth region as perceived from above: what a cloth sensor reports (INTERFACES 3)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class ClothObservation:
    """The perceived cloth at `timestamp` (s, clock time of the image).

    outline_xy: (n, 2) m, world frame, on the table plane: the outer boundary of the largest
      cloth region, a closed polygon (last vertex joins the first), counter-clockwise.
    area_m2: m^2, area of the perceived region (holes removed).
    """

    timestamp: float
    outline_xy: np.ndarray
    area_m2: float

    def contains(self, points_xy: np.ndarray) -> np.ndarray:
        """(m,) bool: which points (m, 2) lie inside the outline (even-odd rule)."""
        p = self.outline_xy
        q = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        a, b = p, np.roll(p, -1, axis=0)
        qy = q[:, 1:2]
        straddles = (a[:, 1] > qy) != (b[:, 1] > qy)
        dy = np.where(b[:, 1] == a[:, 1], 1.0, b[:, 1] - a[:, 1])
        x_cross = a[:, 0] + (qy - a[:, 1]) * (b[:, 0] - a[:, 0]) / dy
        return np.count_nonzero(straddles & (q[:, 0:1] < x_cross), axis=1) % 2 == 1

    def sample(self, spacing_m: float) -> np.ndarray:
        """(m, 2) m: points of a square grid of `spacing_m` (aligned to multiples of it)
        inside the outline."""
        if not spacing_m > 0.0:
            raise ValueError(f"spacing must be > 0 m, got {spacing_m}")
        low = np.floor(self.outline_xy.min(axis=0) / spacing_m) * spacing_m
        high = self.outline_xy.max(axis=0)
        xs = np.arange(low[0], high[0] + spacing_m, spacing_m)
        ys = np.arange(low[1], high[1] + spacing_m, spacing_m)
        grid = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
        return grid[self.contains(grid)]


@runtime_checkable
class ClothSensor(Protocol):
    def cloth(self) -> ClothObservation:
        """The latest perceived cloth (not blocking)."""
        ...
