"""WalkToFeaturePoint: pick the next feature to fix and walk to where it can be grasped."""

from __future__ import annotations

import numpy as np

from clothbt.adapters import FeatureFrame
from clothbt.bt import InputPort, NodeStatus, OutputPort, PortInfo, StatefulActionNode
from clothbt.task import NothingToFix, SurveyPose, TaskNode, WalkPlan, plan_walk


class WalkToFeaturePoint(TaskNode, StatefulActionNode):
    """Fold the arm out of the overhead camera's view (the robot's `arm.survey` angles),
    choose the feature nearest to the robot that is not yet at its target (features far
    off first), compute a standing pose beside the table (at the scene's safe distance) from
    which its grasp point and its target are within the arm's reach, and drive there with
    the base MPC around the table, the arm at home. RUNNING until arrived
    (`clothbt.task.plan_walk` makes the choice).

    Outputs the chosen feature, its grasp point (measured position on the table plane) and
    the features to regulate from there: the chosen one and those whose targets lie within
    `group_radius` of its target (the paper regulates features 2 and 3 from one grasp).
    FAILURE when no feature needs fixing or is visible, when no standing pose reaches it,
    or after `timeout` s.
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            InputPort("tolerance", float, 0.0, "m; a feature within it of its target is done "
                      "(0: the scene's tolerance)"),
            InputPort("group_radius", float, 0.45, "m; features whose targets are this close "
                      "to the chosen one's are regulated together"),
            InputPort("timeout", float, 60.0, "s allowed for the walk"),
            OutputPort("feature_id", int, description="the feature to grasp"),
            OutputPort("grasp_point", list[float], description="x;y;z (m, world) to grasp at"),
            OutputPort("controlled_features", list[int],
                       description="ids of the features to regulate from this standing pose"),
            OutputPort("standing_pose", list[float], description="x;y;yaw (m, m, rad)"),
        ]  # fmt: skip

    def on_start(self) -> NodeStatus:
        task = self.task
        # Fold the arm away before looking: after a release it may hide markers.
        task.gripper.open()
        self._survey = SurveyPose(task)
        self._plan: WalkPlan | None = None
        self._deadline = self.clock.now() + self.get_input("timeout")
        return NodeStatus.RUNNING

    def _choose(self, frame: FeatureFrame) -> WalkPlan | None:
        """Choose the feature and the standing pose from a frame taken with the arm out of
        the way; None (logged) when there is none."""
        task = self.task
        try:
            plan = plan_walk(
                task, frame, tolerance=self.get_input("tolerance") or task.scene.tolerance,
                group_radius=self.get_input("group_radius"),
            )  # fmt: skip
        except NothingToFix as exc:
            task.log.event(self.clock.now(), f"walk: {exc}")
            return None
        self.set_output("feature_id", plan.feature_id)
        self.set_output("grasp_point", [float(v) for v in plan.grasp_point])
        self.set_output("controlled_features", plan.controlled)
        self.set_output("standing_pose", [float(v) for v in plan.standing_pose])
        self._velocity = np.zeros(3)  # world frame, as last commanded
        task.log.event(self.clock.now(), f"walk: feature {plan.feature_id} -> stand at "
                       f"{np.round(plan.standing_pose, 3).tolist()}")  # fmt: skip
        return plan

    def on_running(self) -> NodeStatus:
        task = self.task
        if self.clock.now() > self._deadline:
            task.base.stop()
            task.log.event(self.clock.now(), "walk: timed out")
            return NodeStatus.FAILURE
        plan = self._plan
        if plan is None:
            frame = self._survey.step()
            if frame is None:
                return NodeStatus.RUNNING
            plan = self._plan = self._choose(frame)
            if plan is None:
                return NodeStatus.FAILURE
            task.arm.home()  # walk, and grasp, from home
        pose = np.array(task.base.pose())
        result = plan.mpc.solve(pose, self._velocity)
        if result.goal_reached:
            task.base.stop()
            if not task.arm.is_home():
                return NodeStatus.RUNNING
            task.log.standing_positions.append((float(pose[0]), float(pose[1]), float(pose[2])))
            return NodeStatus.SUCCESS
        self._velocity = np.asarray(result.velocity, float)
        vx, vy, wz = result.velocity_in_base(pose[2])
        task.base.send_velocity(float(vx), float(vy), float(wz))
        return NodeStatus.RUNNING

    def on_halted(self) -> None:
        self.task.base.stop()
        self.task.arm.stop()
