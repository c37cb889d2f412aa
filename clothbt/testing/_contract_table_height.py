"""The TableHeightSensor contract: finite heights in metres, near the table's."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

from clothbt.adapters import TableHeightSensor

from ._contract import (
    ClauseSkipped,
    Contract,
    ContractReport,
    expect,
    expect_timeout_reported,
    factory_name,
)


@dataclass
class TableHeightSensorContract(Contract[TableHeightSensor]):
    """Checks a `clothbt.adapters.TableHeightSensor` adapter.

    expected_height: m, the table top's true height in the world frame (None: any).
    tolerance_m: how far the mean of `samples` readings may be from it (catches mm-for-m and
      frame mistakes); each reading within 5 times that (sensor noise is allowed).
    """

    make_sensor: Callable[[], TableHeightSensor]
    expected_height: float | None = None
    tolerance_m: float = 0.02
    samples: int = 20
    make_unresponsive: Callable[[], TableHeightSensor] | None = None
    reply_timeout_s: float = 1.0

    CLAUSES: ClassVar[tuple[str, ...]] = (
        "height_is_a_finite_float",
        "height_is_near_the_table",
        "timeout_is_reported",
    )

    def _make(self) -> TableHeightSensor:
        return self.make_sensor()

    def _label(self) -> str:
        return f"TableHeightSensor adapter from {factory_name(self.make_sensor)}"

    def _clause_height_is_a_finite_float(self, sensor: TableHeightSensor) -> None:
        height = sensor.table_height()
        expect(
            isinstance(height, float) and math.isfinite(height),
            f"table_height() must return a finite float (m), got {height!r}",
        )

    def _clause_height_is_near_the_table(self, sensor: TableHeightSensor) -> None:
        if self.expected_height is None:
            raise ClauseSkipped("no expected_height given")
        readings = [float(sensor.table_height()) for _ in range(self.samples)]
        mean = sum(readings) / len(readings)
        expect(
            abs(mean - self.expected_height) <= self.tolerance_m,
            f"the mean of {len(readings)} readings is {mean:.4f} m, the table top is at "
            f"{self.expected_height:.4f} m (tolerance {self.tolerance_m:g} m): metres, world "
            "frame?",
        )
        worst = max(abs(r - self.expected_height) for r in readings)
        expect(
            worst <= 5.0 * self.tolerance_m,
            f"a reading is {worst:.4f} m off the table top's height",
        )

    def _clause_timeout_is_reported(self, sensor: TableHeightSensor) -> None:
        if self.make_unresponsive is None:
            raise ClauseSkipped("no make_unresponsive factory given")
        silent = self.make_unresponsive()
        expect_timeout_reported(silent.table_height, "table_height()", self.reply_timeout_s + 2.0)


def check_table_height_sensor(
    make_sensor: Callable[[], TableHeightSensor], **options: Any
) -> ContractReport:
    """Run every TableHeightSensor clause; raise `ContractViolation` listing the failures."""
    return TableHeightSensorContract(make_sensor, **options).check()
