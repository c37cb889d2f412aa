"""Base, arm and feature sensor adapters of the simulated world."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from clothbt.adapters.sim import GroundTruthFeatureSensor, SimulationError

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_legged_base_lies_until_it_stands_up(make_world, a1_robot, small_scene):
    world = make_world(a1_robot, small_scene, apply_initial=False)
    assert not world.base.is_standing()
    with pytest.raises(SimulationError, match="stand_up"):
        world.base.send_velocity(0.1, 0.0, 0.0)
    world.base.stop()  # always allowed
    world.base.stand_up()
    world.clock.sleep(a1_robot.base.stand_up_duration / 2)
    assert not world.base.is_standing()
    world.clock.sleep(a1_robot.base.stand_up_duration / 2 + world.dt)
    assert world.base.is_standing()
    assert world.base.height() == pytest.approx(a1_robot.base.standing_height)


@pytest.mark.slow
def test_base_tracks_velocity_within_its_limits(make_world, a1_robot, small_scene):
    world = make_world(a1_robot, small_scene, apply_initial=False)
    world.base.stand_up()
    world.clock.sleep(2.0)
    x0, y0, _ = world.base.pose()
    limits = a1_robot.base.max_velocity
    world.base.send_velocity(10.0, 0.0, 0.0)  # far beyond the limit: clamped
    world.clock.sleep(3.0)
    assert world.base.velocity()[0] == pytest.approx(limits.linear)
    x1, y1, yaw1 = world.base.pose()
    ramp = limits.linear / a1_robot.base.max_acceleration.linear  # s to reach full speed
    expected = limits.linear * (3.0 - ramp / 2)
    # facing +y (yaw pi/2): forward is +y in the world
    assert math.hypot(x1 - x0, y1 - y0) == pytest.approx(expected, rel=0.01)
    assert (y1 - y0) == pytest.approx(expected, rel=0.01)
    world.base.send_velocity(0.0, 0.0, 0.5)  # turn on the spot
    world.clock.sleep(2.0)
    world.base.stop()
    world.clock.sleep(2.0)
    assert world.base.velocity() == pytest.approx((0.0, 0.0, 0.0))
    _, _, yaw2 = world.base.pose()
    # ramping up loses what ramping down gains: 0.5 rad/s for 2 s
    assert yaw2 - yaw1 == pytest.approx(0.5 * 2.0, abs=0.01)


def test_wheeled_base_cannot_strafe(make_world, husky_robot, small_scene):
    world = make_world(husky_robot, small_scene, apply_initial=False)
    assert world.base.is_standing()
    x0, y0, _ = world.base.pose()
    world.base.send_velocity(0.0, 0.3, 0.0)
    world.clock.sleep(1.0)
    assert world.base.pose()[:2] == pytest.approx((x0, y0))


def test_arm_scales_fast_commands_and_goes_home(make_world, a1_robot, small_scene):
    world = make_world(a1_robot, small_scene, apply_initial=False)
    arm = world.arm
    limits = np.array(a1_robot.arm.max_joint_velocity)
    command = np.array([3.0, 0.0, 0.0, 0.0, 0.0, 1.0])  # joint 1 twice its limit
    arm.send_joint_velocities(command)
    applied = arm.joint_velocities()
    assert np.all(np.abs(applied) <= limits + 1e-12)
    assert applied / np.linalg.norm(applied) == pytest.approx(command / np.linalg.norm(command))
    q0 = arm.joint_positions()
    world.step(24)
    assert arm.joint_positions() - q0 == pytest.approx(applied * 24 * world.dt)
    arm.home()
    assert not arm.is_home()
    distance = np.max(np.abs(np.array(a1_robot.arm.home) - arm.joint_positions()) / limits)
    world.clock.sleep(distance * 0.9)
    assert not arm.is_home()
    world.clock.sleep(distance * 0.1 + 2 * world.dt)
    assert arm.is_home()
    with pytest.raises(SimulationError, match="shape"):
        arm.send_joint_velocities(np.zeros(5))


def test_ground_truth_sensor_noise_dropout_and_rate_are_seeded(make_world, a1_robot, small_scene):
    world = make_world(a1_robot, small_scene, apply_initial=False)
    exact = GroundTruthFeatureSensor(world).features()
    assert exact.ids.tolist() == [1, 2, 3, 4]
    assert exact.xyz == pytest.approx(world.feature_positions())
    assert exact.xyz[:, :2] == pytest.approx(world.feature_targets_xy(), abs=1e-3)

    def frames(seed: int):
        sensor = GroundTruthFeatureSensor(world, noise_std=0.003, dropout=0.2, seed=seed)
        return [sensor.features() for _ in range(200)]

    a, b, c = frames(1), frames(1), frames(2)
    xyz_a = np.array([f.xyz for f in a])
    assert np.array_equal(xyz_a, np.array([f.xyz for f in b]), equal_nan=True)
    assert not np.array_equal(xyz_a, np.array([f.xyz for f in c]), equal_nan=True)
    visible = np.array([f.visible for f in a])
    assert 0.1 < 1.0 - visible.mean() < 0.3
    assert np.all(np.isnan(xyz_a[~visible]))
    errors = xyz_a[visible] - np.broadcast_to(exact.xyz, xyz_a.shape)[visible]
    assert np.std(errors) == pytest.approx(0.003, rel=0.15)

    sensor = GroundTruthFeatureSensor(world, rate_hz=30.0)
    first = sensor.features()
    world.step(4)  # 1/60 s: no new measurement yet
    assert sensor.features() is first
    world.step(4)  # 1/30 s
    assert sensor.features().timestamp == pytest.approx(8 * world.dt)


@pytest.mark.slow
def test_robot_table_contacts_are_reported(make_world, a1_robot, small_scene):
    world = make_world(a1_robot, small_scene, apply_initial=False)
    world.base.stand_up()
    world.arm.home()
    world.clock.sleep(2.5)
    assert world.robot_table_contacts() == []  # standing at its safe distance
    world.base.send_velocity(0.4, 0.0, 0.0)  # walk into the table
    world.clock.sleep(1.5)
    world.base.stop()
    world.clock.sleep(0.5)
    touching = world.robot_table_contacts()
    assert world.robot_table_clearance() == 0.0
    assert any(name.startswith("base:") for name in touching), touching


@pytest.mark.slow
def test_a_robot_left_alone_stays_exactly_where_it_was_posed(make_world, a1_robot, small_scene):
    """Robot bodies are posed, not integrated: with nothing commanded they must not drift
    (the world skips rewriting parts whose inputs did not change)."""
    import pybullet as p

    world = make_world(a1_robot, small_scene, apply_initial=False)
    world.base.stand_up()
    world.arm.home()
    world.clock.sleep(2.5)
    base_id, arm_id = world.robot_body_ids
    c = world.client

    def snapshot():
        poses = [
            np.concatenate(p.getBasePositionAndOrientation(b, physicsClientId=c))
            for b in (base_id, arm_id)
        ]
        joints = [
            p.getJointState(b, j, physicsClientId=c)[0]
            for b in (base_id, arm_id)
            for j in range(p.getNumJoints(b, physicsClientId=c))
        ]
        return np.concatenate([*poses, joints])

    before, tool_before = snapshot(), world.tcp_pose_in_world()[0]
    world.step(480)
    assert np.array_equal(snapshot(), before)
    assert np.array_equal(world.tcp_pose_in_world()[0], tool_before)


PERCEIVE = """
from clothbt.bt import NodeStatus, OutputPort, SyncActionNode
from clothbt.task import TaskNode


