"""IsClothFlattened: every feature within tolerance of its target."""

from __future__ import annotations

from clothbt.bt import ConditionNode, InputPort, NodeStatus, PortInfo
from clothbt.task import TaskNode


class IsClothFlattened(TaskNode, ConditionNode):
    """SUCCESS when every scene feature is visible and within `tolerance` (xy) of its target.

    A feature that is not visible cannot be confirmed: the cloth is not flattened then.
    `tolerance` defaults to the scene's.
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            InputPort("tolerance", float, 0.0, "m; 0 means the scene's tolerance"),
        ]

    def tick(self) -> NodeStatus:
        task = self.task
        tolerance = self.get_input("tolerance") or task.scene.tolerance
        errors = task.feature_errors(task.observe())
        if len(errors) < len(task.targets):
            return NodeStatus.FAILURE
        return NodeStatus.SUCCESS if max(errors.values()) <= tolerance else NodeStatus.FAILURE
