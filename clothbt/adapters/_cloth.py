"""The cloth itself, as a sensor perceives it: its region on the table plane."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class ClothObservation:
    """One perception of the cloth lying on the table.

    timestamp: s, clock time of the image.
    outline_xy: (n, 2) m, world frame, on the table plane: the outer boundary of the
        largest cloth region, a closed polygon (the last vertex joins the first),
        counter-clockwise seen from above; (0, 2) when no cloth is seen.
    area_m2: area of the perceived region, holes removed (what the outline encloses).

    A fold shows here: the region is smaller than the spread cloth by the folded part,
    and the outline misses the folded corner (see `clothbt.perception.missing_from`).
    """

    timestamp: float
    outline_xy: np.ndarray
    area_m2: float

    def __post_init__(self) -> None:
        outline = np.asarray(self.outline_xy, dtype=float).reshape(-1, 2)
        object.__setattr__(self, "outline_xy", outline)

    @cached_property
    def _edges(self) -> tuple[np.ndarray, np.ndarray]:
        return self.outline_xy, np.roll(self.outline_xy, -1, axis=0)

    @classmethod
    def nothing(cls, timestamp: float) -> ClothObservation:
        """No cloth in view."""
        return cls(float(timestamp), np.zeros((0, 2)), 0.0)

    @property
    def seen(self) -> bool:
        return len(self.outline_xy) >= 3

    def contains(self, points_xy: np.ndarray) -> np.ndarray:
        """(m,) bool: which world xy points (m, 2) lie inside the outline (even-odd rule)."""
        points = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        if not self.seen:
            return np.zeros(len(points), dtype=bool)
        a, b = self._edges
        px, py = points[:, 0:1], points[:, 1:2]  # (m, 1) against (n,) edges
        straddles = (a[:, 1] > py) != (b[:, 1] > py)
        with np.errstate(divide="ignore", invalid="ignore"):
            crossing_x = a[:, 0] + (py - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        crossings = np.count_nonzero(straddles & (px < crossing_x), axis=1)
        return crossings % 2 == 1

    def sample(self, spacing_m: float) -> np.ndarray:
        """(m, 2) world xy points inside the outline on a square grid `spacing_m` apart,
        aligned with the world axes (row by row, x fastest)."""
        if spacing_m <= 0.0:
            raise ValueError(f"spacing_m must be > 0 (got {spacing_m})")
        if not self.seen:
            return np.zeros((0, 2))
        low, high = self.outline_xy.min(axis=0), self.outline_xy.max(axis=0)
        xs = np.arange(low[0] + 0.5 * spacing_m, high[0], spacing_m)
        ys = np.arange(low[1] + 0.5 * spacing_m, high[1], spacing_m)
        grid = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
        return grid[self.contains(grid)]


@runtime_checkable
class ClothSensor(Protocol):
    def cloth(self) -> ClothObservation:
        """The latest perceived cloth (not blocking)."""
        ...
