"""How far each shipped robot reaches into a table from a long side, as clothbt measures it.

The nodes plan with `TaskContext.reach`: 95 % of `clothbt.control.tabletop_reach` (closed-
loop IK on the robot's Pinocchio model, the tool pointing down 1 cm above the top), from
the standing poses of `clothbt.control.standing_pose_for_grasp`: the base facing a side,
its front `safe_distance` + 2 cm from the table. The tool then covers a band of the table
`horizontal reach - setback` deep along that side, the setback being the arm base's
distance from the edge. Measured once per robot and table height and cached (about 1 s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from clothbt.config import RobotConfig, load_robot

ROBOTS_DIR = Path(__file__).resolve().parents[2] / "robots"
SHIPPED_ROBOTS = ("a1_gluon", "husky_xarm6")
REACH_FACTOR = 0.95  # TaskContext.reach = 0.95 * tabletop_reach (clothbt.runner's set-up)
STANDING_CLEARANCE = 0.02  # m beyond safe_distance: standing_pose_for_grasp's default


@dataclass(frozen=True)
class RobotGeometry:
    """`footprint` (m): the base's length and width; `arm_base` (m): the first arm joint
    in the base frame (x forward, z up) with the arm at home."""

    name: str
    footprint: tuple[float, float]
    arm_base: tuple[float, float, float]

    def front(self) -> float:
        """m from the base centre to its front (the base faces the table)."""
        return 0.5 * self.footprint[0]

    def setback(self, safe_distance: float) -> float:
        """m from the table edge to the arm base at a standing pose."""
        return safe_distance + STANDING_CLEARANCE + self.front() - self.arm_base[0]


def robot_file(name: str) -> Path:
    path = ROBOTS_DIR / f"{name}.yaml"
    if not path.is_file():
        raise FileNotFoundError(
            f"robot file {path} not found: the scene generator measures the shipped robots "
            f"({', '.join(SHIPPED_ROBOTS)}) and needs the repository's robots/ folder"
        )
    return path


@cache
def shipped_robot(name: str) -> RobotConfig:
    return load_robot(robot_file(name))


@cache
def robot_geometry(name: str) -> RobotGeometry:
    robot = shipped_robot(name)
    kinematics = _kinematics(name)
    home = np.asarray(robot.arm.home, float)
    arm_base = kinematics.arm_base_position_in_world(kinematics.configuration((0, 0, 0), home))
    return RobotGeometry(
        name,
        (float(robot.base.footprint[0]), float(robot.base.footprint[1])),
        (float(arm_base[0]), float(arm_base[1]), float(arm_base[2])),
    )


@cache
def planning_reach(name: str, table_height: float) -> float:
    """m, `TaskContext.reach` of robot `name` at a table `table_height` m high."""
    from clothbt.config import TableConfig
    from clothbt.control import DifferentialIk, DifferentialIkSettings, TableTop, tabletop_reach

    robot = shipped_robot(name)
    kinematics = _kinematics(name)
    table = TableTop.from_config(TableConfig(size=(2.0, 1.0), height=table_height))
    ik = DifferentialIk(kinematics, table, DifferentialIkSettings(dt=1.0 / 30.0))
    # facing +y from 1.5 m away: the measurement depends on the height alone
    start = (0.0, -1.5, math.pi / 2)
    return REACH_FACTOR * tabletop_reach(kinematics, ik, robot.arm.home, start, table_height)


def depth_reached(name: str, table_height: float, safe_distance: float) -> float:
    """m into the table from a side that robot `name`'s tool reaches at best."""
    geometry = robot_geometry(name)
    drop = table_height + 0.01 - geometry.arm_base[2]
    reach = planning_reach(name, table_height)
    horizontal = math.sqrt(max(0.0, reach**2 - drop**2))
    return horizontal - geometry.setback(safe_distance)


@cache
def _kinematics(name: str):
    from clothbt.control.kinematics import (
        MobileManipulatorKinematics,
        description_from_robot_config,
    )

    return MobileManipulatorKinematics(description_from_robot_config(shipped_robot(name)))


def long_side_standing_pose(scene, point_xyz, robot_name: str) -> np.ndarray | None:
    """The standing pose beside a long side of `scene`'s table from which robot
    `robot_name` reaches `point_xyz` (m, world), as the nodes choose it
    (`standing_pose_for_grasp` with the planning reach); None if no long side serves.

    Solved in the table's frame, where a workspace spanning the table's length (plus the
    base's front) keeps the short sides' poses out."""
    from clothbt.control import (
        BaseKeepOut,
        TableTop,
        UnreachableGoalError,
        Workspace,
        standing_pose_for_grasp,
    )

    table = TableTop.from_config(scene.table)
    local = table.points_in_table(np.asarray(point_xyz, float)[:2])
    aligned = TableTop((0.0, 0.0), 0.0, table.size_xy, table.top_height)
    geometry = robot_geometry(robot_name)
    keep_out = BaseKeepOut(aligned, float(scene.safe_distance), geometry.front())
    half_length = aligned.half_size_xy[0] + geometry.front()
    long_sides = Workspace(-half_length, half_length, -100.0, 100.0)
    try:
        pose = standing_pose_for_grasp(
            np.array([local[0], local[1], float(point_xyz[2])]), keep_out,
            np.asarray(geometry.arm_base), planning_reach(robot_name, float(scene.table.height)),
            clearance=STANDING_CLEARANCE, workspace=long_sides,
        )  # fmt: skip
    except UnreachableGoalError:
        return None
    xy = table.centre_xy + table.rotation_table_to_world @ pose[:2]
    return np.array([xy[0], xy[1], pose[2] + table.yaw])
