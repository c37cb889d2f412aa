"""What the task nodes act on: built by the runner for the chosen backend.

Nodes reach it as `self.task` (see `TaskNode`); they never import PyBullet or a device
driver, only the Protocols of `clothbt.adapters` and the controllers of `clothbt.control`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ._log import TaskLog
from ._memory import FeatureMemory

if TYPE_CHECKING:
    from ..adapters import (
        Arm,
        Clock,
        ClothSensor,
        FeatureFrame,
        FeatureSensor,
        Gripper,
        MobileBase,
        TableHeightSensor,
    )
    from ..config import RobotConfig, SceneConfig
    from ..control import BaseKeepOut, DifferentialIk, MobileManipulatorKinematics, TableTop


@dataclass
class TaskContext:
    """The robot, its sensors and the task's geometry, for one run.

    base, arm, gripper, features, table_height_sensor, cloth, clock: the adapter Protocols
      (sim or hardware). Read feature frames with `observe()`: it keeps `memory` up to date.
      `cloth.cloth()` is the cloth's perceived region on the table (`ClothObservation`).
    robot, scene: the validated configuration (`clothbt.config`).
    targets: feature id -> (2,) m, target xy in the world frame.
    table_height: m, height of the table top in the world frame (the scene's).
    rng: the run's seeded random generator (grasp offsets): same seed, same run.
    kinematics, ik, table, keep_out: the control layer's models, built once per run (ik moves
      the arm only, the base static; keep_out is the table grown by the safe distance).
    reach: m, tcp distance from the arm base that the nodes plan with.
    control_period: s between ticks: commands are held that long.
    log: what the run summary reports; memory: where each feature was last seen, which one
      the gripper holds.
    """

    base: MobileBase
    arm: Arm
    gripper: Gripper
    features: FeatureSensor
    table_height_sensor: TableHeightSensor
    cloth: ClothSensor
    clock: Clock
    robot: RobotConfig
    scene: SceneConfig
    targets: dict[int, np.ndarray]
    table_height: float
    rng: np.random.Generator
    kinematics: MobileManipulatorKinematics
    ik: DifferentialIk
    table: TableTop
    keep_out: BaseKeepOut
    reach: float = 0.5
    control_period: float = 1.0 / 30.0
    log: TaskLog = field(default_factory=TaskLog)
    memory: FeatureMemory = field(default_factory=FeatureMemory)

    # -- features -------------------------------------------------------------------------
    def observe(self) -> FeatureFrame:
        """The latest feature frame; `memory` remembers what it saw and where the tcp was."""
        frame = self.features.features()
        self.memory.observe(frame, self.tcp_position()[:2])
        return frame

    def feature_ids(self) -> list[int]:
        return sorted(self.targets)

    def feature_errors(self, frame: FeatureFrame) -> dict[int, float]:
        """m, xy distance of each visible feature to its target."""
        errors = {}
        for index, feature_id in enumerate(frame.ids):
            target = self.targets.get(int(feature_id))
            if target is not None and frame.visible[index]:
                errors[int(feature_id)] = float(np.linalg.norm(frame.xyz[index, :2] - target))
        return errors

    # -- the robot's geometry ---------------------------------------------------------------
    def configuration(self) -> np.ndarray:
        """The kinematic model's configuration q of the robot as it is now."""
        return self.kinematics.configuration(self.base.pose(), self.arm.joint_positions())

    def tcp_position(self) -> np.ndarray:
        """(3,) m, tcp in the world frame."""
        return self.kinematics.tcp_position_in_world(self.configuration())

    def arm_base_position(self) -> np.ndarray:
        """(3,) m, the arm's root in the world frame."""
        return self.kinematics.arm_base_position_in_world(self.configuration())

    def reaches(self, point_in_world: np.ndarray, arm_base: np.ndarray | None = None) -> bool:
        """Whether the tcp reaches `point_in_world` ((3,) m, or (2,) on the table top) from
        the arm base where it is now (or at `arm_base`)."""
        point = np.asarray(point_in_world, float)
        if point.shape == (2,):
            point = np.array([*point, self.table_height])
        root = self.arm_base_position() if arm_base is None else np.asarray(arm_base, float)
        return float(np.linalg.norm(point - root)) <= self.reach
