"""The world builds from every shipped scene with both robots, as the files describe it."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from clothbt.adapters import Arm, FeatureSensor, Gripper, MobileBase, SteppedClock
from clothbt.adapters.sim import GroundTruthFeatureSensor
from clothbt.config import load_robot, load_scene

ROOT = Path(__file__).resolve().parents[2]
SCENES = sorted((ROOT / "scenes").glob("*.yaml"))
ROBOTS = [ROOT / "robots" / "a1_gluon.yaml", ROOT / "robots" / "husky_xarm6.yaml"]


@pytest.mark.parametrize("robot_path", ROBOTS, ids=lambda p: p.stem)
@pytest.mark.parametrize("scene_path", SCENES, ids=lambda p: p.stem)
def test_world_builds_from_every_scene(make_world, robot_path: Path, scene_path: Path):
    robot, scene = load_robot(robot_path), load_scene(scene_path)
    world = make_world(robot, scene, apply_initial=False)

    nx, ny = scene.cloth.resolution
    vertices = world.cloth_vertices()
    assert vertices.shape == (nx * ny, 3)
    # spread at its pose on the table top: every feature is at its target
    assert world.stacked_feature_error() < 1e-3
    assert world.coverage() == pytest.approx(1.0, abs=0.01)
    assert np.all(np.abs(vertices[:, 2] - scene.table.height) < 0.01)

    start = scene.start_pose_for(robot.name)
    x, y, yaw = world.base.pose()
    assert (x, y) == pytest.approx(start.position) and yaw == pytest.approx(start.yaw)
    assert world.robot_table_clearance() >= scene.safe_distance - 1e-3  # yaw written 1.5708

    # the arm is bolted on the base: its root sits at the mount pose on the mount link
    base_id, _ = world.robot_body_ids
    assert p.getNumJoints(base_id, physicsClientId=world.client) > 0
    tcp_position, _ = world.tcp_pose_in_world()
    assert math.dist(tcp_position[:2], (x, y)) < 1.0

    assert isinstance(world.base, MobileBase)
    assert isinstance(world.arm, Arm)
    assert isinstance(world.gripper, Gripper)
    assert isinstance(world.clock, SteppedClock)
    assert isinstance(GroundTruthFeatureSensor(world), FeatureSensor)
    assert world.time == 0.0


@pytest.mark.slow
def test_condition2_starts_with_the_papers_stacked_error(make_world, a1_robot):
    """The hidden helper displaces features 2 and 3; the paper's initial error is 0.524 m."""
    scene = load_scene(ROOT / "scenes" / "condition2.yaml")
    world = make_world(a1_robot, scene)
    truth = world.ground_truth()
    assert truth.stacked_error == pytest.approx(0.52, abs=0.06)
    errors = dict(zip(truth.feature_ids.tolist(), truth.feature_errors, strict=True))
    assert errors[2] > 0.25 and errors[3] > 0.25
    assert errors[1] < 0.05 and errors[4] < 0.05  # the far end stays, as in the paper
    assert truth.coverage < 0.95
    assert world.time == 0.0  # preparation is not task time


@pytest.mark.slow
def test_large_cloth_needs_two_standing_positions(make_world, a1_robot):
    """Both ends start deformed, and the end features lie farther apart than the arm can
    span from any one standing position."""
    scene = load_scene(ROOT / "scenes" / "large_cloth.yaml")
    world = make_world(a1_robot, scene)
    truth = world.ground_truth()
    errors = dict(zip(truth.feature_ids.tolist(), truth.feature_errors, strict=True))
    left, right = max(errors[2], errors[3]), max(errors[1], errors[4])
    assert left > 3 * scene.tolerance and right > 3 * scene.tolerance
    # upper bound of the reach: the arm's chain of joint offsets plus the tool offset
    _, arm_id = world.robot_body_ids
    reach = sum(
        np.linalg.norm(p.getJointInfo(arm_id, j, physicsClientId=world.client)[14])
        for j in range(p.getNumJoints(arm_id, physicsClientId=world.client))
    )
    span = np.linalg.norm(np.subtract(scene.target_xy(2), scene.target_xy(1)))
    assert span > 2 * reach


def test_cloth_texture_hook(make_world, a1_robot, small_scene, tmp_path):
    import cv2

    from clothbt.adapters.sim import SimulationError

    world = make_world(a1_robot, small_scene, apply_initial=False)
    image = np.zeros((64, 128, 3), dtype=np.uint8)
    image[:, :64] = (0, 0, 255)
    cv2.imwrite(str(tmp_path / "texture.png"), image)
    world.apply_cloth_texture(tmp_path / "texture.png")
    with pytest.raises(SimulationError, match="texture"):
        world.apply_cloth_texture(tmp_path / "missing.png")
