"""The base MPC walks both shipped robots from every side of the scene tables to a standing
pose on every other side: no deadlock at a corner waypoint, goal within 2 cm and 3 degrees,
never into the keep-out region (except leaving it when the walk starts inside it)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from clothbt.config import load_robot, load_scene
from clothbt.control import TableTop
from clothbt.control.mpc import BaseKeepOut, BaseMpc, footprint_radius, mpc_settings_for_base

pytestmark = pytest.mark.slow  # long MPC walks around the table

ROOT = Path(__file__).resolve().parents[2]
CONTROL_PERIOD = 1.0 / 30.0  # s, the nodes' tick
MAX_WALK_TIME = 60.0  # s of simulated time per walk
SIDES = ("+x", "+y", "-x", "-y")  # of the table frame


def _pose_beside(keep_out: BaseKeepOut, side: int, along: float, clearance: float) -> np.ndarray:
    """Base pose facing the table at `clearance` (m) beyond the keep-out region, `along` (a
    fraction of the half side length) along the side."""
    table = keep_out.table
    axis, sign = side % 2, 1.0 if side < 2 else -1.0
    local = np.zeros(2)
    local[axis] = sign * (table.half_size_xy[axis] + keep_out.margin + clearance)
    local[1 - axis] = along * table.half_size_xy[1 - axis]
    xy = np.asarray(table.centre_xy) + table.rotation_table_to_world @ local
    inward = -sign * table.rotation_table_to_world[:, axis]
    return np.array([xy[0], xy[1], math.atan2(inward[1], inward[0])])


def _walk(mpc: BaseMpc, start: np.ndarray, goal: np.ndarray):
    """Closed loop at the control period; the base integrates the commanded world velocity."""
    mpc.set_goal(start, goal)
    pose, velocity = start.copy(), np.zeros(3)
    positions, largest_lateral = [pose[:2].copy()], 0.0
    for tick in range(round(MAX_WALK_TIME / CONTROL_PERIOD)):
        result = mpc.solve(pose, velocity)
        assert result.ok, f"tick {tick}: {result.status}"
        if result.goal_reached:
            return pose, np.array(positions), tick * CONTROL_PERIOD, largest_lateral
        velocity = result.velocity
        largest_lateral = max(largest_lateral, abs(result.velocity_in_base(pose[2])[1]))
        pose = pose + CONTROL_PERIOD * velocity
        positions.append(pose[:2].copy())
    return pose, np.array(positions), None, largest_lateral


@pytest.mark.parametrize("scene_name", ["large_cloth", "condition1"])
@pytest.mark.parametrize("robot_name", ["a1_gluon", "husky_xarm6"])
def test_walks_from_every_side_to_every_other_side(robot_name, scene_name):
    base = load_robot(ROOT / "robots" / f"{robot_name}.yaml").base
    scene = load_scene(ROOT / "scenes" / f"{scene_name}.yaml")
    keep_out = BaseKeepOut(
        TableTop.from_config(scene.table),
        scene.safe_distance,
        footprint_radius(base, facing_table=True),
    )
    mpc = BaseMpc(keep_out, mpc_settings_for_base(base, control_period=CONTROL_PERIOD))
    for start_side in range(4):
        # On the long sides the base starts 3 cm inside the keep-out region (pushed, or a
        # stricter footprint than the scene's) and must back out first; elsewhere on its edge.
        start_clearance = -0.03 if start_side % 2 else 0.0
        start = _pose_beside(keep_out, start_side, 0.0, start_clearance)
        for goal_side in set(range(4)) - {start_side}:
            along = 0.5 if goal_side > start_side else -0.5  # both turning directions
            goal = _pose_beside(keep_out, goal_side, along, 0.02)  # standing_pose_for_grasp's
            walk = f"{robot_name} on {scene_name}: {SIDES[start_side]} -> {SIDES[goal_side]}"
            pose, positions, arrival_time, largest_lateral = _walk(mpc, start, goal)
            assert arrival_time is not None, f"{walk}: stuck at {np.round(pose, 3).tolist()}"
            assert np.linalg.norm(pose[:2] - goal[:2]) < 0.02, walk
            yaw_error = math.degrees(abs(math.remainder(pose[2] - goal[2], 2.0 * math.pi)))
            assert yaw_error < 3.0, walk
            clearance = keep_out.clearance(positions)
            outside = np.flatnonzero(clearance >= -1e-9)
            assert len(outside) and outside[0] < round(2.0 / CONTROL_PERIOD), walk  # out in 2 s
            assert clearance[outside[0] :].min() >= -1e-6, f"{walk}: entered the keep-out region"
            assert clearance.min() >= start_clearance - 1e-9, walk  # never deeper than the start
            assert largest_lateral <= base.max_velocity.lateral + 1e-3, walk
