"""Are all features visible? A condition, and an action that waits for it."""

from __future__ import annotations

from clothbt.bt import ConditionNode, InputPort, NodeStatus, PortInfo, StatefulActionNode
from clothbt.task import TaskNode

from ._ports import chosen_ids, feature_ids_port, missing_ids, missing_port


class AllFeaturesVisible(TaskNode, ConditionNode):
    """SUCCESS when the feature sensor sees every chosen feature, else FAILURE.

    Guards a controller that needs the full feature vector (the deformation controller's
    Jacobian is estimated over all controlled features).
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [feature_ids_port(), missing_port()]

    def tick(self) -> NodeStatus:
        missing = missing_ids(self.task, chosen_ids(self.task, self.get_input("feature_ids")))
        self.set_output("missing", missing)
        return NodeStatus.FAILURE if missing else NodeStatus.SUCCESS


class WaitForFeatures(TaskNode, StatefulActionNode):
    """RUNNING until every chosen feature is visible (SUCCESS); FAILURE when `timeout_s`
    passes first, e.g. the arm or the cloth hides a marker from the camera."""

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            feature_ids_port(),
            InputPort("timeout_s", float, default=2.0, description="s to wait before FAILURE"),
            missing_port(),
        ]

    def on_start(self) -> NodeStatus:
        self._deadline = self.task.clock.now() + float(self.get_input("timeout_s"))
        self._ids = chosen_ids(self.task, self.get_input("feature_ids"))
        return self.on_running()

    def on_running(self) -> NodeStatus:
        missing = missing_ids(self.task, self._ids)
        self.set_output("missing", missing)
        if not missing:
            return NodeStatus.SUCCESS
        if self.task.clock.now() >= self._deadline:
            self.task.log.event(self.task.clock.now(), f"{self.name}: features {missing} unseen")
            return NodeStatus.FAILURE
        return NodeStatus.RUNNING

    def on_halted(self) -> None:
        pass  # nothing was commanded
