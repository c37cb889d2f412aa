from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from clothbt.config import load_robot
from clothbt.control import SolveStatus, TableTop, UnreachableGoalError
from clothbt.control.mpc import (
    BaseKeepOut,
    BaseMpc,
    BaseMpcSettings,
    Workspace,
    footprint_radius,
    mpc_settings_for_base,
    plan_waypoints_around_table,
)
from clothbt.control.mpc._path_reference import passed_waypoint

TABLE = TableTop(centre_xy=(0.5, 0.2), yaw=0.3, size_xy=(1.6, 1.0), top_height=0.28)
KEEP_OUT = BaseKeepOut(TABLE, safe_distance=0.25, footprint_radius=0.35)
WORKSPACE = Workspace(-4.0, 4.0, -4.0, 4.0)


def _drive(mpc, start, max_steps=4000):
    """Closed loop at the control period; the base follows the command exactly."""
    settings = mpc.settings
    pose, velocity = np.array(start, dtype=float), np.zeros(3)
    executed, predicted, results = [pose.copy()], [], []
    for _ in range(max_steps):
        result = mpc.solve(pose, velocity)
        results.append(result)
        predicted.append(result.predicted_poses[:, :2])
        if result.goal_reached:
            break
        velocity = result.velocity
        pose = pose + settings.control_period * velocity
        executed.append(pose.copy())
    return pose, np.array(executed), np.concatenate(predicted), results


@pytest.mark.slow
def test_reaches_a_goal_behind_the_table_without_entering_the_keep_out_region():
    mpc = BaseMpc(KEEP_OUT, workspace=WORKSPACE)
    start = np.array([-1.6, 0.4, 0.0])
    goal = np.array([2.5, -0.1, math.pi / 2])
    waypoints = mpc.set_goal(start, goal)
    assert len(waypoints) >= 1  # the straight line crosses the table
    pose, executed, predicted, results = _drive(mpc, start)
    assert results[-1].goal_reached
    assert np.linalg.norm(pose[:2] - goal[:2]) < 0.02
    assert abs(math.degrees(math.remainder(pose[2] - goal[2], 2 * math.pi))) < 3.0
    assert all(r.status is SolveStatus.SOLVED for r in results)
    assert KEEP_OUT.clearance(executed[:, :2]).min() >= 0.0
    assert KEEP_OUT.clearance(predicted).min() >= 0.0
    velocities = np.array([r.velocity for r in results])
    s = mpc.settings
    assert np.linalg.norm(velocities[:, :2], axis=1).max() <= s.max_speed + 1e-6
    assert np.abs(velocities[:, 2]).max() <= s.max_yaw_rate + 1e-6
    changes = np.abs(np.diff(velocities, axis=0))
    assert changes[:, :2].max() <= s.max_acceleration * s.control_period + 1e-4


def test_keep_out_holds_even_when_the_reference_cuts_through_the_table():
    mpc = BaseMpc(KEEP_OUT, workspace=WORKSPACE)
    start = np.array([-1.6, 0.2, 0.0])
    mpc.set_goal(start, np.array([2.6, 0.4, 0.0]), waypoints=[])  # no way around given
    _, executed, predicted, _ = _drive(mpc, start, max_steps=800)
    assert KEEP_OUT.clearance(executed[:, :2]).min() >= 0.0
    assert KEEP_OUT.clearance(predicted).min() >= 0.0
    assert KEEP_OUT.clearance(executed[-1, :2]) < 0.05  # it pressed against the boundary


def test_goal_inside_the_keep_out_region_is_a_clear_error():
    mpc = BaseMpc(KEEP_OUT, workspace=WORKSPACE)
    inside = np.array([*TABLE.corners_in_world(0.3)[0], 0.0])
    with pytest.raises(UnreachableGoalError, match=r"goal .* m inside the keep-out region"):
        mpc.set_goal(np.array([-1.6, 0.4, 0.0]), inside)


def test_goal_outside_the_workspace_is_a_clear_error():
    mpc = BaseMpc(KEEP_OUT, workspace=WORKSPACE)
    with pytest.raises(UnreachableGoalError, match="outside the workspace"):
        mpc.set_goal(np.array([-1.6, 0.4, 0.0]), np.array([3.9, 0.0, 0.0]))


def test_workspace_without_a_way_around_is_a_clear_error():
    narrow = Workspace(-3.0, 3.0, -0.6, 1.0)  # the table blocks the whole corridor
    mpc = BaseMpc(KEEP_OUT, workspace=narrow)
    with pytest.raises(UnreachableGoalError, match="no path"):
        mpc.set_goal(np.array([-2.0, 0.2, 0.0]), np.array([2.5, 0.5, 0.0]))


