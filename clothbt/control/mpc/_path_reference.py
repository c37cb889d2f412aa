"""The MPC's reference: a carrot running along the planned path, and when to pass a waypoint.

Passing a waypoint. The reference always starts at the measured position and runs through the
waypoints still ahead, so a waypoint left behind would pull the carrot backwards first and then
forwards; with the terminal cost and the acceleration limits the QP then settles on "wait now,
go later" (u_0 = 0) at every solve: a fixed point that never reaches the goal. The base does
leave waypoints behind: the carrot turns at a corner before the base does, so the MPC rounds
the corner inside the waypoint. A waypoint is therefore dropped as soon as either
  - the rest of the path is in direct view with half the waypoint clearance to spare (a
    shortcut), or
  - the base is past it: beyond the bisector of the path's turn at the waypoint, with the
    straight line to the next point clear of the keep-out region. The visibility test alone
    never fires for the last waypoint before a standing pose, which lies within half the
    clearance of the keep-out region by design.

Final approach of a base that cannot strafe: the yaw reference points at the goal until the
base is within `arrival_radius` of it, and only then turns to the goal yaw. Turning to the
goal yaw as soon as the carrot reaches the goal (a horizon before the base does) leaves any
offset across the goal heading, which the base cannot remove sideways: it stopped there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._planar import wrap_angle
from .keep_out import BaseKeepOut
from .waypoints import segment_enters_rectangle


@dataclass(frozen=True)
class CarrotSettings:
    """What the reference needs of `BaseMpcSettings` (same units)."""

    dt: float  # s
    horizon_steps: int
    cruise_speed: float  # m/s
    cruise_yaw_rate: float  # rad/s
    waypoint_clearance: float  # m
    heading_follows_path: bool
    approach_distance: float  # m
    arrival_radius: float  # m, within it a non-holonomic base turns to the goal yaw


def _unit(vector: np.ndarray) -> np.ndarray:
    length = math.hypot(vector[0], vector[1])  # faster than np.linalg.norm for 2 numbers
    return vector / length if length > 1e-12 else np.zeros(2)


def passed_waypoint(
    previous_xy: np.ndarray, waypoint_xy: np.ndarray, next_xy: np.ndarray, position_xy: np.ndarray
) -> bool:
    """True when `position_xy` is beyond the bisector of the turn previous -> waypoint -> next
    (all world xy, m); for a U-turn, beyond the line through the waypoint across the way on."""
    normal = _unit(waypoint_xy - previous_xy) + _unit(next_xy - waypoint_xy)
    if math.hypot(normal[0], normal[1]) < 1e-9:
        normal = _unit(next_xy - waypoint_xy)
    return float((position_xy - waypoint_xy) @ normal) >= 0.0


class PathReference:
    """Path state of one goal (waypoints still ahead, final approach) and the carrot on it."""

    def __init__(
        self,
        settings: CarrotSettings,
        keep_out: BaseKeepOut,
        start_xy: np.ndarray,
        goal: np.ndarray,
        waypoints: list[np.ndarray],
        approach_xy: np.ndarray | None,
        *,
        straight_in: bool = False,
    ) -> None:
        self.settings = settings
        self.keep_out = keep_out
        self.goal = np.asarray(goal, dtype=float)  # x, y (m), yaw (rad)
        self.waypoints = [np.asarray(w, dtype=float) for w in waypoints]
        self.approach = approach_xy  # start of the straight final approach until reached
        self.on_final_approach = straight_in  # heading straight at the goal (non-holonomic)
        self._arriving = False  # at the goal position, turning to the goal yaw
        self._previous = np.asarray(start_xy, dtype=float)  # path point before waypoints[0]
        steps = np.arange(1, settings.horizon_steps + 1) * settings.dt  # s
        self._travel = steps * settings.cruise_speed  # m, carrot distance per step
        self._turn = steps * settings.cruise_yaw_rate  # rad, largest yaw change per step

    # ------------------------------------------------------------------------ progress
    def _next_after_first_waypoint(self) -> np.ndarray:
        if len(self.waypoints) > 1:
            return self.waypoints[1]
        return self.approach if self.approach is not None else self.goal[:2]

    def advance(self, position: np.ndarray) -> None:
        """Drop the waypoints the base no longer needs (module doc); start the final
        approach once the base is at or on it."""
        shortcut_margin = 0.5 * self.settings.waypoint_clearance
        while self.waypoints:
            waypoint, after = self.waypoints[0], self._next_after_first_waypoint()
            in_view = not segment_enters_rectangle(position, after, self.keep_out, shortcut_margin)
            past = (
                not in_view
                and passed_waypoint(self._previous, waypoint, after, position)
                and not segment_enters_rectangle(position, after, self.keep_out, -1e-6)
            )
            if not (in_view or past):
                break
            self._previous = self.waypoints.pop(0)
        if self.approach is not None and not self.waypoints and self._at_approach(position):
            self._previous, self.approach = self.approach, None
            self.on_final_approach = True

    def _at_approach(self, position: np.ndarray) -> bool:
        """Near the approach point, or already on the straight line into the goal."""
        assert self.approach is not None
        goal_heading = np.array([math.cos(self.goal[2]), math.sin(self.goal[2])])
        offset = position - self.goal[:2]
        behind = -float(offset @ goal_heading)  # m before the goal along its heading
        sideways = abs(float(offset[0] * goal_heading[1] - offset[1] * goal_heading[0]))
        length = self.settings.approach_distance
        close = float(np.linalg.norm(position - self.approach)) < 0.25 * length
        return close or (sideways < 0.1 * length and 0.0 <= behind <= 1.1 * length)

    # ------------------------------------------------------------------------ reference
    def reference(self, pose: np.ndarray) -> np.ndarray:
        """(N, 3) x, y (m), yaw (rad, unwrapped near pose's yaw) for steps 1..N."""
        self.advance(pose[:2])
        if self.on_final_approach:
            reference, target_yaw = self._final_approach(pose[:2], self._travel)
        else:
            reference, target_yaw = self._along_path(pose, self._travel)
        yaw_error = (target_yaw - pose[2] + math.pi) % (2.0 * math.pi) - math.pi
        reference[:, 2] = pose[2] + np.clip(yaw_error, -self._turn, self._turn)
        return reference

    def _along_path(self, pose: np.ndarray, travel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Carrot `travel` (m) along position -> waypoints -> (approach) -> goal, clipped at
        the goal; target yaw the goal's, or the path direction for a non-holonomic base."""
        s = self.settings
        final = [self.goal[:2]] if self.approach is None else [self.approach, self.goal[:2]]
        points = np.array([pose[:2], *self.waypoints, *final])
        segments = np.diff(points, axis=0)
        lengths = np.linalg.norm(segments, axis=1)
        cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
        distance = np.minimum(travel, cumulative[-1])
        index = np.minimum(
            np.searchsorted(cumulative, distance, side="right") - 1, len(segments) - 1
        )
        along = np.clip((distance - cumulative[index]) / np.maximum(lengths[index], 1e-12), 0, 1)
        reference = np.empty((len(travel), 3))
        reference[:, :2] = points[index] + along[:, None] * segments[index]
        if s.heading_follows_path:
            heading = np.arctan2(segments[index, 1], segments[index, 0])
            at_goal = distance >= cumulative[-1] - 1e-9
            target_yaw = np.where(at_goal, self.goal[2], heading)
        else:
            target_yaw = np.full(len(travel), pose[2] + wrap_angle(float(self.goal[2] - pose[2])))
        return reference, target_yaw

    def _final_approach(
        self, position: np.ndarray, travel: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Carrot straight to the goal, heading at it (or backing onto it, facing the goal
        yaw, once past it); the goal yaw only within `arrival_radius`, where turning in place
        no longer matters. Heading at the goal drives any offset to zero, which a base that
        turned to the goal yaw early could not remove sideways."""
        goal_xy, goal_yaw = self.goal[:2], float(self.goal[2])
        to_goal = goal_xy - position
        distance = float(np.linalg.norm(to_goal))
        if distance <= self.settings.arrival_radius:
            self._arriving = True
        reference = np.empty((len(travel), 3))
        reference[:, :2] = position + np.minimum(travel, distance)[:, None] * _unit(to_goal)
        if self._arriving:
            return reference, np.full(len(travel), goal_yaw)
        heading = math.atan2(to_goal[1], to_goal[0])
        if abs(wrap_angle(heading - goal_yaw)) > 0.5 * math.pi:
            heading += math.pi  # overshot: reverse onto the goal
        return reference, np.full(len(travel), goal_yaw + wrap_angle(heading - goal_yaw))
