"""A stop beside the one the base stands at: both shipped robots get there along the side
(the Husky cannot strafe: routed through its approach point 0.4 m back, it stopped beside
that point for good, normal-s10 of the spread_any_cloth sweep)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from clothbt.config import load_robot, load_scene
from clothbt.control import TableTop
from clothbt.control.mpc import BaseKeepOut, BaseMpc, footprint_radius, mpc_settings_for_base

from ._base_walks import CONTROL_PERIOD, pose_beside, walk

ROOT = Path(__file__).resolve().parents[2]
MAX_WALK_TIME = 20.0  # s of simulated time per hop


@pytest.mark.parametrize("robot_name", ["a1_gluon", "husky_xarm6"])
@pytest.mark.parametrize("hop", [-0.3, -0.05, 0.02, 0.05, 0.15, 0.4])
@pytest.mark.parametrize("yaw", [0.0, -2.2496])
def test_a_short_hop_along_the_side_arrives(robot_name, hop, yaw):
    base = load_robot(ROOT / "robots" / f"{robot_name}.yaml").base
    scene = load_scene(ROOT / "scenes" / "large_cloth.yaml")
    table = TableTop.from_config(scene.table.model_copy(update={"yaw": yaw}))
    keep_out = BaseKeepOut(table, scene.safe_distance, footprint_radius(base, facing_table=True))
    mpc = BaseMpc(keep_out, mpc_settings_for_base(base, control_period=CONTROL_PERIOD))
    # the -y side, stops 2 cm beyond the keep-out region (as stops_around_table places them)
    half_length = table.half_size_xy[0]
    start, goal = (
        pose_beside(keep_out, 3, 0.0, 0.02),
        pose_beside(keep_out, 3, hop / half_length, 0.02),
    )
    pose, positions, arrival_time, _ = walk(mpc, start, goal, MAX_WALK_TIME)
    assert arrival_time is not None, (
        f"stuck at {np.round(pose, 3).tolist()}, goal {np.round(goal, 3)}"
    )
    assert np.linalg.norm(pose[:2] - goal[:2]) <= 0.02
    assert abs(math.degrees(math.remainder(pose[2] - goal[2], 2.0 * math.pi))) < 3.0
    assert keep_out.clearance(positions).min() >= -1e-6  # never into the keep-out
