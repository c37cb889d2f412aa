"""Which feature to work on next, and where the robot must stand for it: the decisions of
the cloth task, shared by the nodes that walk, grasp and regrasp."""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..adapters import FeatureFrame
from ._context import TaskContext
from ._errors import NothingToFix

if TYPE_CHECKING:
    from ..control import BaseMpc


@dataclass(frozen=True)
class WalkPlan:
    """Where to walk to fix one feature.

    grasp_point: (3,) m, world; standing_pose: (x m, y m, yaw rad), world; controlled: the
    features to regulate from there; mpc: the base MPC with its goal set.
    """

    feature_id: int
    grasp_point: np.ndarray
    standing_pose: np.ndarray
    controlled: list[int]
    mpc: BaseMpc


@dataclass(frozen=True)
class GraspChoice:
    """A feature to grasp from where the base stands: grasp_point (3,) m, world; error m."""

    feature_id: int
    grasp_point: np.ndarray
    error: float


def nearest_visible_feature(
    frame: FeatureFrame, xy: np.ndarray, among: Collection[int] | None = None
) -> int | None:
    """The visible feature (of `among`, default all) nearest `xy` (m, world); None if none."""
    distances = np.linalg.norm(frame.xyz[:, :2] - np.asarray(xy, float)[:2], axis=1)
    usable = frame.visible.copy()
    if among is not None:
        usable &= np.isin(frame.ids, list(among))
    if not usable.any():
        return None
    distances[~usable] = np.inf
    return int(frame.ids[int(np.argmin(distances))])


def base_mpc(task: TaskContext) -> BaseMpc:
    """The base MPC around the task's table, for the robot's base and control period."""
    from ..control.mpc import BaseMpc, mpc_settings_for_base

    settings = mpc_settings_for_base(task.robot.base, control_period=task.control_period)
    return BaseMpc(task.keep_out, settings)


def plan_walk(
    task: TaskContext, frame: FeatureFrame, *, tolerance: float, group_radius: float
) -> WalkPlan:
    """The pending feature (more than `tolerance` off) nearest the base that a standing pose
    beside the table reaches together with its target, and the pose; features more than
    twice the tolerance off come first, so that a region already nearly spread does not keep
    the robot from the badly deformed one. Regulated with it: the visible features whose
    targets lie within `group_radius` of its target. Raises NothingToFix saying why not."""
    from ..control import ControlError, standing_pose_for_grasp

    errors = task.feature_errors(frame)
    pending = [fid for fid, error in errors.items() if error > tolerance]
    if not pending:
        raise NothingToFix("no visible feature needs fixing")
    x, y, _ = task.base.pose()
    base_xy = np.array([x, y])
    kinematics = task.kinematics
    arm_base_in_base = kinematics.arm_base_position_in_world(
        kinematics.configuration((0.0, 0.0, 0.0), task.arm.joint_positions())
    )

    def priority(fid: int) -> tuple[bool, float]:
        near_done = errors[fid] <= 2.0 * tolerance
        return near_done, float(np.linalg.norm(frame.xy_of(fid) - base_xy))

    reasons = []
    for chosen in sorted(pending, key=priority):
        grasp = np.array([*frame.xy_of(chosen), task.table_height])
        target = task.targets[chosen]
        # Stand where the arm reaches both ends of the drag: aim at their middle.
        middle = np.array([*(grasp[:2] + target) / 2.0, task.table_height])
        half_span = float(np.linalg.norm(grasp[:2] - target)) / 2.0
        try:
            goal = standing_pose_for_grasp(
                middle, task.keep_out, arm_base_in_base, max(task.reach - half_span, 0.05),
                current_base_xy=base_xy,
            )  # fmt: skip
            mpc = base_mpc(task)
            mpc.set_goal(np.array(task.base.pose()), goal)
        except ControlError as exc:
            reasons.append(f"feature {chosen}: {exc}")
            continue
        # Regulate the visible features of the region (a marker folded under cannot be).
        visible = {int(f) for f, seen in zip(frame.ids, frame.visible, strict=True) if seen}
        controlled = [
            fid for fid in task.feature_ids()
            if fid in visible and np.linalg.norm(task.targets[fid] - target) <= group_radius
        ]  # fmt: skip
        return WalkPlan(int(chosen), grasp, np.asarray(goal, float), controlled, mpc)
    raise NothingToFix("no reachable feature; " + "; ".join(reasons))


def choose_regrasp(
    task: TaskContext, frame: FeatureFrame, *, candidates: Collection[int], tolerance: float
) -> GraspChoice:
    """The visible candidate furthest from its target (more than `tolerance` off) whose grasp
    point and target the arm reaches from where the base stands. Raises NothingToFix
    listing the features off."""
    errors = task.feature_errors(frame)
    arm_base = task.arm_base_position()
    pending = sorted(
        (fid for fid, error in errors.items() if fid in candidates and error > tolerance),
        key=lambda fid: -errors[fid],
    )
    for fid in pending:
        grasp_xy = frame.xy_of(fid)
        if task.reaches(grasp_xy, arm_base) and task.reaches(task.targets[fid], arm_base):
            grasp = np.array([*map(float, grasp_xy), float(task.table_height)])
            return GraspChoice(int(fid), grasp, errors[fid])
    off = ", ".join(f"{fid} ({errors[fid]:.3f} m)" for fid in pending) or "none"
    raise NothingToFix(f"no reachable feature to fix; off: {off}")
