"""SurveyCloth: get the arm out of the camera's view and take a fresh look at the cloth."""

from __future__ import annotations

from clothbt.bt import InputPort, NodeStatus, PortInfo, StatefulActionNode
from clothbt.task import SurveyPose, TaskNode


class SurveyCloth(TaskNode, StatefulActionNode):
    """Open the gripper, fold the arm out of the overhead camera's view (the robot's
    `arm.survey` angles) and wait for a camera frame taken after it arrived: the nodes that
    then judge the cloth (IsClothFlattened, FindFoldedCorner, ChooseGrasp) see every
    feature the cloth shows. FAILURE if the arm is not there within `timeout` s."""

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [InputPort("timeout", float, 10.0, "s allowed to fold the arm away")]

    def on_start(self) -> NodeStatus:
        task = self.task
        task.gripper.open()
        task.memory.release()
        self._survey = SurveyPose(task)
        self._deadline = self.clock.now() + self.get_input("timeout")
        return NodeStatus.RUNNING

    def on_running(self) -> NodeStatus:
        if self._survey.step() is not None:
            return NodeStatus.SUCCESS
        if self.clock.now() > self._deadline:
            self.task.arm.stop()
            self.task.log.event(self.clock.now(), "survey: the arm did not fold away in time")
            return NodeStatus.FAILURE
        return NodeStatus.RUNNING

    def on_halted(self) -> None:
        self.task.arm.stop()
