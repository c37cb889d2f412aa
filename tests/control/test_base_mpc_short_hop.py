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

ROOT = Path(__file__).resolve().parents[2]
CONTROL_PERIOD = 1.0 / 30.0  # s, the nodes' tick


def _stop(keep_out: BaseKeepOut, along: float) -> np.ndarray:
    """A standing pose facing the table's -y side, `along` m from its middle, 2 cm beyond
    the keep-out region (as stops_around_table places them)."""
    table = keep_out.table
    local = np.array([along, -(table.half_size_xy[1] + keep_out.margin + 0.02)])
    xy = np.asarray(table.centre_xy) + table.rotation_table_to_world @ local
    inward = table.rotation_table_to_world[:, 1]
    return np.array([xy[0], xy[1], math.atan2(inward[1], inward[0])])


@pytest.mark.parametrize("robot_name", ["a1_gluon", "husky_xarm6"])
@pytest.mark.parametrize("hop", [-0.3, -0.05, 0.02, 0.05, 0.15, 0.4])
@pytest.mark.parametrize("yaw", [0.0, -2.2496])
def test_a_short_hop_along_the_side_arrives(robot_name, hop, yaw):
    base = load_robot(ROOT / "robots" / f"{robot_name}.yaml").base
    scene = load_scene(ROOT / "scenes" / "large_cloth.yaml")
    table = TableTop.from_config(scene.table.model_copy(update={"yaw": yaw}))
    keep_out = BaseKeepOut(table, scene.safe_distance, footprint_radius(base, facing_table=True))
    mpc = BaseMpc(keep_out, mpc_settings_for_base(base, control_period=CONTROL_PERIOD))
    start, goal = _stop(keep_out, 0.0), _stop(keep_out, hop)
    mpc.set_goal(start, goal)
    pose, velocity = start.copy(), np.zeros(3)
    positions = [pose[:2].copy()]
    for _ in range(round(20.0 / CONTROL_PERIOD)):
        result = mpc.solve(pose, velocity)
        assert result.ok, result.status
        if result.goal_reached:
            break
        velocity = result.velocity
        pose = pose + CONTROL_PERIOD * velocity
        positions.append(pose[:2].copy())
    else:
        pytest.fail(f"stuck at {np.round(pose, 3).tolist()} on the way to {np.round(goal, 3)}")
    assert np.linalg.norm(pose[:2] - goal[:2]) <= 0.02
    assert abs(math.degrees(math.remainder(pose[2] - goal[2], 2.0 * math.pi))) < 3.0
    assert keep_out.clearance(np.array(positions)).min() >= -1e-6  # never into the keep-out