class PerceiveTableHeight(TaskNode, SyncActionNode):
    @classmethod
    def provided_ports(cls):
        return [OutputPort("heights", list[float])]

    def tick(self):
        sensor = self.task.table_height_sensor
        self.set_output("heights", [sensor.table_height() for _ in range(2000)])
        return NodeStatus.SUCCESS
"""


@pytest.mark.slow  # several seconds: a whole simulated run
def test_the_simulated_table_height_is_perceived_with_the_scenes_noise(tmp_path, small_scene):
    """A sim run perceives the table top with the scene's `simulation.table_height_noise`
    (default 8 mm std), drawn from the run's seeded generator."""
    from clothbt.adapters.sim import NoisyTableHeight
    from clothbt.runner import RunRequest, run

    (tmp_path / "plugins").mkdir()
    (tmp_path / "plugins/perceive.py").write_text(PERCEIVE)
    tree = tmp_path / "t.xml"
    tree.write_text('<root BTCPP_format="4"><BehaviorTree ID="T">'
                    '<PerceiveTableHeight heights="{heights}"/></BehaviorTree></root>')  # fmt: skip
    outcome = run(RunRequest(
        tree, scene_file=ROOT / "scenes/test_small.yaml", features="ground_truth",
        plugin_dirs=(tmp_path / "plugins",), out_dir=tmp_path / "run",
    ))  # fmt: skip
    assert outcome.status == "SUCCESS", outcome.error
    heights = np.array(outcome.summary["blackboard"]["heights"])
    assert abs(heights.mean() - small_scene.table.height) < 0.001
    assert heights.std() == pytest.approx(small_scene.simulation.table_height_noise, rel=0.1)
    assert small_scene.simulation.table_height_noise == 0.008
    again = NoisyTableHeight(0.28, 0.008, np.random.default_rng(4))
    assert again.table_height() != again.table_height()  # a new measurement per call
