"""The public API for task nodes: what a node acts on, and the task-level decisions.

A node mixes in `TaskNode` and reaches the run's `TaskContext` as `self.task`::

    from clothbt.bt import ConditionNode, NodeStatus
    from clothbt.task import TaskNode

    class GripperHolds(TaskNode, ConditionNode):
        def tick(self) -> NodeStatus:
            holding = self.task.gripper.is_grasping()
            return NodeStatus.SUCCESS if holding else NodeStatus.FAILURE

Context: `TaskContext` (adapters, configuration, control models, `TaskLog`, and the one
`FeatureMemory` of where features were seen, with the `HeldFeature`).
Task-level code the cloth nodes share: `TcpMotion` (the tcp through the IK), `SurveyPose`
(arm out of the camera's view), `plan_walk` / `choose_regrasp` / `nearest_visible_feature`
(which feature next, and where to stand), raising `NothingToFix`; `scene_targets`.
Grasping anywhere on the cloth: `choose_grasp` (where to stand and grasp next, pull-to-reach
included), `choose_unfold` (a folded corner to lay back), `cloth_state`, and the run's
`SpreadingMemory` (`TaskContext.spreading`: standing stops, the grasps and what they did).
`clothbt.testing.fake_task_context()` builds a complete TaskContext of fakes for tests.
"""

from __future__ import annotations

from ._choice import (
    GraspChoice,
    WalkPlan,
    base_mpc,
    choose_regrasp,
    nearest_visible_feature,
    plan_walk,
)
from ._context import TaskContext
from ._errors import NothingToFix, TaskError
from ._log import TaskLog
from ._memory import FeatureMemory, HeldFeature, Sighting
from ._node import NoRobotError, TaskNode
from ._spreading import GraspAction, UnfoldAction, choose_grasp, choose_unfold, cloth_state
from ._spreading_memory import SpreadingMemory, UnfoldPass
from ._survey import SurveyPose
from ._targets import scene_targets
from ._tcp_motion import TcpMotion

__all__ = [
    "FeatureMemory",
    "GraspAction",
    "GraspChoice",
    "HeldFeature",
    "NoRobotError",
    "NothingToFix",
    "Sighting",
    "SpreadingMemory",
    "SurveyPose",
    "TaskContext",
    "TaskError",
    "TaskLog",
    "TaskNode",
    "TcpMotion",
    "UnfoldAction",
    "UnfoldPass",
    "WalkPlan",
    "base_mpc",
    "choose_grasp",
    "choose_regrasp",
    "choose_unfold",
    "cloth_state",
    "nearest_visible_feature",
    "plan_walk",
    "scene_targets",
]
