"""CarryGraspedPoint: carry the grasped cloth point to a place, lifted on the way."""

from __future__ import annotations

import math

import numpy as np

from clothbt.bt import InputPort, NodeStatus, PortInfo, StatefulActionNode
from clothbt.task import TaskNode, TcpMotion

WAYPOINTS = 16  # along the arc


class CarryGraspedPoint(TaskNode, StatefulActionNode):
    """Move the tcp (holding the cloth) along an arc to `place_point`: straight in xy,
    rising to `lift` m half way and back down, at `speed`. Laying a folded flap back: the
    grasped point goes over the fold line to its mirror image and the flap turns over about
    the line; with a small lift, a drag along the table. SUCCESS on arrival; FAILURE when
    the gripper loses the cloth, after `timeout` s, or, with `max_cloth_motion` > 0, as
    soon as the features seen at the start have moved more than that (the median: one
    beside the fold line may move with the flap): laying a flap back turns the flap over
    and leaves the rest of the cloth where it lies, so a cloth that follows is held below
    the flap (measured: hard-s1 with the A1, two passes dragged every seen feature 7-29 cm
    and the cloth's end with them). The grasp point is then remembered
    (`SpreadingMemory.dragging_grasps`) so that no later pass grasps there."""

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            InputPort("place_point", list[float], description="x;y;z (m, world)"),
            InputPort("lift", float, 0.05, "m, height of the arc above the straight line"),
            InputPort("speed", float, 0.06, "m/s, tcp speed along the arc"),
            InputPort("timeout", float, 30.0, "s"),
            InputPort("max_cloth_motion", float, 0.0,
                      "m the features seen at the start may move, median (0: no check)"),
        ]  # fmt: skip

    def on_start(self) -> NodeStatus:
        self._motion = TcpMotion(self.task)
        start = self._motion.tcp_position()
        place = np.asarray(self.get_input("place_point"), float)
        if place.shape != (3,):
            raise ValueError(f"place_point must be x;y;z, got {place.tolist()}")
        place[2] = max(float(place[2]), float(start[2]))  # never pressed into the table
        lift = self.get_input("lift")
        self._path = [
            start + (place - start) * s + np.array([0.0, 0.0, lift * math.sin(math.pi * s)])
            for s in np.linspace(0.0, 1.0, WAYPOINTS + 1)[1:]
        ]
        self._speed = self.get_input("speed")
        self._deadline = self.clock.now() + self.get_input("timeout")
        self._max_motion = float(self.get_input("max_cloth_motion"))
        self._start_xy = start[:2].copy()
        # the sensor alone, not `task.observe()`: the task's memory of sightings stays the
        # surveys' (a carry that leaves the cloth in place changes no decision)
        frame = self.task.features.features()
        self._seen = {int(i): xyz[:2].copy() for i, xyz, v in
                      zip(frame.ids, frame.xyz, frame.visible, strict=True) if v}  # fmt: skip
        return NodeStatus.RUNNING

    def on_running(self) -> NodeStatus:
        task = self.task
        if not task.gripper.is_grasping():
            self._motion.stop()
            task.log.event(self.clock.now(), "carry: the gripper lost the cloth")
            return NodeStatus.FAILURE
        if self.clock.now() > self._deadline:
            self._motion.stop()
            task.log.event(self.clock.now(), "carry: timed out")
            return NodeStatus.FAILURE
        moved = self._cloth_motion()
        if moved is not None:
            self._motion.stop()
            task.spreading.dragging_grasps.append(self._start_xy)
            task.log.event(self.clock.now(), f"carry: the seen features moved {moved:.3f} m "
                           "with the grasp (median): it holds the cloth, not the flap; "
                           "stopped")  # fmt: skip
            return NodeStatus.FAILURE
        last = len(self._path) == 1
        if self._motion.move_towards(self._path[0], self._speed, 0.004 if last else 0.015):
            self._path.pop(0)
            if not self._path:
                return NodeStatus.SUCCESS
        return NodeStatus.RUNNING

    def _cloth_motion(self) -> float | None:
        """m, the median motion of the features seen at the start (and now), when more
        than allowed."""
        if self._max_motion <= 0.0 or not self._seen:
            return None
        frame = self.task.features.features()
        motions = [
            float(np.linalg.norm(xyz[:2] - self._seen[int(feature_id)]))
            for feature_id, xyz, visible in zip(frame.ids, frame.xyz, frame.visible, strict=True)
            if visible and int(feature_id) in self._seen
        ]  # fmt: skip
        median = float(np.median(motions)) if motions else 0.0
        return median if median > self._max_motion else None

    def on_halted(self) -> None:
        self.task.arm.stop()
