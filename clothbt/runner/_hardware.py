"""`clothbt run --backend hardware`: the same trees on real devices, on the wall clock.

The adapters come from the robot file's `hardware:` section; a safety watchdog stops the
base and the arm when the tree stops ticking or a command goes stale. There is no ground
truth on hardware: the run folder reports the measured feature errors.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from ..bt import WallClock
from ._sim_session import running_leaf
from ._task_record import TaskRecord
from ._task_setup import build_task_context


class HardwareSession:
    """The `Backend` of `--backend hardware`: the adapters named in the robot file behind
    the safety watchdog, on the wall clock.

    Raises `clothbt.adapters.hardware.HardwareConfigError` (before any device moves) when
    the `hardware:` section is missing or names adapters that do not fit their Protocols.
    The watchdog's trips stop the run (status WATCHDOG, see `run()`); every trip is in the
    summary (`watchdog_trips`).
    """

    name = "hardware"

    def __init__(
        self, robot, scene, *, seed: int, period_s: float | None = None,
        max_time_s: float | None = None, clock=None,
        stage: Callable[[str], None] | None = None,
    ):  # fmt: skip
        from ..adapters.hardware import build_hardware_adapters, hardware_cloth_sensor

        stage = stage if stage is not None else (lambda message: None)
        self.robot = robot
        self.scene = scene
        self.period_s = period_s if period_s is not None else 1.0 / float(scene.camera.rate_hz)
        self.max_time_s = float(scene.max_time if max_time_s is None else max_time_s)
        stage("connecting to the hardware adapters named in the robot file")
        self.adapters = build_hardware_adapters(
            robot, scene=scene, clock=clock if clock is not None else WallClock()
        )
        self.clock = self.adapters.clock
        self.watchdog = self.adapters.watchdog
        self._record: _HardwareRecord | None = None
        self._error: float | None = None
        try:
            stage("measuring the arm's reach on the table (inverse kinematics)")
            adapters = self.adapters
            self.services = build_task_context(
                robot, scene, base=adapters.base, arm=adapters.arm, gripper=adapters.gripper,
                features=adapters.features, cloth=hardware_cloth_sensor(adapters, scene),
                clock=adapters.clock, control_period=self.period_s, seed=seed,
            )  # fmt: skip
        except BaseException:
            self.adapters.close()
            raise
        self._start = self.clock.now()

    def on_trip(self, callback: Callable[[str], None] | None) -> None:
        """Call `callback(reason)` when the safety watchdog stops the robot."""
        self.watchdog.on_trip = callback

    def start_recording(self, folder) -> None:
        record = TaskRecord(self.services, folder.file("time_series.csv"), ground_truth=False)
        self._record = _HardwareRecord(record)
        self._start = self.clock.now()
        self.watchdog.kick()  # armed from now: a first tick that never returns trips it

    def kick(self) -> None:
        self.watchdog.kick()

    def run_time_s(self) -> float:
        return self.clock.now() - self._start

    def feature_error_m(self) -> float | None:
        return self._error

    def on_tick(self, tree, ticks):
        self.watchdog.kick()
        now = self.run_time_s()
        if self._record is not None:
            self._error = self._record.tick(now, running_leaf(tree))
        tripped = self.watchdog.tripped
        if tripped:
            return "WATCHDOG", f"the safety watchdog stopped the robot: {tripped}"
        if now >= self.max_time_s:
            return "TIMEOUT", (f"max_time reached: {self.max_time_s:g} s of run time "
                               "(--max-time, else the scene's max_time)")  # fmt: skip
        return None

    def summarize(self, status: str) -> dict[str, Any]:
        summary: dict[str, Any] = {"robot": self.robot.name}
        if self._record is not None:
            summary.update(self._record.summary(self.scene))
        summary["watchdog_trips"] = [[round(t, 3), why] for t, why in self.watchdog.trips]
        return summary

    def close(self) -> None:
        self.watchdog.on_trip = None  # closing stops the robot: not a trip of the run
        try:
            if self._record is not None:
                self._record.record.close()
        finally:
            self.adapters.close()


class _HardwareRecord:
    """Measured errors of a hardware run (no ground truth), on top of the TaskRecord."""

    def __init__(self, record: TaskRecord):
        self.record = record
        self.initial: float | None = None
        self.final: float | None = None
        self.per_feature: dict[int, float] = {}
        self.time_to_tolerance: float | None = None
        self.duration = 0.0

    def tick(self, now: float, node: str) -> float | None:
        """Record one row; the stacked error when every feature is visible, else None."""
        task = self.record.task
        frame, measured, stacked = self.record.record(now, node)
        self.duration = now
        if len(measured) < len(task.targets):
            return None
        errors = task.feature_errors(frame)
        self.per_feature = {k: round(v, 5) for k, v in errors.items()}
        self.final = stacked
        if self.initial is None:
            self.initial = stacked
        if self.time_to_tolerance is None and max(errors.values()) <= task.scene.tolerance:
            self.time_to_tolerance = now
        return stacked

    def summary(self, scene) -> dict[str, Any]:
        return {
            "run_time_s": round(self.duration, 3),
            "initial_feature_error_m": _rounded(self.initial),
            "final_feature_error_m": _rounded(self.final),
            "per_feature_error_m": self.per_feature,
            "error_source": "measured (no ground truth on hardware)",
            "tolerance_m": scene.tolerance,
            "time_to_tolerance_s": self.time_to_tolerance,
            **self.record.summary(),
        }


def _rounded(value: float | None) -> float | None:
    return None if value is None or math.isnan(value) else round(value, 5)
