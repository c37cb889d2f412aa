"""SelectGraspFeature: let go and choose where to grasp next without moving the base."""

from __future__ import annotations

import numpy as np

from ..bt import InputPort, NodeStatus, OutputPort, StatefulActionNode
from ._survey import SurveyPose
from ._task_node import TaskNode
from ._tcp_motion import TcpMotion


class SelectGraspFeature(TaskNode, StatefulActionNode):
    """Open the gripper, fold the arm out of the camera's view (the robot's `arm.survey`
    angles), choose the visible feature furthest from its target among those whose grasp
    point and target the arm reaches from where the base stands, and bring the arm home to
    grasp it. RUNNING until the arm is home.

    This is the regrasp after a local minimum (the paper's assumption 3): a single grasp
    point cannot pull every feature home, a second one nearer the lagging feature can.
    FAILURE when no reachable feature is more than `tolerance` off, or after `timeout` s.
    """

    @classmethod
    def provided_ports(cls):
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
        task.held = None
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

    def _choose(self, frame) -> NodeStatus:
        task = self.task
        tolerance = self.get_input("tolerance") or task.scene.tolerance
        candidates = set(self.get_input("features") or task.feature_ids())
        errors = task.feature_errors(frame)
        arm_base = TcpMotion(task).arm_base_position()

        def reachable(xy: np.ndarray) -> bool:
            point = np.array([*xy, task.table_height])
            return float(np.linalg.norm(point - arm_base)) <= task.reach

        pending = sorted(
            (fid for fid, error in errors.items() if fid in candidates and error > tolerance),
            key=lambda fid: -errors[fid],
        )
        for fid in pending:
            grasp_xy = frame.xy_of(fid)
            if reachable(grasp_xy) and reachable(task.targets[fid]):
                self.set_output("feature_id", int(fid))
                self.set_output("grasp_point", [*map(float, grasp_xy), float(task.table_height)])
                task.log.event(self.clock.now(), f"regrasp: feature {fid} "
                               f"({errors[fid]:.3f} m off)")  # fmt: skip
                return NodeStatus.SUCCESS
        off = ", ".join(f"{fid} ({errors[fid]:.3f} m)" for fid in pending) or "none"
        task.log.event(self.clock.now(), f"regrasp: no reachable feature to fix; off: {off}")
        return NodeStatus.FAILURE

    def on_halted(self) -> None:
        self.task.arm.stop()
