"""What a run tells whoever watches it: `ProgressSink` (start-up steps, one update per
tick, warnings), a plain-text sink, and the end-of-run summary table."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from typing import Any, Protocol, TextIO, runtime_checkable


@dataclass(frozen=True)
class TickProgress:
    """The state of a run after a tick."""

    ticks: int
    time_s: float  # s of run time on the tree's clock (simulated time in simulation)
    wall_time_s: float  # s since the first tick
    node: str  # the deepest RUNNING node's name ("" when none runs)
    error_m: float | None  # m, stacked feature error (None: no robot or not measured)
    max_time_s: float | None  # s, the run's time limit (None: none)


@runtime_checkable
class ProgressSink(Protocol):
    """Receives what a run is doing. `run(request, progress=None)` is silent."""

    def stage(self, message: str) -> None:
        """A start-up step begins (loading files, building the world, ...)."""

    def warning(self, message: str) -> None:
        """Something the user should know that does not stop the run."""

    def update(self, state: TickProgress) -> None:
        """Called after every tick."""

    def close(self) -> None:
        """The run is over (before the summary is printed)."""


class SilentProgress:
    """A ProgressSink that shows nothing."""

    def stage(self, message: str) -> None:
        pass

    def warning(self, message: str) -> None:
        pass

    def update(self, state: TickProgress) -> None:
        pass

    def close(self) -> None:
        pass


class TextProgress:
    """Start-up steps as lines with their duration; during the run one line redrawn at
    most `hz` times a second on a terminal, elsewhere (CI logs) a line every `log_every_s`
    of run time."""

    def __init__(self, stream: TextIO | None = None, hz: float = 5.0, log_every_s: float = 10.0):
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._period = 1.0 / hz
        self._log_every = log_every_s
        self._last_draw = 0.0
        self._last_log = -1e9
        self._stage_started: float | None = None
        self._drawn = False

    def stage(self, message: str) -> None:
        self._end_stage()
        self.stream.write(f"{message} ...")
        self.stream.flush()
        self._stage_started = time.monotonic()

    def _end_stage(self) -> None:
        if self._stage_started is not None:
            self.stream.write(f" {time.monotonic() - self._stage_started:.1f} s\n")
            self._stage_started = None

    def warning(self, message: str) -> None:
        self._end_stage()
        self.stream.write(f"warning: {message}\n")

    def update(self, state: TickProgress) -> None:
        self._end_stage()
        error = "-" if state.error_m is None else f"{state.error_m:.3f} m"
        limit = "" if state.max_time_s is None else f"/{state.max_time_s:.0f}"
        line = f"t={state.time_s:7.2f}{limit} s  node={state.node or '-':<26} error={error}"
        if self.tty:
            now = time.monotonic()
            if now - self._last_draw >= self._period:
                self._last_draw = now
                self.stream.write("\r" + line.ljust(78))
                self.stream.flush()
                self._drawn = True
        elif state.time_s - self._last_log >= self._log_every:
            self._last_log = state.time_s
            self.stream.write(line + "\n")

    def close(self) -> None:
        self._end_stage()
        if self._drawn:
            self.stream.write("\n")
            self._drawn = False


SUMMARY_ROWS = [
    ("status", "status", "{}"),
    ("", "status_meaning", "{}"),
    ("sim time", "sim_time_s", "{:.1f} s"),
    ("run time", "run_time_s", "{:.1f} s"),
    ("wall time", "wall_time_s", "{:.1f} s"),
    ("feature error", "initial_feature_error_m", "{:.4f} m at start"),
    ("", "final_feature_error_m", "{:.4f} m at end"),
    ("worst feature", "max_feature_error_m", "{:.4f} m"),
    ("time to tolerance", "time_to_tolerance_s", "{:.1f} s"),
    ("coverage", "coverage", "{:.3f}"),
    ("standing positions", "standing_positions", "{}"),
    ("grasp attempts", "grasp_attempts", "{}"),
    ("base path", "base_path_length_m", "{:.2f} m"),
    ("seed", "seed", "{}"),
]


def summary_table(summary: dict[str, Any]) -> str:
    lines = []
    for label, key, fmt in SUMMARY_ROWS:
        value = summary.get(key)
        if value is None:
            continue
        if key == "standing_positions":
            value = len(value)
        lines.append(f"  {label:<20} {fmt.format(value)}")
    return "\n".join(lines)
