"""What the cloth-task nodes act on: built by the runner for the chosen backend.

Nodes reach it as `self.task` (see `TaskNode`); they never import PyBullet or a device
driver, only the Protocols of `clothbt.adapters` and the controllers of `clothbt.control`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ._feature_memory import RememberingFeatureSensor

if TYPE_CHECKING:
    from ..adapters import Arm, Clock, FeatureFrame, Gripper, MobileBase


@dataclass
class TaskLog:
    """Task-level facts the run summary reports (filled in by the nodes)."""

    standing_positions: list[tuple[float, float, float]] = field(default_factory=list)
    grasp_attempts: int = 0
    grasp_successes: int = 0
    events: list[tuple[float, str]] = field(default_factory=list)

    def event(self, time_s: float, message: str) -> None:
        self.events.append((time_s, message))


@dataclass
class HeldFeature:
    """The feature the gripper holds: where it was measured, and the tcp then (m, world).

    Under fixed-point contact it moves with the gripper, so while the gripper hides it from
    the camera its position is `feature_xy + (tcp_xy_now - tcp_xy)`.
    """

    feature_id: int
    feature_xy: np.ndarray
    tcp_xy: np.ndarray


@dataclass
class TaskContext:
    """The robot, its sensors and the task's geometry, for one run.

    base, arm, gripper, features, clock: the adapter Protocols (sim or hardware); features
    is wrapped in a `RememberingFeatureSensor` (where each feature was last seen).
    robot, scene: the validated configuration (`clothbt.config`).
    targets: feature id -> (2,) m, target xy in the world frame.
    table_height: m, height of the table top in the world frame.
    rng: the run's seeded random generator (grasp offsets, noise): same seed, same run.
    kinematics, ik, table, keep_out: the control layer's models, built once per run.
    extras: anything a backend or plugin wants to share with its nodes (e.g. the kinematic
    model, ground truth in simulation), by name.
    """

    base: MobileBase
    arm: Arm
    gripper: Gripper
    features: RememberingFeatureSensor  # a FeatureSensor given here is wrapped in one
    clock: Clock
    robot: Any
    scene: Any
    targets: dict[int, np.ndarray]
    table_height: float
    rng: np.random.Generator
    kinematics: Any = None  # clothbt.control.kinematics.MobileManipulatorKinematics
    ik: Any = None  # clothbt.control.ik.DifferentialIk (arm only, base static)
    table: Any = None  # clothbt.control.TableTop
    keep_out: Any = None  # clothbt.control.mpc.BaseKeepOut (table grown by safe_distance)
    reach: float = 0.5  # m, tcp distance from the arm base that the nodes plan with
    control_period: float = 1.0 / 30.0  # s between ticks: commands are held that long
    log: TaskLog = field(default_factory=TaskLog)
    held: HeldFeature | None = None  # set by a successful grasp, cleared on release
    extras: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.features, RememberingFeatureSensor):
            self.features = RememberingFeatureSensor(self.features)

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
