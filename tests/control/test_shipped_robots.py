"""Pinocchio's tcp against PyBullet's for the robot files the simulator loads."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet as p
import pytest

from clothbt.config import load_robot
from clothbt.control import TableTop
from clothbt.control.ik import DifferentialIk, DifferentialIkSettings
from clothbt.control.kinematics import MobileManipulatorKinematics, description_from_robot_config
from clothbt.control.mpc import (
    BaseKeepOut,
    BaseMpc,
    Workspace,
    footprint_radius,
    mpc_settings_for_base,
)

ROBOTS = Path(__file__).resolve().parents[2] / "robots"
ROBOT_FILES = sorted(ROBOTS.glob("*.yaml"))


def _names(client, body):
    joints, links = {}, {p.getBodyInfo(body, physicsClientId=client)[0].decode(): -1}
    for j in range(p.getNumJoints(body, physicsClientId=client)):
        info = p.getJointInfo(body, j, physicsClientId=client)
        joints[info[1].decode()] = j
        links[info[12].decode()] = j
    return joints, links


def _link_frame(client, body, link):
    """World pose (position, quaternion xyzw) of a link's URDF frame (not its COM)."""
    if link == -1:
        position, orientation = p.getBasePositionAndOrientation(body, physicsClientId=client)
        com = p.getDynamicsInfo(body, -1, physicsClientId=client)[3:5]
        return p.multiplyTransforms(position, orientation, *p.invertTransform(*com))
    state = p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=client)
    return state[4], state[5]


def _place_base(client, body, frame):
    """Put a body's root link frame at `frame` (PyBullet poses a base by its COM)."""
    com = p.getDynamicsInfo(body, -1, physicsClientId=client)[3:5]
    position, orientation = p.multiplyTransforms(*frame, *com)
    p.resetBasePositionAndOrientation(body, position, orientation, physicsClientId=client)


def test_both_robots_are_shipped():
    assert {f.stem for f in ROBOT_FILES} >= {"a1_gluon", "husky_xarm6"}


@pytest.mark.parametrize("robot_file", ROBOT_FILES, ids=lambda f: f.stem)
def test_tcp_matches_pybullet_for_100_random_configurations(robot_file):
    robot = load_robot(robot_file)
    kin = MobileManipulatorKinematics(description_from_robot_config(robot))
    client = p.connect(p.DIRECT)
    try:
        base = p.loadURDF(robot.base.urdf, useFixedBase=True, physicsClientId=client)
        arm = p.loadURDF(robot.arm.urdf, useFixedBase=True, physicsClientId=client)
        _, base_links = _names(client, base)
        arm_joints, arm_links = _names(client, arm)
        mount = (robot.arm.mount_pose.xyz, p.getQuaternionFromEuler(robot.arm.mount_pose.rpy))
        tcp_offset = (robot.arm.tcp_offset.xyz, p.getQuaternionFromEuler(robot.arm.tcp_offset.rpy))
        rng = np.random.default_rng(7)
        worst_position, worst_angle = 0.0, 0.0
        for _ in range(100):
            q = kin.random_configuration(rng)
            x, y, yaw = q[:3]
            root = ((x, y, robot.base.standing_height), p.getQuaternionFromEuler((0, 0, yaw)))
            _place_base(client, base, root)
            mount_frame = _link_frame(client, base, base_links[robot.arm.mount_link])
            _place_base(client, arm, p.multiplyTransforms(*mount_frame, *mount))
            for name, value in zip(robot.arm.joints, q[3:], strict=True):
                p.resetJointState(arm, arm_joints[name], value, physicsClientId=client)
            tcp_link = _link_frame(client, arm, arm_links[robot.arm.tcp_frame])
            position, quaternion = p.multiplyTransforms(*tcp_link, *tcp_offset)
            rotation = np.array(p.getMatrixFromQuaternion(quaternion)).reshape(3, 3)
            transform = kin.transform_tcp_to_world(q)
            worst_position = max(worst_position, np.linalg.norm(transform[:3, 3] - position))
            angle = np.degrees(np.linalg.norm(pin.log3(transform[:3, :3] @ rotation.T)))
            worst_angle = max(worst_angle, angle)
    finally:
        p.disconnect(client)
    assert worst_position < 1e-3, f"{robot.name}: {worst_position * 1000:.3f} mm"
    assert worst_angle < 0.5, f"{robot.name}: {worst_angle:.3f} deg"


