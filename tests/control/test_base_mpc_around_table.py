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

from ._base_walks import CONTROL_PERIOD, pose_beside, walk

pytestmark = pytest.mark.slow  # long MPC walks around the table

ROOT = Path(__file__).resolve().parents[2]
MAX_WALK_TIME = 60.0  # s of simulated time per walk
SIDES = ("+x", "+y", "-x", "-y")  # of the table frame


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
        start = pose_beside(keep_out, start_side, 0.0, start_clearance)
        for goal_side in set(range(4)) - {start_side}:
            along = 0.5 if goal_side > start_side else -0.5  # both turning directions
            goal = pose_beside(keep_out, goal_side, along, 0.02)  # standing_pose_for_grasp's
            route = f"{robot_name} on {scene_name}: {SIDES[start_side]} -> {SIDES[goal_side]}"
            pose, positions, arrival_time, largest_lateral = walk(mpc, start, goal, MAX_WALK_TIME)
            assert arrival_time is not None, f"{route}: stuck at {np.round(pose, 3).tolist()}"
            assert np.linalg.norm(pose[:2] - goal[:2]) < 0.02, route
            yaw_error = math.degrees(abs(math.remainder(pose[2] - goal[2], 2.0 * math.pi)))
            assert yaw_error < 3.0, route
            clearance = keep_out.clearance(positions)
            outside = np.flatnonzero(clearance >= -1e-9)
            assert len(outside) and outside[0] < round(2.0 / CONTROL_PERIOD), route  # out in 2 s
            assert clearance[outside[0] :].min() >= -1e-6, f"{route}: entered the keep-out region"
            assert clearance.min() >= start_clearance - 1e-9, route  # never deeper than the start
            assert largest_lateral <= base.max_velocity.lateral + 1e-3, route
