"""Closed-loop walks of the base MPC for the tests: a standing pose beside the table, and a
walk to it with the base following the commanded world velocity exactly."""

from __future__ import annotations

import math

import numpy as np

from clothbt.control.mpc import BaseKeepOut, BaseMpc

CONTROL_PERIOD = 1.0 / 30.0  # s, the nodes' tick


def pose_beside(keep_out: BaseKeepOut, side: int, along: float, clearance: float) -> np.ndarray:
    """Base pose facing the table at `clearance` (m) beyond the keep-out region, `along` (a
    fraction of the half side length) along the side (0..3: +x, +y, -x, -y of the table)."""
    table = keep_out.table
    axis, sign = side % 2, 1.0 if side < 2 else -1.0
    local = np.zeros(2)
    local[axis] = sign * (table.half_size_xy[axis] + keep_out.margin + clearance)
    local[1 - axis] = along * table.half_size_xy[1 - axis]
    xy = np.asarray(table.centre_xy) + table.rotation_table_to_world @ local
    inward = -sign * table.rotation_table_to_world[:, axis]
    return np.array([xy[0], xy[1], math.atan2(inward[1], inward[0])])


def walk(mpc: BaseMpc, start: np.ndarray, goal: np.ndarray, max_time: float):
    """Closed loop at the control period for at most `max_time` s of simulated time; returns
    (final pose, positions (n, 2), arrival time or None, largest base-frame lateral speed)."""
    mpc.set_goal(start, goal)
    pose, velocity = start.copy(), np.zeros(3)
    positions, largest_lateral = [pose[:2].copy()], 0.0
    for tick in range(round(max_time / CONTROL_PERIOD)):
        result = mpc.solve(pose, velocity)
        assert result.ok, f"tick {tick}: {result.status}"
        if result.goal_reached:
            return pose, np.array(positions), tick * CONTROL_PERIOD, largest_lateral
        velocity = result.velocity
        largest_lateral = max(largest_lateral, abs(result.velocity_in_base(pose[2])[1]))
        pose = pose + CONTROL_PERIOD * velocity
        positions.append(pose[:2].copy())
    return pose, np.array(positions), None, largest_lateral