@pytest.mark.parametrize("robot_file", ROBOT_FILES, ids=lambda f: f.stem)
def test_home_posture_points_the_gripper_down(robot_file):
    robot = load_robot(robot_file)
    kin = MobileManipulatorKinematics(description_from_robot_config(robot))
    q = kin.configuration((0.0, 0.0, 0.0), robot.arm.home)
    assert kin.tcp_approach_axis_in_world(q)[2] < -0.99
    np.testing.assert_allclose(kin.velocity_limit[3:], robot.arm.max_joint_velocity)


@pytest.mark.parametrize("robot_file", ROBOT_FILES, ids=lambda f: f.stem)
def test_ik_lowers_the_tcp_onto_the_table_and_no_further(robot_file):
    robot = load_robot(robot_file)
    kin = MobileManipulatorKinematics(description_from_robot_config(robot))
    q = kin.configuration((0.0, 0.0, 0.0), robot.arm.home)
    tcp_x = kin.tcp_position_in_world(q)[0]
    table = TableTop(centre_xy=(tcp_x + 0.4, 0.0), yaw=0.0, size_xy=(1.0, 1.2), top_height=0.28)
    settings = DifferentialIkSettings()
    ik = DifferentialIk(kin, table, settings)
    for _ in range(600):  # 6 s at 100 Hz: down at 5 cm/s, forward at 1 cm/s
        result = ik.solve(q, np.array([0.01, 0.0, -0.05]))
        assert result.ok
        q = q + 0.01 * result.velocity
        assert kin.tcp_position_in_world(q)[2] >= 0.28 + settings.tcp_clearance - 1e-3
    tcp = kin.tcp_position_in_world(q)
    assert tcp[2] == pytest.approx(0.28 + settings.tcp_clearance, abs=5e-3)
    assert tcp[0] == pytest.approx(tcp_x + 0.06, abs=5e-3)  # it kept tracking forward motion
    assert kin.tcp_approach_axis_in_world(q)[2] < -0.995  # still pointing down


@pytest.mark.slow
@pytest.mark.parametrize("robot_file", ROBOT_FILES, ids=lambda f: f.stem)
def test_base_mpc_with_the_robot_limits_walks_around_the_table(robot_file):
    base = load_robot(robot_file).base
    table = TableTop(centre_xy=(0.0, 0.0), yaw=0.2, size_xy=(1.6, 1.0), top_height=0.28)
    keep_out = BaseKeepOut(table, safe_distance=0.2, footprint_radius=footprint_radius(base))
    settings = mpc_settings_for_base(base)
    mpc = BaseMpc(keep_out, settings, workspace=Workspace(-5.0, 5.0, -5.0, 5.0))
    start, goal = np.array([-2.5, 0.3, 0.0]), np.array([2.5, -0.3, math.pi])
    mpc.set_goal(start, goal)
    pose, velocity = start.copy(), np.zeros(3)
    for _ in range(8000):
        result = mpc.solve(pose, velocity)
        assert result.ok
        if result.goal_reached:
            break
        forward, lateral, yaw_rate = result.velocity_in_base(pose[2])
        assert abs(forward) <= base.max_velocity.linear + 1e-6
        assert abs(lateral) <= base.max_velocity.lateral + 1e-3
        # The plant executes base-frame forward/lateral/yaw-rate commands.
        c, s = math.cos(pose[2]), math.sin(pose[2])
        velocity = np.array([c * forward - s * lateral, s * forward + c * lateral, yaw_rate])
        pose = pose + settings.control_period * velocity
        assert keep_out.clearance(pose[:2]) >= 0.0
    assert result.goal_reached
    assert np.linalg.norm(pose[:2] - goal[:2]) < 0.02
    assert abs(math.degrees(math.remainder(pose[2] - goal[2], 2 * math.pi))) < 3.0


def test_footprint_radius_choices():
    base = load_robot(ROBOTS / "a1_gluon.yaml").base
    length, width = base.footprint
    assert footprint_radius(base) == pytest.approx(0.5 * math.hypot(length, width))
    assert footprint_radius(base, facing_table=True) == pytest.approx(0.5 * length)
