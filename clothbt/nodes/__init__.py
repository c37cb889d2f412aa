"""The cloth-spreading task's nodes: thin glue between ports, control and adapters.

factory = BehaviorTreeFactory(); register_task_nodes(factory)

They act on `clothbt.task.TaskContext`; the task-level decisions they share live in
`clothbt.task`, the controllers in `clothbt.control`.
"""

from __future__ import annotations

from clothbt.bt import BehaviorTreeFactory, TreeNode

from .deformation_control import DeformationControl
from .initialize_whole_robot_system import InitializeWholeRobotSystem
from .is_cloth_flattened import IsClothFlattened
from .locate_feature import LocateFeature
from .move_end_effector_and_check import MoveEndEffectorAndCheck
from .select_grasp_feature import SelectGraspFeature
from .stop_robot import ReleaseCloth, StopRobot
from .walk_to_feature_point import WalkToFeaturePoint

TASK_NODES: list[type[TreeNode]] = [
    InitializeWholeRobotSystem, WalkToFeaturePoint, MoveEndEffectorAndCheck,
    DeformationControl, IsClothFlattened, LocateFeature, SelectGraspFeature, ReleaseCloth,
    StopRobot,
]  # fmt: skip


def register_task_nodes(factory: BehaviorTreeFactory) -> None:
    """Register the cloth-task nodes (origin "clothbt.nodes")."""
    for node_class in TASK_NODES:
        factory.register_node_type(node_class, origin="clothbt.nodes")


__all__ = [
    "TASK_NODES", "DeformationControl", "InitializeWholeRobotSystem", "IsClothFlattened",
    "LocateFeature", "MoveEndEffectorAndCheck", "ReleaseCloth", "SelectGraspFeature",
    "StopRobot", "WalkToFeaturePoint", "register_task_nodes",
]  # fmt: skip
