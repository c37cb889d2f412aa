"""The cloth at rest, the gripper's fixed-point contact, release, and determinism."""

from __future__ import annotations

import math

import numpy as np
import pytest
from _sim_helpers import move_tool_to, ready_robot, with_robot_start

from clothbt.config import ClothPhysics, Perturbation


@pytest.mark.slow
def test_flat_cloth_left_alone_stays_on_the_table(make_world, a1_robot, small_scene):
    world = make_world(a1_robot, small_scene)
    before = world.cloth_vertices()
    world.clock.sleep(5.0)
    after = world.cloth_vertices()
    margin = small_scene.cloth.physics.collision_margin
    top = small_scene.table.height
    # resting one collision margin above the top (never below it, never lifted)
    assert np.all(after[:, 2] > top - 1e-3)
    assert np.all(after[:, 2] < top + 2 * margin)
    assert np.max(np.linalg.norm(after[:, :2] - before[:, :2], axis=1)) < 0.005
    assert world.coverage() == pytest.approx(1.0, abs=0.01)
    assert world.time == pytest.approx(5.0, abs=world.dt)


@pytest.fixture
def world_at_corner(make_world, a1_robot, small_scene):
    """A1 standing so that its home tool point is above the cloth's (0, 0) corner."""
    corner = small_scene.uv_to_spread_xy((0.0, 0.0))
    scene = with_robot_start(small_scene, corner[0] + 0.05, -0.70, math.pi / 2)
    world = make_world(a1_robot, scene)
    ready_robot(world)
    return world


def _corner_indices(world) -> tuple[int, int]:
    grid = world.cloth_grid
    return grid.index(0, 0), grid.index(grid.nx - 1, grid.ny - 1)


@pytest.mark.slow
def test_grasp_and_drag_moves_the_grasped_corner_more_than_the_far_one(world_at_corner):
    world = world_at_corner
    near, far = _corner_indices(world)
    start = world.cloth_vertices()
    move_tool_to(world, start[near], duration=1.5)
    world.gripper.close()
    world.clock.sleep(0.6)
    assert world.gripper.is_closed() and world.gripper.is_grasping()
    assert near in world.gripper.held_vertices

    drag = np.array([0.12, 0.10, 0.02])  # along the table and across it, slightly lifted
    tool_before, _ = world.tcp_pose_in_world()
    move_tool_to(world, tool_before + drag, duration=2.0)
    tool_after, _ = world.tcp_pose_in_world()
    end = world.cloth_vertices()
    corner_moved = end[near] - start[near]
    far_moved = np.linalg.norm(end[far] - start[far])
    assert np.linalg.norm(tool_after - tool_before - drag) < 0.01
    assert np.linalg.norm(corner_moved[:2] - drag[:2]) < 0.02  # it went with the gripper
    assert far_moved < 0.5 * np.linalg.norm(corner_moved[:2])


@pytest.mark.slow
def test_releasing_leaves_the_cloth_where_it_was(world_at_corner):
    """After opening, nothing follows the tool and the cloth comes to rest near where it
    was let go. A mass-spring cloth resists compression (real cloth buckles), so a
    pushed cloth relaxes part of the push back along the pushed row; the rest stays."""
    world = world_at_corner
    grid = world.cloth_grid
    near = grid.index(0, 0)
    move_tool_to(world, world.cloth_vertices()[near], duration=1.5)
    world.gripper.close()
    world.clock.sleep(0.6)
    tool, _ = world.tcp_pose_in_world()
    push = np.array([0.0, 0.08, 0.0])  # across the cloth
    move_tool_to(world, tool + push, duration=1.5)
    held = world.cloth_vertices()
    world.gripper.open()
    assert not world.gripper.is_grasping() and world.gripper.held_vertices == []
    tool, _ = world.tcp_pose_in_world()
    move_tool_to(world, tool + np.array([0.0, 0.10, 0.08]), duration=1.0)  # away, up
    world.clock.sleep(1.0)
    released = world.cloth_vertices()
    moved = np.linalg.norm(released[:, :2] - held[:, :2], axis=1)
    assert np.dot(released[near, :2] - held[near, :2], push[:2]) <= 0.0  # did not follow
    assert moved[near] < 0.5 * np.linalg.norm(push)  # most of the push stays
    far_half = grid.uv[:, 0] > 0.5
    assert np.max(moved[far_half]) < 0.015
    assert np.all(released[:, 2] < world.scene_config.table.height + 0.01)  # lies flat
    world.step(24)
    speed = np.linalg.norm(world.cloth_vertices() - released, axis=1) / (24 * world.dt)
    assert np.max(speed) < 0.01  # at rest


@pytest.mark.slow
def test_gripper_closed_3cm_above_the_cloth_grasps_nothing(world_at_corner):
    world = world_at_corner
    near, _ = _corner_indices(world)
    start = world.cloth_vertices()
    move_tool_to(world, start[near] + np.array([0.0, 0.0, 0.03]), duration=1.5)
    world.gripper.close()
    world.clock.sleep(0.6)
    assert world.gripper.is_closed()
    assert not world.gripper.is_grasping()
    assert world.gripper.held_vertices == []
    tool, _ = world.tcp_pose_in_world()
    move_tool_to(world, tool + np.array([0.1, 0.1, 0.0]), duration=1.0)
    assert np.linalg.norm(world.cloth_vertices()[near] - start[near]) < 0.005


def _run(make_world, robot, scene, steps: int) -> np.ndarray:
    world = make_world(robot, scene)
    world.base.stand_up()
    world.arm.send_joint_velocities(np.array([0.2, -0.1, 0.1, 0.0, 0.1, 0.0]))
    world.step(steps)
    return world.cloth_vertices()


@pytest.mark.slow
def test_same_scene_and_seed_give_identical_vertices(make_world, a1_robot, small_scene):
    perturbed = small_scene.model_copy(
        update={
            "cloth": small_scene.cloth.model_copy(
                update={
                    "initial": [
                        Perturbation(grasp=(1.0, 0.5), move=(-0.1, 0.05), lift=0.04, duration=0.5)
                    ],
                    "settle_time": 0.2,
                }
            )
        }
    )
    first = _run(make_world, a1_robot, perturbed, 240)
    second = _run(make_world, a1_robot, perturbed, 240)
    assert np.array_equal(first, second)
    moved = _run(make_world, a1_robot, small_scene, 240)
    assert not np.array_equal(first, moved)  # the check can fail: the scenes differ


def test_an_unstable_cloth_is_reported_not_hung(make_world, a1_robot, small_scene):
    from clothbt.adapters.sim import SimulationError

    stiff = small_scene.cloth.model_copy(
        update={"physics": ClothPhysics(elastic_stiffness=20000.0, damping_stiffness=0.0)}
    )
    scene = small_scene.model_copy(update={"cloth": stiff})
    with pytest.raises(SimulationError, match=r"elastic_stiffness|stretched|NaN"):
        world = make_world(a1_robot, scene)
        world.clock.sleep(5.0)
