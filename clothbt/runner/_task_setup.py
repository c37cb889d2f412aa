"""Control-layer objects of one run, from the robot and scene files (any backend)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..adapters import KnownTableHeight
from ..task import TaskContext, scene_targets

if TYPE_CHECKING:
    from ..adapters import (
        Arm,
        Clock,
        ClothSensor,
        FeatureSensor,
        Gripper,
        MobileBase,
        TableHeightSensor,
    )
    from ..config import RobotConfig, SceneConfig


def build_task_context(
    robot: RobotConfig, scene: SceneConfig, *, base: MobileBase, arm: Arm, gripper: Gripper,
    features: FeatureSensor, cloth: ClothSensor, clock: Clock, control_period: float, seed: int,
    targets: dict[int, np.ndarray] | None = None, rng: np.random.Generator | None = None,
    table_height_sensor: TableHeightSensor | None = None,
) -> TaskContext:  # fmt: skip
    """The TaskContext of a run on these adapters. `rng` defaults to one seeded with `seed`;
    the table height sensor to the scene's height, exact (a backend that perceives it, such
    as the simulation, passes its own)."""
    from ..control import BaseKeepOut, TableTop, tabletop_reach
    from ..control.ik import DifferentialIk, DifferentialIkSettings
    from ..control.kinematics import MobileManipulatorKinematics, description_from_robot_config
    from ..control.mpc import footprint_radius

    kinematics = MobileManipulatorKinematics(description_from_robot_config(robot))
    table = TableTop.from_config(scene.table)
    # The base faces the table while it stands and walks beside it: its front must keep
    # safe_distance (as the scenes measure it), not its circumscribed circle.
    radius = footprint_radius(robot.base, facing_table=True)
    keep_out = BaseKeepOut(table, float(scene.safe_distance), radius)
    ik = DifferentialIk(kinematics, table, DifferentialIkSettings(dt=control_period))
    pose = scene.start_pose_for(robot.name)
    start = (float(pose.position[0]), float(pose.position[1]), float(pose.yaw))
    height = float(scene.table.height)
    return TaskContext(
        base=base, arm=arm, gripper=gripper, features=features, cloth=cloth,
        table_height_sensor=table_height_sensor or KnownTableHeight(height), clock=clock,
        robot=robot, scene=scene,
        targets=targets if targets is not None else scene_targets(scene),
        table_height=height, rng=rng if rng is not None else np.random.default_rng(seed),
        kinematics=kinematics, ik=ik, table=table, keep_out=keep_out,
        reach=0.95 * tabletop_reach(kinematics, ik, robot.arm.home, start, height),
        control_period=control_period,
    )  # fmt: skip
