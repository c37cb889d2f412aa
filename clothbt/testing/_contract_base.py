"""The MobileBase contract: what every base adapter (fake, simulated, real) must do."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from clothbt.adapters import Clock, MobileBase

from ._contract import (
    ClauseSkipped,
    Contract,
    ContractReport,
    expect,
    expect_refused_or,
    expect_timeout_reported,
    factory_name,
    wait_until,
)


@dataclass(frozen=True)
class BaseLimits:
    """Speed limits of a base, in its own frame: m/s forward, m/s lateral, rad/s yaw."""

    linear: float
    lateral: float
    angular: float

    @classmethod
    def from_config(cls, planar_limits: Any) -> BaseLimits:
        """From a robot file's `base.max_velocity` (`clothbt.config.PlanarLimits`)."""
        return cls(planar_limits.linear, planar_limits.lateral, planar_limits.angular)

    def as_array(self) -> np.ndarray:
        return np.array([self.linear, self.lateral, self.angular], dtype=float)


@dataclass
class MobileBaseContract(Contract[MobileBase]):
    """Checks a `clothbt.adapters.MobileBase` adapter.

    make_base: returns the adapter (a fresh one, or the same one each time).
    clock: the clock the adapter runs on; `clock.sleep(s)` must let time pass (a wall
      clock on hardware, the simulation clock that steps physics, a ManualClock for fakes).
    limits: the speed limits the adapter promises to respect.
    make_unresponsive: returns an adapter whose device does not answer (e.g. pointed at
      an address nothing listens on); without it the timeout clause is skipped.
    reply_timeout_s: s the adapter may wait for its device before raising.
    command_s: s each motion is commanded for; resent every `command_period_s`.
    settle_s: s allowed to accelerate or brake (acceleration limits, tracking lag).
    speed_tolerance: relative overshoot allowed over a limit or a commanded speed.
    position_tolerance: m (and rad for yaw) of drift allowed when stopped.
    """

    make_base: Callable[[], MobileBase]
    clock: Clock
    limits: BaseLimits
    make_unresponsive: Callable[[], MobileBase] | None = None
    reply_timeout_s: float = 1.0
    command_s: float = 2.0
    command_period_s: float = 0.05
    settle_s: float = 0.5
    stand_up_timeout_s: float = 10.0
    speed_tolerance: float = 0.1
    position_tolerance: float = 0.005

    CLAUSES: ClassVar[tuple[str, ...]] = (
        "pose_is_consistent",
        "stands_up",
        "forward_command_moves_forward",
        "lateral_command_moves_sideways",
        "yaw_command_turns",
        "stop_stops",
        "over_limit_is_clamped_or_refused",
        "non_finite_command_is_refused",
        "timeout_is_reported",
    )

    def _make(self) -> MobileBase:
        return self.make_base()

    def _label(self) -> str:
        return f"MobileBase adapter from {factory_name(self.make_base)}"

    # -- helpers ------------------------------------------------------------------------
    def _read_pose(self, base: MobileBase) -> np.ndarray:
        pose = base.pose()
        expect(
            isinstance(pose, tuple) and len(pose) == 3,
            f"pose() must return a tuple (x m, y m, yaw rad), got {pose!r}",
        )
        values = np.array([float(v) for v in pose])
        expect(bool(np.isfinite(values).all()), f"pose() is not finite: {values.tolist()}")
        expect(
            -math.pi - 1e-6 <= values[2] <= math.pi + 1e-6,
            f"pose() yaw {values[2]:.4f} rad is not wrapped to [-pi, pi]",
        )
        return values

    def _ready(self, base: MobileBase) -> None:
        base.stand_up()
        standing = wait_until(
            self.clock, base.is_standing, self.stand_up_timeout_s, self.command_period_s
        )
        expect(
            standing, f"is_standing() still False {self.stand_up_timeout_s:g} s after stand_up()"
        )

    def _drive(self, base: MobileBase, twist: tuple[float, float, float], seconds: float) -> None:
        """Resend `twist` every command period for `seconds`, as a tree ticking would."""
        steps = max(1, round(seconds / self.command_period_s))
        for _ in range(steps):
            base.send_velocity(*twist)
            self.clock.sleep(self.command_period_s)

    def _brake(self, base: MobileBase) -> None:
        base.stop()
        self.clock.sleep(self.settle_s)

    def _displacement_in_start_frame(self, start: np.ndarray, end: np.ndarray) -> np.ndarray:
        """(forward m, left m, yaw rad) moved, in the base frame at `start`."""
        c, s = math.cos(start[2]), math.sin(start[2])
        dx, dy = end[0] - start[0], end[1] - start[1]
        dyaw = math.remainder(end[2] - start[2], 2.0 * math.pi)
        return np.array([c * dx + s * dy, -s * dx + c * dy, dyaw])

    def _check_motion(self, base: MobileBase, axis: int, what: str) -> None:
        self._ready(base)
        speed = 0.5 * float(self.limits.as_array()[axis])
        twist = [0.0, 0.0, 0.0]
        twist[axis] = speed
        start = self._read_pose(base)
        self._drive(base, (twist[0], twist[1], twist[2]), self.command_s)
        self._brake(base)
        moved = self._displacement_in_start_frame(start, self._read_pose(base))
        full = speed * (self.command_s + self.settle_s)  # upper bound: no ramp at all
        least = 0.5 * speed * self.command_s  # lower bound: generous for ramps and lag
        unit = "rad" if axis == 2 else "m"
        expect(
            least <= moved[axis] <= full * (1.0 + self.speed_tolerance) + self.position_tolerance,
            f"{what} at {speed:g} for {self.command_s:g} s moved {moved[axis]:.4f} {unit}; "
            f"expected between {least:.4f} and {full:.4f} {unit}",
        )
        if axis != 2:
            other = 1 - axis
            expect(
                abs(moved[other]) <= 0.2 * abs(moved[axis]) + self.position_tolerance,
                f"{what} also moved {moved[other]:.4f} m along the other axis "
                "(is the command taken in the base frame?)",
            )

    # -- clauses ------------------------------------------------------------------------
    def _clause_pose_is_consistent(self, base: MobileBase) -> None:
        base.stop()
        first = self._read_pose(base)
        again = self._read_pose(base)
        expect(
            np.allclose(first, again, atol=1e-9),
            f"two pose() reads with no time passing differ: {first.tolist()} vs {again.tolist()}",
        )
        self.clock.sleep(self.settle_s)
        still = self._read_pose(base)
        drift = float(np.max(np.abs(still - first)))
        expect(
            drift <= self.position_tolerance,
            f"a stopped base moved {drift:.4f} (m or rad) in {self.settle_s:g} s",
        )
        expect(isinstance(base.is_standing(), bool), "is_standing() must return a bool")

    def _clause_stands_up(self, base: MobileBase) -> None:
        self._ready(base)
        base.stand_up()  # asking again once standing is harmless
        expect(base.is_standing(), "is_standing() turned False after a second stand_up()")

    def _clause_forward_command_moves_forward(self, base: MobileBase) -> None:
        self._check_motion(base, 0, "send_velocity(vx, 0, 0)")

    def _clause_lateral_command_moves_sideways(self, base: MobileBase) -> None:
        if self.limits.lateral <= 0.0:
            raise ClauseSkipped("non-holonomic base (lateral limit 0)")
        self._check_motion(base, 1, "send_velocity(0, vy, 0)")

    def _clause_yaw_command_turns(self, base: MobileBase) -> None:
        self._check_motion(base, 2, "send_velocity(0, 0, wz)")

    def _clause_stop_stops(self, base: MobileBase) -> None:
        self._ready(base)
        limits = self.limits.as_array()
        self._drive(base, (0.5 * limits[0], 0.5 * limits[1], 0.5 * limits[2]), self.settle_s)
        base.stop()
        self.clock.sleep(self.settle_s)  # braking allowed
        stopped = self._read_pose(base)
        self.clock.sleep(self.command_s)
        later = self._read_pose(base)
        drift = self._displacement_in_start_frame(stopped, later)
        expect(
            float(np.max(np.abs(drift))) <= self.position_tolerance,
            f"after stop() and {self.settle_s:g} s to brake, the base still moved "
            f"{np.round(drift, 4).tolist()} (m, m, rad) in {self.command_s:g} s",
        )

    def _clause_over_limit_is_clamped_or_refused(self, base: MobileBase) -> None:
        self._ready(base)
        limits = self.limits.as_array()
        for axis, name in enumerate(("vx", "vy", "wz")):
            command: tuple[float, float, float]
            if limits[axis] <= 0.0 and axis == 1:
                command = (0.0, 0.3, 0.0)  # any sideways command exceeds a 0 limit
            else:
                over = [3.0 * float(limits[i]) if i == axis else 0.0 for i in range(3)]
                command = (over[0], over[1], over[2])

            def send(c: tuple[float, float, float] = command) -> None:
                base.send_velocity(*c)

            refused = expect_refused_or(send, f"send_velocity{command}")
            if refused:
                continue
            self._drive(base, command, self.settle_s)  # reach the clamped speed
            start = self._read_pose(base)
            self._drive(base, command, self.command_s)
            moved = self._displacement_in_start_frame(start, self._read_pose(base))
            self._brake(base)
            speed = abs(moved[axis]) / self.command_s
            allowed = limits[axis] * (1.0 + self.speed_tolerance) + (
                self.position_tolerance / self.command_s
            )
            expect(
                speed <= allowed,
                f"send_velocity{tuple(round(c, 3) for c in command)} ({name} at 3x its limit "
                f"{limits[axis]:g}) moved at {speed:.4f}; clamp to the limit or refuse it",
            )

    def _clause_non_finite_command_is_refused(self, base: MobileBase) -> None:
        self._ready(base)
        start = self._read_pose(base)
        refused = expect_refused_or(
            lambda: base.send_velocity(math.nan, 0.0, 0.0), "send_velocity(nan, 0, 0)"
        )
        self.clock.sleep(self.command_period_s)
        end = self._read_pose(base)  # finite, whatever happened
        if not refused:
            moved = float(np.max(np.abs(self._displacement_in_start_frame(start, end))))
            expect(
                moved <= self.position_tolerance,
                f"send_velocity(nan, 0, 0) was accepted and the base moved {moved:.4f}",
            )
        base.stop()

    def _clause_timeout_is_reported(self, base: MobileBase) -> None:
        if self.make_unresponsive is None:
            raise ClauseSkipped("no make_unresponsive factory given")
        silent = self.make_unresponsive()
        limit = self.reply_timeout_s + 2.0
        expect_timeout_reported(silent.pose, "pose()", limit)
        expect_timeout_reported(
            lambda: silent.send_velocity(0.0, 0.0, 0.0), "send_velocity(0, 0, 0)", limit
        )
        expect_timeout_reported(silent.stop, "stop()", limit)
        expect_timeout_reported(silent.is_standing, "is_standing()", limit)


def check_mobile_base(
    make_base: Callable[[], MobileBase], clock: Clock, limits: BaseLimits, **options: Any
) -> ContractReport:
    """Run every MobileBase clause; raise `ContractViolation` listing the failures.
    `options` are the other fields of `MobileBaseContract`."""
    return MobileBaseContract(make_base, clock, limits, **options).check()
