"""What the grasps so far achieved: never the same grasp again without progress, and
when to give up.

Each attempt is recorded with the task cost (m^2, see `grasp_choice.task_cost`) before it
and, once the next plan looks at the cloth, after it. A grasp point within `radius` of an
attempt that made no progress (the cost fell by less than `progress` of itself) is blocked
until the cloth has changed since: until the cost has fallen by that fraction below the
cost at that attempt (something else made progress). The run gives up when the last
`patience` attempts together made no progress.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Attempt:
    """grasp_xy: (2,) m; stop_xy: (2,) m, where the base stood; cost_before / cost_after:
    m^2 (after: None until judged); kind: "spread" or "unfold"; feature: the feature an
    unfold attempt was for."""

    grasp_xy: np.ndarray
    stop_xy: np.ndarray
    cost_before: float
    cost_after: float | None = None
    kind: str = "spread"
    feature: int | None = None
    hidden_before: int = 0
    hidden_after: int | None = None

    def progressed(self, fraction: float) -> bool | None:
        """None until judged; True when the cost fell by at least `fraction` of itself or
        (unfolding) fewer features are hidden."""
        if self.cost_after is None:
            return None
        if self.hidden_after is not None and self.hidden_after < self.hidden_before:
            return True
        return self.cost_after < (1.0 - fraction) * self.cost_before


@dataclass
class GraspHistory:
    radius: float = 0.06
    progress: float = 0.1
    patience: int = 4
    stop_radius: float = 0.25  # m: from the same stop, grasps this near one that failed
    same_stop: float = 0.1  # m: stops nearer than this are the same stop
    attempts: list[Attempt] = field(default_factory=list)

    @property
    def pending(self) -> Attempt | None:
        """The last attempt, if not judged yet."""
        if self.attempts and self.attempts[-1].cost_after is None:
            return self.attempts[-1]
        return None

    def start(self, attempt: Attempt) -> None:
        if self.pending is not None:
            raise RuntimeError("the previous attempt was not judged: call judge() first")
        self.attempts.append(attempt)

    def judge(self, cost_now: float, hidden_now: int = 0) -> Attempt | None:
        """Record the cost after the pending attempt (if any); returns it."""
        attempt = self.pending
        if attempt is not None:
            attempt.cost_after = float(cost_now)
            attempt.hidden_after = int(hidden_now)
        return attempt

    def _failed_on_unchanged_cloth(self, cost_now: float) -> Iterator[Attempt]:
        """The spreading attempts that made no progress, on a cloth that has not changed
        since (its cost has not fallen by `progress` below theirs before)."""
        for attempt in self.attempts:
            if attempt.kind != "spread" or attempt.progressed(self.progress) is not False:
                continue
            if cost_now > (1.0 - self.progress) * attempt.cost_before:
                yield attempt

    def blocked(self, grasp_xy: np.ndarray, cost_now: float) -> bool:
        """Whether grasping at `grasp_xy` (m) now would repeat a grasp that made no
        progress on a cloth that has not changed since."""
        point = np.asarray(grasp_xy, dtype=float)
        return any(
            float(np.linalg.norm(point - attempt.grasp_xy)) < self.radius
            for attempt in self._failed_on_unchanged_cloth(cost_now)
        )

    def blocked_from(
        self, stop_xy: np.ndarray, points_xy: np.ndarray, cost_now: float
    ) -> np.ndarray:
        """(m,) bool: which grasp points (m, 2) not to try from the stop at `stop_xy` (m):
        those within `stop_radius` of a grasp made from that stop that made no progress on
        a cloth that has not changed since. Dragging the same part of the cloth from the
        same side again mostly ends the same way (at the limit of the reach, or stagnating
        where the cloth will not follow); another stop, or another part, may serve."""
        points = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        out = np.zeros(len(points), dtype=bool)
        here = np.asarray(stop_xy, dtype=float)
        for attempt in self._failed_on_unchanged_cloth(cost_now):
            if float(np.linalg.norm(here - attempt.stop_xy)) < self.same_stop:
                out |= np.linalg.norm(points - attempt.grasp_xy, axis=1) < self.stop_radius
        return out

    def stuck(self) -> bool:
        """The last `patience` judged spreading attempts together made no progress (passes
        at a fold are counted apart, see `unfold_attempts`; one that brought a hidden
        feature to light starts the count afresh)."""
        judged: list[Attempt] = []
        for attempt in self.attempts:
            if attempt.cost_after is None:
                continue
            if attempt.kind != "spread":
                if (
                    attempt.hidden_after is not None
                    and attempt.hidden_after < attempt.hidden_before
                ):
                    judged = []  # the cloth shows more now: a new start
                continue
            judged.append(attempt)
        if len(judged) < self.patience:
            return False
        window = judged[-self.patience :]
        first, last = window[0].cost_before, window[-1].cost_after
        assert last is not None
        return last >= (1.0 - self.progress) * first

    def unfold_attempts(self, feature: int) -> int:
        return sum(1 for a in self.attempts if a.kind == "unfold" and a.feature == feature)


def distinct_positions(
    poses: list[tuple[float, float, float]], distance: float = 0.1, angle: float = 0.1745
) -> int:
    """How many of the poses (x m, y m, yaw rad) are distinct: a pose counts unless an
    earlier counted one lies within `distance` m and `angle` rad (10 degrees) of it."""
    kept: list[tuple[float, float, float]] = []
    for pose in poses:
        for other in kept:
            turn = abs((pose[2] - other[2] + np.pi) % (2.0 * np.pi) - np.pi)
            if np.hypot(pose[0] - other[0], pose[1] - other[1]) <= distance and turn <= angle:
                break
        else:
            kept.append((pose[0], pose[1], pose[2]))
    return len(kept)
