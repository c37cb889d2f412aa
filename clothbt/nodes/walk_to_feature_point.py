"""WalkToFeaturePoint: pick the next feature to fix and walk to where it can be grasped."""

from __future__ import annotations

import numpy as np

from ..bt import InputPort, NodeStatus, OutputPort, StatefulActionNode
from ._survey import SurveyPose
from ._task_node import TaskNode


class WalkToFeaturePoint(TaskNode, StatefulActionNode):
    """Fold the arm out of the overhead camera's view (the robot's `arm.survey` angles),
    choose the feature nearest to the robot that is not yet at its target (features far
    off first), compute a standing pose beside the table (at the scene's safe distance) from
    which its grasp point and its target are within the arm's reach, and drive there with
    the base MPC around the table, the arm at home. RUNNING until arrived.

    Outputs the chosen feature, its grasp point (measured position on the table plane) and
    the features to regulate from there: the chosen one and those whose targets lie within
    `group_radius` of its target (the paper regulates features 2 and 3 from one grasp).
    FAILURE when no feature needs fixing or is visible, when no standing pose reaches it,
    or after `timeout` s.
    """

    @classmethod
    def provided_ports(cls):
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
        self._surveyed = False
        self._deadline = self.clock.now() + self.get_input("timeout")
        return NodeStatus.RUNNING

    def _choose(self, frame) -> NodeStatus:
        """Choose the feature and the standing pose from a frame taken with the arm out of
        the way."""
        from ..control import ControlError, standing_pose_for_grasp

        task = self.task
        tolerance = self.get_input("tolerance") or task.scene.tolerance
        errors = task.feature_errors(frame)
        pending = [fid for fid, error in errors.items() if error > tolerance]
        if not pending:
            task.log.event(self.clock.now(), "walk: no visible feature needs fixing")
            return NodeStatus.FAILURE
        x, y, _ = task.base.pose()
        base_xy = np.array([x, y])
        arm_base = task.kinematics.arm_base_position_in_world(
            task.kinematics.configuration((0.0, 0.0, 0.0), task.arm.joint_positions())
        )
        radius = self.get_input("group_radius")

        # The nearest pending feature that some standing pose reaches (with its target);
        # features more than twice the tolerance off come first, so that a region already
        # nearly spread does not keep the robot from the badly deformed one.
        def priority(fid: int) -> tuple[bool, float]:
            near_done = errors[fid] <= 2.0 * tolerance
            return near_done, float(np.linalg.norm(frame.xy_of(fid) - base_xy))

        pending.sort(key=priority)
        reasons = []
        for chosen in pending:
            grasp = np.array([*frame.xy_of(chosen), task.table_height])
            target = task.targets[chosen]
            middle = np.array([*(grasp[:2] + target) / 2.0, task.table_height])
            half_span = float(np.linalg.norm(grasp[:2] - target)) / 2.0
            try:
                goal = standing_pose_for_grasp(
                    middle, task.keep_out, arm_base, max(task.reach - half_span, 0.05),
                    current_base_xy=base_xy,
                )  # fmt: skip
                self._mpc = self._make_mpc()
                self._mpc.set_goal(np.array(task.base.pose()), goal)
                break
            except ControlError as exc:
                reasons.append(f"feature {chosen}: {exc}")
        else:
            task.log.event(self.clock.now(), "walk: no reachable feature; " + "; ".join(reasons))
            return NodeStatus.FAILURE
        # Regulate the visible features of the region (a marker folded under cannot be).
        visible = {int(f) for f, seen in zip(frame.ids, frame.visible, strict=True) if seen}
        controlled = [
            fid for fid in task.feature_ids()
            if fid in visible and np.linalg.norm(task.targets[fid] - target) <= radius
        ]  # fmt: skip
        self.set_output("feature_id", int(chosen))
        self.set_output("grasp_point", [float(v) for v in grasp])
        self.set_output("controlled_features", controlled)
        self.set_output("standing_pose", [float(v) for v in goal])
        self._goal = goal
        self._velocity = np.zeros(3)  # world frame, as last commanded
        task.log.event(self.clock.now(), f"walk: feature {chosen} -> stand at "
                       f"{np.round(goal, 3).tolist()}")  # fmt: skip
        return NodeStatus.RUNNING

    def _make_mpc(self):
        from ..control.mpc import BaseMpc, mpc_settings_for_base

        task = self.task
        settings = mpc_settings_for_base(task.robot.base, control_period=task.control_period)
        return BaseMpc(task.keep_out, settings)

    def on_running(self) -> NodeStatus:
        task = self.task
        if self.clock.now() > self._deadline:
            task.base.stop()
            task.log.event(self.clock.now(), "walk: timed out")
            return NodeStatus.FAILURE
        if not self._surveyed:
            frame = self._survey.step()
            if frame is None:
                return NodeStatus.RUNNING
            self._surveyed = True
            status = self._choose(frame)
            if status is not NodeStatus.RUNNING:
                return status
            task.arm.home()  # walk, and grasp, from home
        pose = np.array(task.base.pose())
        result = self._mpc.solve(pose, self._velocity)
        if result.goal_reached:
            task.base.stop()
            if not task.arm.is_home():
                return NodeStatus.RUNNING
            task.log.standing_positions.append(tuple(float(v) for v in pose))
            return NodeStatus.SUCCESS
        self._velocity = np.asarray(result.velocity, float)
        vx, vy, wz = result.velocity_in_base(pose[2])
        task.base.send_velocity(float(vx), float(vy), float(wz))
        return NodeStatus.RUNNING

    def on_halted(self) -> None:
        self.task.base.stop()
        self.task.arm.stop()
