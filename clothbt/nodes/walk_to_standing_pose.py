"""WalkToStandingPose: walk round the table to a given standing pose."""

from __future__ import annotations

import math

import numpy as np

from clothbt.bt import InputPort, NodeStatus, PortInfo, StatefulActionNode
from clothbt.control import MpcResult
from clothbt.task import TaskNode, base_mpc

ARRIVED_M = 0.03  # m: a base this close to the pose (and ARRIVED_RAD) is there already
ARRIVED_RAD = 0.05


class WalkToStandingPose(TaskNode, StatefulActionNode):
    """Drive the base to `standing_pose` with the base MPC around the table (keeping the
    scene's safe distance), the arm going home meanwhile; RUNNING until the base is there
    and the arm home. A base already there does not move (the stop is reused: no new
    standing position). FAILURE after `timeout` s."""

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            InputPort("standing_pose", list[float], description="x;y;yaw (m, m, rad)"),
            InputPort("timeout", float, 60.0, "s allowed for the walk"),
        ]

    def on_start(self) -> NodeStatus:
        task = self.task
        goal = np.asarray(self.get_input("standing_pose"), float)
        if goal.shape != (3,):
            raise ValueError(f"standing_pose must be x;y;yaw, got {goal.tolist()}")
        pose = np.array(task.base.pose())
        turn = abs(math.remainder(float(pose[2] - goal[2]), 2.0 * math.pi))
        self._moving = float(np.linalg.norm(pose[:2] - goal[:2])) > ARRIVED_M or turn > ARRIVED_RAD
        if self._moving:
            self._mpc = base_mpc(task)
            self._mpc.set_goal(pose, goal)
            self._velocity = np.zeros(3)  # world frame, as last commanded
        task.arm.home()
        self._deadline = self.clock.now() + self.get_input("timeout")
        return NodeStatus.RUNNING

    def on_running(self) -> NodeStatus:
        task = self.task
        if self.clock.now() > self._deadline:
            task.base.stop()
            task.log.event(self.clock.now(), "walk: timed out")
            return NodeStatus.FAILURE
        pose = np.array(task.base.pose())
        if self._moving:
            result: MpcResult = self._mpc.solve(pose, self._velocity)
            if not result.goal_reached:
                self._velocity = np.asarray(result.velocity, float)
                vx, vy, wz = result.velocity_in_base(pose[2])
                task.base.send_velocity(float(vx), float(vy), float(wz))
                return NodeStatus.RUNNING
            task.base.stop()
        if not task.arm.is_home():
            return NodeStatus.RUNNING
        if self._moving:
            task.log.standing_positions.append((float(pose[0]), float(pose[1]), float(pose[2])))
            self._moving = False
        return NodeStatus.SUCCESS

    def on_halted(self) -> None:
        self.task.base.stop()
        self.task.arm.stop()
