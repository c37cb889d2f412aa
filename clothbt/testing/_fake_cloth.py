"""A cloth sensor reporting the polygon the test sets."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from clothbt.adapters import Clock, ClothObservation

from ._fake_device import FakeDevice


def _signed_area(outline: np.ndarray) -> float:
    x, y = outline[:, 0], outline[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


class FakeClothSensor(FakeDevice):
    """Implements `clothbt.adapters.ClothSensor` on any clock.

    outline_xy: (n, 2) m, world: the perceived cloth's outline (any orientation: it is
    reported counter-clockwise); None or fewer than 3 points: no cloth seen. Observations
    are stamped with the clock time of the call; `area_m2` is what the outline encloses.
    """

    def __init__(
        self, clock: Clock, outline_xy: np.ndarray | None = None, *, reply_timeout_s: float = 0.2
    ):
        super().__init__(clock, "FakeClothSensor", reply_timeout_s)
        self._outline = np.zeros((0, 2))
        self.set_outline(outline_xy)

    @classmethod
    def rectangle(
        cls, clock: Clock, centre_xy: Sequence[float], size: Sequence[float], yaw: float = 0.0
    ) -> FakeClothSensor:
        """A spread rectangular cloth of `size` (m) at `centre_xy` (m), turned by `yaw`."""
        return cls(clock, rectangle_outline(centre_xy, size, yaw))

    def set_outline(self, outline_xy: np.ndarray | None) -> None:
        if outline_xy is None:
            self._outline = np.zeros((0, 2))
            return
        outline = np.array(outline_xy, dtype=float).reshape(-1, 2)
        if not np.all(np.isfinite(outline)):
            raise ValueError("outline_xy must be finite (m)")
        if len(outline) >= 3 and _signed_area(outline) < 0:
            outline = outline[::-1]
        self._outline = outline

    def hide(self) -> None:
        """No cloth in view from now on (e.g. the camera is covered)."""
        self._outline = np.zeros((0, 2))

    def cloth(self) -> ClothObservation:
        now = self._ask("cloth()")
        if len(self._outline) < 3:
            return ClothObservation.nothing(now)
        return ClothObservation(now, self._outline.copy(), abs(_signed_area(self._outline)))


def rectangle_outline(
    centre_xy: Sequence[float], size: Sequence[float], yaw: float = 0.0
) -> np.ndarray:
    """(4, 2) m, counter-clockwise corners of a rectangle."""
    hx, hy = float(size[0]) / 2.0, float(size[1]) / 2.0
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = np.cos(yaw), np.sin(yaw)
    corners: np.ndarray = local @ np.array([[c, -s], [s, c]]).T + np.asarray(centre_xy, float)
    return corners
