"""What every robot backend records per tick and reports at the end: the base path, the
measured features (one time-series row), and the task log kept by the nodes."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..adapters import FeatureFrame
from ..task import TaskContext
from ._time_series import TimeSeriesRecorder


class TaskRecord:
    """Writes `time_series.csv` as the run goes (with a `gt_error` column when
    `ground_truth`) and sums the base path length (m)."""

    def __init__(self, task: TaskContext, csv_path: str | Path, ground_truth: bool):
        self.task = task
        self.series = TimeSeriesRecorder(csv_path, task.feature_ids(), ground_truth)
        self.path_length = 0.0
        self._last_pose: np.ndarray | None = None

    def record(
        self, now: float, node: str, gt_error: float | None = None
    ) -> tuple[FeatureFrame, dict[int, np.ndarray], float]:
        """One row; returns the frame, the visible features' xy and their stacked error."""
        task = self.task
        pose = np.array(task.base.pose())
        if self._last_pose is not None:
            self.path_length += float(np.linalg.norm(pose[:2] - self._last_pose[:2]))
        self._last_pose = pose
        frame = task.observe()  # the task's feature memory sees every frame
        measured = {int(fid): frame.xyz[i, :2] for i, fid in enumerate(frame.ids)
                    if frame.visible[i]}  # fmt: skip
        stacked = self.series.record(now, node, tuple(pose), measured, task.targets, gt_error)
        return frame, measured, stacked

    def summary(self) -> dict[str, Any]:
        """The summary fields both backends report: standing positions, grasps, path."""
        log = self.task.log
        return {
            "standing_positions": [list(np.round(p, 4)) for p in log.standing_positions],
            "grasp_attempts": log.grasp_attempts,
            "grasp_successes": log.grasp_successes,
            "base_path_length_m": round(self.path_length, 4),
            "events": [[round(t, 3), m] for t, m in log.events],
        }

    def close(self) -> None:
        self.series.close()
