"""Getting the arm out of the overhead camera's view before the robot looks at the cloth."""

from __future__ import annotations

import numpy as np

from ..adapters import FeatureFrame
from ._context import TaskContext

JOINT_GAIN = 3.0  # 1/s, joint-space P gain towards the survey angles
ARRIVED = 0.01  # rad, every joint within this of its survey angle


class SurveyPose:
    """Drive the arm to the robot's survey angles (`arm.survey`, default: home), then wait
    for a camera frame taken after it arrived: a frame from before may still show the arm
    over a marker (the sensor measures at its own rate).

    Call `step()` once per tick; it returns the fresh FeatureFrame once there, else None.
    """

    def __init__(self, task: TaskContext):
        self.task = task
        self._goal = np.asarray(task.robot.arm.survey_angles(), float)
        self._arrived_at: float | None = None

    def step(self) -> FeatureFrame | None:
        task = self.task
        if self._arrived_at is None:
            if not self._move():
                return None
            task.arm.stop()
            self._arrived_at = task.clock.now()
        frame = task.observe()
        return frame if frame.timestamp >= self._arrived_at else None

    def _move(self) -> bool:
        task = self.task
        error = self._goal - np.asarray(task.arm.joint_positions(), float)
        if float(np.max(np.abs(error))) < ARRIVED:
            return True
        task.arm.send_joint_velocities(JOINT_GAIN * error)  # the adapter clamps to the limits
        return False
