"""What `run()` needs from a backend (sim, hardware, none), and the backend with no robot."""

from __future__ import annotations

from typing import Any, Protocol

from ..bt import Clock, ManualClock, Tree, WallClock
from ._run_folder import RunFolder

DEFAULT_RATE_NO_ROBOT_HZ = 100.0


class Backend(Protocol):
    """One run's world: its clock, what the nodes get as `services`, its records."""

    name: str

    @property
    def clock(self) -> Clock: ...

    @property
    def services(self) -> Any:
        """What the nodes get as `node.services`: the TaskContext (None without a robot)."""

    @property
    def period_s(self) -> float:
        """s of the clock between two ticks."""

    @property
    def max_time_s(self) -> float | None:
        """s of run time before the run stops with TIMEOUT (None: no limit)."""

    def start_recording(self, folder: RunFolder) -> None: ...

    def on_tick(self, tree: Tree, ticks: int) -> tuple[str, str] | None:
        """Record the tick; return (status, message) to stop the run."""

    def run_time_s(self) -> float: ...

    def feature_error_m(self) -> float | None: ...

    def summarize(self, status: str) -> dict[str, Any]: ...

    def close(self) -> None: ...


class NoRobot:
    """`--backend none`: the tree alone, on the wall clock or on simulated time."""

    name = "none"

    def __init__(self, clock: str, rate_hz: float | None, max_time_s: float | None):
        self.clock_kind = clock
        self.clock: Clock = ManualClock() if clock == "sim" else WallClock()
        self.services = None
        self.period_s = 1.0 / (rate_hz or DEFAULT_RATE_NO_ROBOT_HZ)
        self.max_time_s = max_time_s
        self._start = self.clock.now()

    def start_recording(self, folder: RunFolder) -> None:
        self._start = self.clock.now()

    def run_time_s(self) -> float:
        return self.clock.now() - self._start

    def feature_error_m(self) -> float | None:
        return None

    def on_tick(self, tree: Tree, ticks: int) -> tuple[str, str] | None:
        if self.max_time_s is not None and self.run_time_s() >= self.max_time_s:
            return "TIMEOUT", f"--max-time {self.max_time_s:g} s was reached"
        return None

    def summarize(self, status: str) -> dict[str, Any]:
        return {"clock": self.clock_kind, "run_time_s": round(self.run_time_s(), 6)}

    def close(self) -> None:
        pass
