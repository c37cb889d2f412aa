"""Has the controller stopped making progress? A sliding-window test on the task error."""

from __future__ import annotations

from collections import deque


class StagnationDetector:
    """The error (m) improved by less than `min_progress` (m) over the last `window_s` (s):
    a local minimum. Judged only once at least 90 % of a window of samples is in."""

    def __init__(self, window_s: float, min_progress: float) -> None:
        if window_s <= 0.0:
            raise ValueError(f"window_s must be > 0 (s), got {window_s}")
        self.window_s = float(window_s)
        self.min_progress = float(min_progress)
        self._history: deque[tuple[float, float]] = deque()

    def update(self, time_s: float, error: float) -> bool:
        """Add a sample (clock time s, error m); True when the error has stagnated."""
        history = self._history
        history.append((time_s, error))
        while history and time_s - history[0][0] > self.window_s:
            history.popleft()
        if time_s - history[0][0] < 0.9 * self.window_s:
            return False
        return history[0][1] - min(e for _, e in history) < self.min_progress

    def reset(self) -> None:
        self._history.clear()
