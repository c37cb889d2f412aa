"""StopRobot and ReleaseCloth: small actions the cloth trees end their phases with."""

from __future__ import annotations

from clothbt.bt import NodeStatus, SyncActionNode
from clothbt.task import TaskNode


class StopRobot(TaskNode, SyncActionNode):
    """Command zero velocity to the base and the arm."""

    def tick(self) -> NodeStatus:
        self.task.base.stop()
        self.task.arm.stop()
        self.task.log.event(self.clock.now(), "robot stopped")
        return NodeStatus.SUCCESS


class ReleaseCloth(TaskNode, SyncActionNode):
    """Open the gripper, letting go of the cloth."""

    def tick(self) -> NodeStatus:
        self.task.arm.stop()
        self.task.gripper.open()
        self.task.memory.release()
        return NodeStatus.SUCCESS
