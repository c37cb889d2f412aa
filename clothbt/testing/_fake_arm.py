"""An arm that integrates joint velocity commands exactly, within speed and angle limits."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from clothbt.adapters import Clock

from ._fake_device import FakeDevice


class FakeArm(FakeDevice):
    """Implements `clothbt.adapters.Arm` on any clock.

    max_joint_velocity: rad/s per joint. A command beyond it is scaled down as a whole,
      so the direction in joint space is kept.
    lower, upper: rad, joint angle limits (default: none); a joint stops at its limit.
    home(): a straight line in joint space at the fastest allowed speed.
    """

    def __init__(
        self,
        clock: Clock,
        joint_names: Sequence[str],
        max_joint_velocity: Sequence[float],
        home: Sequence[float],
        *,
        start: Sequence[float] | None = None,
        lower: Sequence[float] | None = None,
        upper: Sequence[float] | None = None,
        home_tolerance: float = 1e-3,
        reply_timeout_s: float = 0.2,
    ):
        super().__init__(clock, "FakeArm", reply_timeout_s)
        n = len(joint_names)
        self._names = [str(name) for name in joint_names]
        self.max_joint_velocity = self._vector(max_joint_velocity, n, "max_joint_velocity")
        if np.any(self.max_joint_velocity <= 0.0):
            raise ValueError("max_joint_velocity must be > 0 rad/s for every joint")
        self._home = self._vector(home, n, "home")
        self._lower = self._vector(lower, n, "lower") if lower is not None else np.full(n, -np.inf)
        self._upper = self._vector(upper, n, "upper") if upper is not None else np.full(n, np.inf)
        self._q = self._vector(start if start is not None else home, n, "start")
        self._q = np.clip(self._q, self._lower, self._upper)
        self._dq = np.zeros(n)
        self._home_tolerance = float(home_tolerance)
        self._homing_from: tuple[float, np.ndarray, float] | None = None  # t0, q0, duration
        self._time = clock.now()

    @staticmethod
    def _vector(values: Sequence[float], n: int, what: str) -> np.ndarray:
        vector = np.asarray(values, dtype=float)
        if vector.shape != (n,):
            raise ValueError(f"{what} needs one value per joint ({n}), got shape {vector.shape}")
        return vector

    # -- Arm ----------------------------------------------------------------------------
    @property
    def joint_names(self) -> list[str]:
        return list(self._names)

    def joint_positions(self) -> np.ndarray:
        self._integrate(self._ask("joint_positions()"))
        return np.array(self._q, dtype=float)

    def send_joint_velocities(self, dq: np.ndarray) -> None:
        now = self._ask("send_joint_velocities()")
        command = np.asarray(dq, dtype=float)
        if command.shape != self._q.shape:
            raise ValueError(
                f"FakeArm: joint velocity command has shape {command.shape}, expected "
                f"({len(self._names)},) for joints {self._names}"
            )
        if not np.isfinite(command).all():
            raise ValueError(f"FakeArm: joint velocity command is not finite: {command.tolist()}")
        self._integrate(now)
        self._homing_from = None
        ratio = float(np.max(np.abs(command) / self.max_joint_velocity))
        self._dq = command / ratio if ratio > 1.0 else command

    def stop(self) -> None:
        self._integrate(self._ask("stop()"))
        self._homing_from = None
        self._dq = np.zeros_like(self._q)

    def home(self) -> None:
        now = self._ask("home()")
        self._integrate(now)
        self._dq = np.zeros_like(self._q)
        duration = float(np.max(np.abs(self._home - self._q) / self.max_joint_velocity))
        self._homing_from = (now, self._q.copy(), duration)

    def is_home(self) -> bool:
        self._integrate(self._ask("is_home()"))
        return bool(np.max(np.abs(self._q - self._home)) < self._home_tolerance)

    # -- integration --------------------------------------------------------------------
    def _integrate(self, now: float) -> None:
        dt = now - self._time
        self._time = now
        if dt <= 0.0:
            return
        if self._homing_from is not None:
            t0, q0, duration = self._homing_from
            progress = 1.0 if duration <= 0.0 else min(1.0, (now - t0) / duration)
            self._q = q0 + (self._home - q0) * progress
            if progress >= 1.0:
                self._homing_from = None
            return
        self._q = np.clip(self._q + self._dq * dt, self._lower, self._upper)