def test_waypoints_empty_when_the_straight_line_is_free():
    start, goal = np.array([-1.5, -1.5]), np.array([2.5, -1.5])
    assert plan_waypoints_around_table(start, goal, KEEP_OUT) == []


def test_failed_solve_brakes_instead_of_using_the_solution():
    mpc = BaseMpc(KEEP_OUT, BaseMpcSettings(), workspace=WORKSPACE)
    mpc.set_goal(np.array([-1.6, 0.4, 0.0]), np.array([2.5, -0.1, 0.0]))
    mpc._qp._solver.update_settings(max_iter=1)
    velocity = np.array([0.3, -0.2, 0.5])
    result = mpc.solve(np.array([-1.6, 0.4, 0.0]), velocity)
    assert result.status is SolveStatus.NOT_CONVERGED
    step = np.array([0.8, 0.8, 1.5]) * 0.01
    np.testing.assert_allclose(result.velocity, velocity - np.sign(velocity) * step)


def test_velocity_in_base_frame():
    mpc = BaseMpc(KEEP_OUT, workspace=WORKSPACE)
    facing_y = np.array([-1.6, 0.4, math.pi / 2])
    mpc.set_goal(facing_y, np.array([-1.6, 1.4, math.pi / 2]))
    result = mpc.solve(facing_y, np.zeros(3))
    forward, left, _ = result.velocity_in_base(math.pi / 2)
    assert forward > 0.0 and abs(left) < 1e-3  # facing +y, goal straight ahead


@pytest.mark.slow
def test_differential_drive_base_goes_around_and_arrives_facing_the_goal():
    """Husky-like: no lateral velocity; the plant executes only forward speed and yaw rate."""
    keep_out = BaseKeepOut(TABLE, safe_distance=0.25, footprint_radius=0.62)
    settings = BaseMpcSettings(max_lateral_speed=0.0, heading_follows_path=True)
    mpc = BaseMpc(keep_out, settings, workspace=Workspace(-5.0, 5.0, -5.0, 5.0))
    start, goal = np.array([-2.2, 0.4, math.pi]), np.array([3.0, -0.1, math.pi])
    mpc.set_goal(start, goal)
    pose, velocity = start.copy(), np.zeros(3)
    executed, largest_lateral = [pose[:2].copy()], 0.0
    for _ in range(6000):
        result = mpc.solve(pose, velocity)
        assert result.ok
        assert keep_out.clearance(result.predicted_poses[:, :2]).min() >= 0.0
        if result.goal_reached:
            break
        forward, lateral, yaw_rate = result.velocity_in_base(pose[2])
        largest_lateral = max(largest_lateral, abs(lateral))
        velocity = np.array([math.cos(pose[2]) * forward, math.sin(pose[2]) * forward, yaw_rate])
        pose = pose + settings.control_period * velocity
        executed.append(pose[:2].copy())
    assert result.goal_reached
    assert np.linalg.norm(pose[:2] - goal[:2]) < 0.02
    assert abs(math.degrees(math.remainder(pose[2] - goal[2], 2 * math.pi))) < 3.0
    assert largest_lateral < 1e-4  # m/s: the plan never asks for sideways motion
    assert keep_out.clearance(np.array(executed)).min() >= 0.0


def test_final_approach_from_inside_the_keep_out_region_is_a_clear_error():
    settings = BaseMpcSettings(max_lateral_speed=0.0, heading_follows_path=True)
    mpc = BaseMpc(KEEP_OUT, settings, workspace=WORKSPACE)
    beside = TABLE.centre_xy + TABLE.rotation_table_to_world @ np.array([1.6, 0.0])
    facing_away = TABLE.yaw  # backing in: the straight approach would start over the table
    with pytest.raises(UnreachableGoalError, match=r"approach point before the goal .* keep-out"):
        mpc.set_goal(np.array([-2.0, 0.0, 0.0]), np.array([*beside, facing_away]))


def test_disturbance_into_the_keep_out_region_gives_a_plan_back_out():
    mpc = BaseMpc(KEEP_OUT, workspace=WORKSPACE)
    start = np.array([-1.6, 0.4, 0.0])
    mpc.set_goal(start, np.array([-1.6, 1.6, 0.0]))
    # Pushed (e.g. by the cloth) 5 cm into the region on the table's -x side.
    side_point = TABLE.centre_xy + TABLE.rotation_table_to_world @ np.array([-1.35, 0.0])
    assert KEEP_OUT.clearance(side_point) == pytest.approx(-0.05)
    result = mpc.solve(np.array([*side_point, TABLE.yaw]), np.zeros(3))
    assert result.status is SolveStatus.SOLVED
    assert result.keep_out_violation > 0.0
    outward = -TABLE.rotation_table_to_world[:, 0]
    assert result.predicted_velocities[:5, :2] @ outward @ np.ones(5) > 0.0  # heads back out
    assert KEEP_OUT.clearance(result.predicted_poses[-1, :2]) > -0.05


