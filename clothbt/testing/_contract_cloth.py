"""The ClothSensor contract: an observation in metres, on the table, counter-clockwise,
its area what its outline encloses, never blocking."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from clothbt.adapters import ClothObservation, ClothSensor

from ._contract import (
    ClauseSkipped,
    Contract,
    ContractReport,
    expect,
    expect_timeout_reported,
    factory_name,
)


def _signed_area(outline: np.ndarray) -> float:
    x, y = outline[:, 0], outline[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


@dataclass
class ClothSensorContract(Contract[ClothSensor]):
    """Checks a `clothbt.adapters.ClothSensor` adapter.

    table_corners_xy: (4, 2) m, the table top in the world (None: the outline is not
      checked against it); every outline point must lie on it, `margin_m` allowed.
    expected_area_m2: the cloth's area as the sensor should see it (None: not checked),
      within `area_tolerance` (relative): catches mm-for-m and pixel-for-metre mistakes.
    max_call_s: wall time a call may take (the sensor must not block on the camera).
    """

    make_sensor: Callable[[], ClothSensor]
    table_corners_xy: np.ndarray | Sequence[Sequence[float]] | None = None
    expected_area_m2: float | None = None
    area_tolerance: float = 0.15
    margin_m: float = 0.03
    max_call_s: float = 1.0
    make_unresponsive: Callable[[], ClothSensor] | None = None
    reply_timeout_s: float = 1.0

    CLAUSES: ClassVar[tuple[str, ...]] = (
        "observation_has_the_documented_shape",
        "outline_is_counter_clockwise_and_encloses_the_area",
        "contains_and_sample_agree_with_the_outline",
        "outline_lies_on_the_table",
        "area_is_the_cloth_s",
        "call_does_not_block",
        "timeout_is_reported",
    )

    def _make(self) -> ClothSensor:
        return self.make_sensor()

    def _label(self) -> str:
        return f"ClothSensor adapter from {factory_name(self.make_sensor)}"

    def _seen(self, sensor: ClothSensor) -> ClothObservation:
        observation = sensor.cloth()
        if len(observation.outline_xy) < 3:
            raise ClauseSkipped("the sensor sees no cloth (outline of fewer than 3 points)")
        return observation

    def _clause_observation_has_the_documented_shape(self, sensor: ClothSensor) -> None:
        observation = sensor.cloth()
        expect(
            isinstance(observation, ClothObservation),
            f"cloth() must return a ClothObservation, got {type(observation).__name__}",
        )
        outline = np.asarray(observation.outline_xy)
        expect(
            outline.ndim == 2 and outline.shape[1] == 2,
            f"outline_xy must be (n, 2), got shape {outline.shape}",
        )
        expect(bool(np.all(np.isfinite(outline))), "outline_xy holds NaN or inf")
        expect(
            isinstance(observation.timestamp, float) and math.isfinite(observation.timestamp),
            f"timestamp must be a finite float (s), got {observation.timestamp!r}",
        )
        area = observation.area_m2
        expect(
            isinstance(area, float) and math.isfinite(area) and area >= 0.0,
            f"area_m2 must be a finite float >= 0 (m^2), got {area!r}",
        )
        if len(outline) < 3:
            expect(area == 0.0, f"no outline but an area of {area} m^2")

    def _clause_outline_is_counter_clockwise_and_encloses_the_area(
        self, sensor: ClothSensor
    ) -> None:
        observation = self._seen(sensor)
        enclosed = _signed_area(np.asarray(observation.outline_xy, float))
        expect(
            enclosed > 0.0,
            f"the outline runs clockwise (signed area {enclosed:.4f} m^2); "
            "report it counter-clockwise seen from above",
        )
        expect(
            abs(observation.area_m2 - enclosed) <= 0.05 * enclosed + 1e-4,
            f"area_m2 is {observation.area_m2:.4f} m^2 but the outline encloses "
            f"{enclosed:.4f} m^2 (holes are removed: they should agree)",
        )

    def _clause_contains_and_sample_agree_with_the_outline(self, sensor: ClothSensor) -> None:
        observation = self._seen(sensor)
        spacing = math.sqrt(max(observation.area_m2, 1e-6)) / 20.0
        samples = observation.sample(spacing)
        expect(
            samples.ndim == 2 and samples.shape[1] == 2 and len(samples) > 0,
            f"sample({spacing:.3f}) returned shape {samples.shape}",
        )
        expect(
            bool(observation.contains(samples).all()), "contains() rejects points sample() returned"
        )
        # the samples cover the region: their count times the cell is about its area
        covered = len(samples) * spacing * spacing
        expect(
            abs(covered - observation.area_m2) <= 0.25 * observation.area_m2,
            f"sample({spacing:.3f}) covers {covered:.4f} m^2 of {observation.area_m2:.4f}",
        )
        outline = np.asarray(observation.outline_xy, float)
        far = outline.max(axis=0) + 1.0
        expect(not bool(observation.contains(far[None])[0]), "contains() accepts a far point")

    def _clause_outline_lies_on_the_table(self, sensor: ClothSensor) -> None:
        if self.table_corners_xy is None:
            raise ClauseSkipped("no table_corners_xy given")
        outline = np.asarray(self._seen(sensor).outline_xy, float)
        corners = np.asarray(self.table_corners_xy, float)
        centre = corners.mean(axis=0)
        axes = corners[[0, 1]] - corners[[1, 2]]
        lengths = np.linalg.norm(axes, axis=1)
        local = (outline - centre) @ (axes / lengths[:, None]).T
        beyond = float(np.max(np.abs(local) - lengths / 2.0))
        expect(
            beyond <= self.margin_m,
            f"an outline point lies {beyond:.3f} m beyond the table "
            "top: metres in the world frame?",
        )

    def _clause_area_is_the_cloth_s(self, sensor: ClothSensor) -> None:
        if self.expected_area_m2 is None:
            raise ClauseSkipped("no expected_area_m2 given")
        area = self._seen(sensor).area_m2
        expect(
            abs(area - self.expected_area_m2) <= self.area_tolerance * self.expected_area_m2,
            f"area_m2 is {area:.4f} m^2, the cloth's {self.expected_area_m2:.4f} m^2",
        )

    def _clause_call_does_not_block(self, sensor: ClothSensor) -> None:
        start = time.monotonic()
        for _ in range(3):
            sensor.cloth()
        elapsed = (time.monotonic() - start) / 3
        expect(
            elapsed <= self.max_call_s,
            f"cloth() took {elapsed:.3f} s a call (at most {self.max_call_s:g} s)",
        )

    def _clause_timeout_is_reported(self, sensor: ClothSensor) -> None:
        if self.make_unresponsive is None:
            raise ClauseSkipped("no make_unresponsive factory given")
        silent = self.make_unresponsive()
        expect_timeout_reported(silent.cloth, "cloth()", self.reply_timeout_s + 2.0)


def check_cloth_sensor(make_sensor: Callable[[], ClothSensor], **options: Any) -> ContractReport:
    """Run every ClothSensor clause; raise `ContractViolation` listing the failures."""
    return ClothSensorContract(make_sensor, **options).check()
