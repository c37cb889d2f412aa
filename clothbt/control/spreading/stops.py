"""Standing stops around the table: where the base can stand, and what its arm reaches
from there (pure geometry).

A stop faces the table from one side, its centre `margin + clearance` from that side (the
footprint keeps the scene's safe distance), and the arm reaches a disc of the table top
around the arm base. Stops lie every `spacing` m along each side, the first and last level
with the side's ends, so the corners of the table are covered from both sides.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..mpc.keep_out import BaseKeepOut


@dataclass(frozen=True)
class StandingStop:
    """pose: (x m, y m, yaw rad) of the base in the world; side: 0..3 (+x, +y, -x, -y of the
    table frame); arm_base_xy: (2,) m, world; reach_xy: m, horizontal radius of the table top
    the tcp reaches from there; along: m, the stop's position along the perimeter of the
    grown table (for walking distances)."""

    pose: tuple[float, float, float]
    side: int
    arm_base_xy: np.ndarray
    reach_xy: float
    along: float

    @property
    def xy(self) -> np.ndarray:
        return np.array(self.pose[:2])

    def reaches(self, points_xy: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """(m,) bool: points (m, 2) within the reach disc shrunk by `margin` (m)."""
        q = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        return np.linalg.norm(q - self.arm_base_xy, axis=1) <= self.reach_xy - margin


def horizontal_reach(reach: float, arm_base_height: float, table_height: float) -> float:
    """m, radius of the table-top disc within `reach` (m, 3-D) of an arm base at
    `arm_base_height` (m); 0 when the table top is out of reach altogether."""
    drop = arm_base_height - table_height
    return math.sqrt(max(reach * reach - drop * drop, 0.0))


def stops_around_table(
    keep_out: BaseKeepOut,
    arm_base_in_base: np.ndarray,
    reach: float,
    *,
    spacing: float = 0.15,
    clearance: float = 0.02,
) -> list[StandingStop]:
    """Stops every `spacing` m (at most) along the four sides of `keep_out.table`.

    `arm_base_in_base`: (3,) m, the arm's root in the base frame (x forward, z up from the
    ground); `reach`: m, tcp distance from the arm base the planner may use.
    """
    if not spacing > 0.0:
        raise ValueError(f"spacing must be > 0 m, got {spacing}")
    table = keep_out.table
    arm_base = np.asarray(arm_base_in_base, dtype=float)
    reach_xy = horizontal_reach(reach, float(arm_base[2]), table.top_height)
    half = table.half_size_xy
    standoff = keep_out.margin + clearance
    rotation = table.rotation_table_to_world
    stops: list[StandingStop] = []
    # sides in counter-clockwise order: +x, +y, -x, -y (as TableTop.edge_half_planes)
    for side, (axis, sign) in enumerate(((0, 1.0), (1, 1.0), (0, -1.0), (1, -1.0))):
        along_axis = 1 - axis
        length = 2.0 * half[along_axis]
        count = max(2, math.ceil(length / spacing) + 1)
        for k in range(count):
            s = -half[along_axis] + length * k / (count - 1)
            local = np.zeros(2)
            local[axis] = sign * (half[axis] + standoff)
            local[along_axis] = s
            base_xy = np.asarray(table.centre_xy) + rotation @ local
            inward = -sign * rotation[:, axis]
            yaw = math.atan2(inward[1], inward[0])
            c, sn = math.cos(yaw), math.sin(yaw)
            arm_xy = base_xy + np.array(
                [c * arm_base[0] - sn * arm_base[1], sn * arm_base[0] + c * arm_base[1]]
            )
            pose = (float(base_xy[0]), float(base_xy[1]), yaw)
            along = perimeter_position(keep_out, base_xy, clearance)
            stops.append(StandingStop(pose, side, arm_xy, reach_xy, along))
    return stops


def perimeter_position(
    keep_out: BaseKeepOut, point_xy: np.ndarray, clearance: float = 0.02
) -> float:
    """m, where a point outside the table lies along the perimeter of the table grown by
    `margin + clearance`, counter-clockwise from the corner (+x, -y) of the table frame."""
    table = keep_out.table
    half = table.half_size_xy + keep_out.margin + clearance
    local = table.points_in_table(np.asarray(point_xy, dtype=float))
    # project onto the grown rectangle's outline: clamp, then push to the nearest side
    x, y = float(np.clip(local[0], -half[0], half[0])), float(np.clip(local[1], -half[1], half[1]))
    gaps = (half[0] - x, half[1] - y, x + half[0], y + half[1])  # to +x, +y, -x, -y
    side = int(np.argmin(gaps))
    w, h = 2.0 * half[0], 2.0 * half[1]
    if side == 0:
        return y + half[1]
    if side == 1:
        return h + (half[0] - x)
    if side == 2:
        return h + w + (half[1] - y)
    return 2.0 * h + w + (x + half[0])


def walking_distance(keep_out: BaseKeepOut, from_xy: np.ndarray, to_xy: np.ndarray) -> float:
    """m, approximate length of the walk between two base positions outside the table:
    along the grown table's perimeter, the shorter way round."""
    table = keep_out.table
    half = table.half_size_xy + keep_out.margin
    perimeter = 4.0 * float(half[0] + half[1]) + 8.0 * 0.02
    a = perimeter_position(keep_out, from_xy)
    b = perimeter_position(keep_out, to_xy)
    around = abs(a - b)
    return min(around, perimeter - around)
