"""SelectGraspFeature: let go and choose where to grasp next without moving the base."""

from __future__ import annotations

from clothbt.adapters import FeatureFrame
from clothbt.bt import InputPort, NodeStatus, OutputPort, PortInfo, StatefulActionNode
from clothbt.task import NothingToFix, SurveyPose, TaskNode, choose_regrasp


class SelectGraspFeature(TaskNode, StatefulActionNode):
    """Open the gripper, fold the arm out of the camera's view (the robot's `arm.survey`
    angles), choose the visible feature furthest from its target among those whose grasp
    point and target the arm reaches from where the base stands, and bring the arm home to
    grasp it (`clothbt.task.choose_regrasp` makes the choice). RUNNING until the arm is home.

    This is the regrasp after a local minimum (the paper's assumption 3): a single grasp
    point cannot pull every feature home, a second one nearer the lagging feature can.
    FAILURE when no reachable feature is more than `tolerance` off, or after `timeout` s.
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            InputPort("features", list[int], [], "candidate feature ids (empty: all)"),
            InputPort("tolerance", float, 0.0, "m; a feature within it of its target is done "
                      "(0: the scene's tolerance)"),
            InputPort("timeout", float, 10.0, "s allowed for folding the arm away and back"),
            OutputPort("feature_id", int, description="the feature to grasp"),
            OutputPort("grasp_point", list[float], description="x;y;z (m, world) to grasp at"),
        ]  # fmt: skip

    def on_start(self) -> NodeStatus:
        task = self.task
        task.gripper.open()
        task.memory.release()
        self._survey = SurveyPose(task)
        self._deadline = self.clock.now() + self.get_input("timeout")
        self._chosen: NodeStatus | None = None
        return NodeStatus.RUNNING

    def on_running(self) -> NodeStatus:
        task = self.task
        if self.clock.now() > self._deadline:
            task.arm.stop()
            task.log.event(self.clock.now(), "regrasp: the arm did not fold away and back in time")
            return NodeStatus.FAILURE
        if self._chosen is None:
            frame = self._survey.step()
            if frame is None:
                return NodeStatus.RUNNING
            self._chosen = self._choose(frame)
            if self._chosen is not NodeStatus.SUCCESS:
                return self._chosen
            task.arm.home()  # grasp from home
        if not task.arm.is_home():
            return NodeStatus.RUNNING
        task.arm.stop()
        return self._chosen

    def _choose(self, frame: FeatureFrame) -> NodeStatus:
        task = self.task
        try:
            choice = choose_regrasp(
                task, frame, candidates=set(self.get_input("features") or task.feature_ids()),
                tolerance=self.get_input("tolerance") or task.scene.tolerance,
            )  # fmt: skip
        except NothingToFix as exc:
            task.log.event(self.clock.now(), f"regrasp: {exc}")
            return NodeStatus.FAILURE
        self.set_output("feature_id", choice.feature_id)
        self.set_output("grasp_point", [float(v) for v in choice.grasp_point])
        task.log.event(self.clock.now(), f"regrasp: feature {choice.feature_id} "
                       f"({choice.error:.3f} m off)")  # fmt: skip
        return NodeStatus.SUCCESS

    def on_halted(self) -> None:
        self.task.arm.stop()
