"""What the task nodes report to the run summary."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class TaskLog:
    """Task-level facts the run summary reports (filled in by the nodes).

    standing_positions: (x m, y m, yaw rad) of each pose the base walked to, world frame.
    events: (clock time s, message), in the order they happened.
    """

    standing_positions: list[tuple[float, float, float]] = field(default_factory=list)
    grasp_attempts: int = 0
    grasp_successes: int = 0
    events: list[tuple[float, str]] = field(default_factory=list)

    def event(self, time_s: float, message: str) -> None:
        self.events.append((time_s, message))