def test_same_inputs_give_the_same_plan():
    runs = []
    for _ in range(2):
        mpc = BaseMpc(KEEP_OUT, workspace=WORKSPACE)
        start = np.array([-1.6, 0.4, 0.0])
        mpc.set_goal(start, np.array([2.5, -0.1, math.pi / 2]))
        _, executed, _, _ = _drive(mpc, start, max_steps=300)
        runs.append(executed)
    np.testing.assert_array_equal(runs[0], runs[1])


@pytest.mark.slow
def test_start_inside_the_keep_out_region_leaves_it_first():
    # Standing 5 cm too close to the table's -y side (e.g. a stricter footprint model than
    # the scene's): the plan backs out, then goes around to a goal on the other side.
    mpc = BaseMpc(KEEP_OUT, workspace=WORKSPACE)
    local = np.array([0.0, -(0.5 + KEEP_OUT.margin - 0.05)])
    start_xy = TABLE.centre_xy + TABLE.rotation_table_to_world @ local
    start = np.array([*start_xy, TABLE.yaw + math.pi / 2])
    assert KEEP_OUT.clearance(start_xy) == pytest.approx(-0.05)
    goal = np.array([*(TABLE.centre_xy + TABLE.rotation_table_to_world @ [0.0, 1.3]), 0.0])
    waypoints = mpc.set_goal(start, goal)
    assert KEEP_OUT.clearance(waypoints[0]) > 0.0  # first: straight out
    pose, executed, _, results = _drive(mpc, start)
    assert results[-1].goal_reached
    assert np.linalg.norm(pose[:2] - goal[:2]) < 0.02
    clearance = KEEP_OUT.clearance(executed[:, :2])
    assert clearance.min() >= -0.05 - 1e-9  # never deeper than it started
    left = int(np.argmax(clearance >= 0.0))
    assert np.all(clearance[left:] >= 0.0)  # once out, it stays out


def test_corner_waypoint_before_a_standing_pose_is_passed_not_deadlocked():
    """Regression: A1 at the large-cloth table (2.2 x 0.8 m, safe distance 0.15 m as the scene
    had then), near side to a standing pose on the far side. The MPC rounds the last corner
    inside its waypoint; the carrot then ran back to the waypoint first and the plan settled on
    velocity 0 at (-1.556, 0.897) for ever."""
    base = load_robot(Path(__file__).resolve().parents[2] / "robots" / "a1_gluon.yaml").base
    table = TableTop(centre_xy=(0.0, 0.0), yaw=0.0, size_xy=(2.2, 0.8), top_height=0.28)
    keep_out = BaseKeepOut(table, 0.15, footprint_radius(base, facing_table=True))
    settings = mpc_settings_for_base(base, control_period=1.0 / 30.0)
    mpc = BaseMpc(keep_out, settings)
    start, goal = np.array([0.0, -0.8, math.pi / 2]), np.array([-0.6, 0.82, -math.pi / 2])
    waypoints = mpc.set_goal(start, goal)
    np.testing.assert_allclose(waypoints, [[0.0, -0.852], [-1.6, -0.9], [-1.6, 0.9]], atol=1e-9)
    pose, executed, _, results = _drive(mpc, start, max_steps=1800)  # 60 s
    assert results[-1].goal_reached, f"stuck at {np.round(pose, 3).tolist()}"
    assert len(results) * settings.control_period < 25.0  # s; ~16 s at cruise speed
    assert np.linalg.norm(pose[:2] - goal[:2]) < 0.02
    assert keep_out.clearance(executed[:, :2]).min() >= -1e-6
    assert mpc.waypoints == []


def test_a_waypoint_counts_as_passed_beyond_the_bisector_of_its_turn():
    previous, corner, after = np.array([0.0, -1.0]), np.array([0.0, 0.0]), np.array([1.0, 0.0])
    assert passed_waypoint(previous, corner, after, np.array([0.05, -0.01]))  # cut inside
    assert not passed_waypoint(previous, corner, after, np.array([0.05, -0.2]))  # still coming
    assert not passed_waypoint(previous, corner, after, np.array([-0.05, -0.02]))
    u_turn_back = np.array([0.0, -2.0])
    assert passed_waypoint(previous, corner, u_turn_back, np.array([0.3, -0.1]))  # heading back
    assert not passed_waypoint(previous, corner, u_turn_back, np.array([0.3, 0.1]))
