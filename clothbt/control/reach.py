"""How far the arm reaches on the table top, measured with the IK itself."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from .ik import DifferentialIk
from .kinematics import MobileManipulatorKinematics


def tabletop_reach(
    kinematics: MobileManipulatorKinematics,
    ik: DifferentialIk,
    home_angles: Sequence[float],
    base_pose: tuple[float, float, float],
    table_height: float,
) -> float:
    """m, how far from the arm base the tcp reaches on the table top pointing down.

    Measured with the IK itself (not a guess from link lengths): from `base_pose` (x m, y m,
    yaw rad, world), a binary search on the distance of a point 1 cm above the table (top at
    `table_height`, m) straight ahead of the arm base, each tried by closed-loop IK steps
    from the home angles (rad).
    """
    home = np.asarray(home_angles, float)
    q_home = kinematics.configuration(base_pose, home)
    arm_base = kinematics.arm_base_position_in_world(q_home)
    heading = np.array([math.cos(base_pose[2]), math.sin(base_pose[2]), 0.0])
    height = table_height + 0.01 - arm_base[2]
    period = ik.settings.dt

    def reaches(horizontal: float) -> bool:
        goal = arm_base + heading * horizontal + np.array([0.0, 0.0, height])
        q = home.copy()
        for _ in range(int(6.0 / period)):
            error = goal - kinematics.tcp_position_in_world(kinematics.configuration(base_pose, q))
            distance = float(np.linalg.norm(error))
            if distance < 0.005:
                return True
            result = ik.solve(kinematics.configuration(base_pose, q),
                              error / distance * min(0.2, 4.0 * distance))  # fmt: skip
            if result.ok:
                q = q + result.arm_joint_velocities * period
        return False

    low, high = 0.1, 1.2
    for _ in range(7):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if reaches(middle) else (low, middle)
    return math.hypot(low, height)
