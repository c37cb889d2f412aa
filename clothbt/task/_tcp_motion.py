"""Moving the tool point with the arm: a thin wrapper of the differential-IK QP."""

from __future__ import annotations

import numpy as np

from ._context import TaskContext


class TcpMotion:
    """Commands the arm so that the tcp moves with a velocity, or towards a point.

    Velocities are in the world frame (m/s); the base is assumed static (the IK solver
    compensates nothing). When the QP fails, the arm is stopped (never a garbage command).
    """

    def __init__(self, task: TaskContext):
        self.task = task

    def tcp_position(self) -> np.ndarray:
        """(3,) m, tcp in the world frame."""
        return self.task.tcp_position()

    def arm_base_position(self) -> np.ndarray:
        """(3,) m, the arm's root in the world frame."""
        return self.task.arm_base_position()

    def move_with(self, velocity_in_world: np.ndarray) -> bool:
        """Send joint velocities realising this tcp velocity; False if the QP failed."""
        task = self.task
        result = task.ik.solve(task.configuration(), np.asarray(velocity_in_world, float))
        if not result.ok:
            task.arm.stop()
            return False
        task.arm.send_joint_velocities(result.arm_joint_velocities)
        return True

    def move_towards(
        self, goal_in_world: np.ndarray, max_speed: float, tolerance: float, gain: float = 4.0
    ) -> bool:
        """One step towards `goal_in_world` (m); True (and the arm stopped) once within
        `tolerance` (m). Speed: `gain` (1/s) times the distance, at most `max_speed` (m/s)."""
        error = np.asarray(goal_in_world, float) - self.tcp_position()
        distance = float(np.linalg.norm(error))
        if distance <= tolerance:
            self.task.arm.stop()
            return True
        speed = min(max_speed, gain * distance)
        self.move_with(error * (speed / distance))
        return False

    def stop(self) -> None:
        self.task.arm.stop()
