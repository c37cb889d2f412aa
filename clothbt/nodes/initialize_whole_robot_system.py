"""InitializeWholeRobotSystem: arm to its home angles, base stands up."""

from __future__ import annotations

from clothbt.bt import InputPort, NodeStatus, PortInfo, StatefulActionNode
from clothbt.task import TaskNode


class InitializeWholeRobotSystem(TaskNode, StatefulActionNode):
    """Send the arm home and stand the base up; RUNNING until both are done.

    FAILURE if they are not done within `timeout` seconds.
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [InputPort("timeout", float, 20.0, "s allowed for homing and standing up")]

    def on_start(self) -> NodeStatus:
        task = self.task
        task.gripper.open()
        task.arm.home()
        task.base.stand_up()
        self._deadline = self.clock.now() + self.get_input("timeout")
        return NodeStatus.RUNNING

    def on_running(self) -> NodeStatus:
        task = self.task
        if task.arm.is_home() and task.base.is_standing():
            task.arm.stop()
            task.base.stop()
            task.log.event(self.clock.now(), "robot initialised")
            return NodeStatus.SUCCESS
        if self.clock.now() > self._deadline:
            task.arm.stop()
            task.log.event(self.clock.now(), "initialisation timed out")
            return NodeStatus.FAILURE
        return NodeStatus.RUNNING

    def on_halted(self) -> None:
        self.task.arm.stop()
        self.task.base.stop()
