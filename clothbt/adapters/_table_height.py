"""A table-height sensor that reports a known height (the scene's, or a measured one)."""

from __future__ import annotations

import math


class KnownTableHeight:
    """Implements `TableHeightSensor` with a fixed height (m, world): for robots whose table
    height is measured beforehand, and for tests."""

    def __init__(self, height: float):
        if not math.isfinite(height):
            raise ValueError(f"table height must be a finite number of metres, got {height}")
        self.height = float(height)

    def table_height(self) -> float:
        return self.height
