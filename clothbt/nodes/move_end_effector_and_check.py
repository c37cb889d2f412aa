"""MoveEndEffectorAndCheck: grasp the cloth and check that it moves with the gripper
(the paper's MoveEndEffectorAndCheckIfClothMoveTogether)."""

from __future__ import annotations

import numpy as np

from clothbt.bt import InputPort, NodeStatus, PortInfo, StatefulActionNode
from clothbt.task import TaskNode, TcpMotion, nearest_visible_feature

_APPROACH, _DESCEND, _CLOSE, _CHECK = "approach", "descend", "close", "check"
MIN_CHECK_DISTANCE = 0.01  # m: well above the marker noise (about 2 mm), so a follow shows


class MoveEndEffectorAndCheck(TaskNode, StatefulActionNode):
    """Approach above the grasp point (`grasp_offset` beside the feature, towards the arm),
    descend to the perceived table height, close the gripper, move horizontally towards the
    feature's target by `check_distance` (less when the feature is nearer it) and check,
    within `check_period`, that the feature moved with the gripper (at least
    `follow_ratio` of the gripper's motion).

    The table height is the robot's perception of it (`TaskContext.table_height_sensor`: in
    simulation with the scene's `simulation.table_height_noise`), so a grasp can close above
    the cloth and miss. On a miss the gripper opens, a uniformly distributed vertical offset
    (within +-`offset_range`) is added for the next attempt, and the node returns FAILURE:
    wrap it in RetryUntilSuccessful.
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            InputPort("grasp_point", list[float], description="x;y;z (m, world) to grasp at"),
            InputPort("feature_id", int, -1, "feature expected to follow (-1: the closest)"),
            InputPort(
                "grasp_offset",
                float,
                0.03,
                "m from the feature towards the arm: grasp "
                "beside the marker so that the gripper does not hide it from the camera",
            ),
            InputPort("approach_height", float, 0.08, "m above the grasp point to start from"),
            InputPort("offset_range", float, 0.01, "m, range of the vertical retry offset"),
            InputPort("check_distance", float, 0.03, "m moved horizontally to test the grasp"),
            InputPort("check_period", float, 1.5, "s allowed for the test move"),
            InputPort(
                "follow_ratio",
                float,
                0.5,
                "feature motion / gripper motion to pass",
                range="(0, 1]",
            ),
            InputPort("speed", float, 0.08, "m/s, tcp speed", range="(0, inf)"),
            InputPort("timeout", float, 20.0, "s allowed for one attempt", range="(0, inf)"),
        ]

    _offset = 0.0  # m, vertical offset, kept across retries (set on the instance by a miss)

    def on_start(self) -> NodeStatus:
        task = self.task
        self._motion = TcpMotion(task)
        grasp = np.asarray(self.get_input("grasp_point"), float)
        if grasp.shape != (3,):
            raise ValueError(f"grasp_point must be x;y;z, got {grasp.tolist()}")
        perceived_table = task.table_height_sensor.table_height()
        # The IK keeps the tcp its clearance above the table top: never aim below that.
        lowest = task.table_height + task.ik.settings.tcp_clearance
        arm_base = self._motion.arm_base_position()
        towards_arm = arm_base[:2] - grasp[:2]
        towards_arm /= max(float(np.linalg.norm(towards_arm)), 1e-9)
        grasp_xy = grasp[:2] + self.get_input("grasp_offset") * towards_arm
        self._grasp = np.array([*grasp_xy, max(perceived_table + self._offset, lowest)])
        self._feature_seen_xy = grasp[:2].copy()  # where the feature was before the grasp
        self._above = self._grasp + np.array([0.0, 0.0, self.get_input("approach_height")])
        self._feature = self.get_input("feature_id")
        self._phase = _APPROACH
        self._deadline = self.clock.now() + self.get_input("timeout")
        self._speed = self.get_input("speed")
        task.log.grasp_attempts += 1
        if not task.reaches(self._grasp, arm_base):
            distance = float(np.linalg.norm(self._grasp - arm_base))
            return self._missed(
                f"grasp point {np.round(self._grasp, 3).tolist()} is {distance:.3f} m from the "
                f"arm base, beyond the reach of {task.reach:.3f} m"
            )
        task.gripper.open()
        return NodeStatus.RUNNING

    def on_running(self) -> NodeStatus:
        task = self.task
        now = self.clock.now()
        if now > self._deadline:
            return self._missed(f"timed out in phase '{self._phase}'")
        if self._phase == _APPROACH:
            if self._motion.move_towards(self._above, self._speed, 0.01):
                self._phase = _DESCEND
        elif self._phase == _DESCEND:
            if self._motion.move_towards(self._grasp, 0.5 * self._speed, 0.004):
                task.gripper.close()
                self._phase = _CLOSE
        elif self._phase == _CLOSE:
            if task.gripper.is_closed():
                return self._start_check(now)
        elif self._phase == _CHECK:
            return self._check(now)
        return NodeStatus.RUNNING

    def _start_check(self, now: float) -> NodeStatus:
        task = self.task
        frame = task.observe()
        fid = self._feature if self._feature >= 0 else nearest_visible_feature(frame, self._grasp)
        if fid is None:
            return self._missed("no feature visible near the grasp to check it with")
        self._feature = fid
        index = int(np.flatnonzero(frame.ids == fid)[0])
        self._feature_start = frame.xyz[index, :2].copy() if frame.visible[index] else None
        # Test towards the target, and no further than the feature is off: the test move is
        # then the first step of the task instead of a disturbance to undo.
        start = self._feature_start if self._feature_start is not None else self._grasp[:2]
        direction = task.targets[fid] - start
        norm = float(np.linalg.norm(direction))
        direction = direction / norm if norm > 1e-6 else np.array([1.0, 0.0])
        distance = float(np.clip(norm, MIN_CHECK_DISTANCE, self.get_input("check_distance")))
        self._tcp_start = self._motion.tcp_position()
        self._check_goal = self._tcp_start + np.array([*direction, 0.0]) * distance
        self._check_deadline = now + self.get_input("check_period")
        self._phase = _CHECK
        return NodeStatus.RUNNING

    def _check(self, now: float) -> NodeStatus:
        task = self.task
        arrived = self._motion.move_towards(self._check_goal, 0.5 * self._speed, 0.003)
        if not arrived and now < self._check_deadline:
            return NodeStatus.RUNNING
        self._motion.stop()
        frame = task.observe()
        index = int(np.flatnonzero(frame.ids == self._feature)[0])
        if not frame.visible[index] or self._feature_start is None:
            if now < self._check_deadline:
                return NodeStatus.RUNNING  # wait for the marker to be seen again
            # The gripper itself hides the marker it holds from the overhead camera: fall
            # back on the gripper's own contact sensing.
            if task.gripper.is_grasping():
                seen = self._feature_start
                task.memory.hold(
                    self._feature,
                    seen if seen is not None else self._feature_seen_xy,
                    self._tcp_start[:2],
                )
                task.log.grasp_successes += 1
                task.log.event(now, f"grasp: feature {self._feature} hidden by the gripper; "
                               "the gripper reports contact")  # fmt: skip
                return NodeStatus.SUCCESS
            return self._missed(f"feature {self._feature} not visible during the check")
        moved = float(np.linalg.norm(frame.xyz[index, :2] - self._feature_start))
        gripper_moved = float(np.linalg.norm(self._motion.tcp_position()[:2] - self._tcp_start[:2]))
        if gripper_moved > 1e-3 and moved >= self.get_input("follow_ratio") * gripper_moved:
            task.memory.hold(self._feature, frame.xyz[index, :2], self._motion.tcp_position()[:2])
            task.log.grasp_successes += 1
            task.log.event(now, f"grasp: feature {self._feature} follows the gripper")
            return NodeStatus.SUCCESS
        return self._missed(
            f"feature {self._feature} moved {moved * 1000:.1f} mm for {gripper_moved * 1000:.1f} mm"
        )

    def _missed(self, why: str) -> NodeStatus:
        task = self.task
        task.memory.release()
        self._motion.stop()
        task.gripper.open()
        span = self.get_input("offset_range")
        self._offset = float(np.clip(self._offset + task.rng.uniform(-span, span), -0.02, 0.02))
        task.log.event(self.clock.now(), f"grasp missed ({why}); next offset "
                       f"{self._offset * 1000:+.1f} mm")  # fmt: skip
        return NodeStatus.FAILURE

    def on_halted(self) -> None:
        self.task.arm.stop()
