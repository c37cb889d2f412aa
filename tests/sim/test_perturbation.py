"""The scene's hidden helper: a move that turns the held part, and a second hand (pins)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from clothbt.config import Perturbation


def _perturbed(make_world, robot, scene, perturbation: Perturbation, settle_time: float = 0.3):
    cloth = scene.cloth.model_copy(update={"initial": [perturbation], "settle_time": settle_time})
    world = make_world(robot, scene.model_copy(update={"cloth": cloth}))
    return world.cloth_grid, world.cloth_vertices()


def _rest(make_world, robot, scene):
    world = make_world(robot, scene)
    return world.cloth_vertices()


def _left_edge_corners(grid) -> tuple[int, int]:
    return grid.nearest_vertex((0.0, 0.0)), grid.nearest_vertex((0.0, 1.0))


def _edge_angle(make_world, robot, scene, turn: float) -> float:
    """rad the left edge turned: the helper holds all of it and moves it by 15 cm."""
    grid, turned = _perturbed(make_world, robot, scene, Perturbation(
        grasp=(0.0, 0.5), radius=0.2, move=(0.15, 0.05), turn=turn, duration=1.0))  # fmt: skip
    rest = _rest(make_world, robot, scene)
    near, far = _left_edge_corners(grid)
    before, after = rest[far, :2] - rest[near, :2], turned[far, :2] - turned[near, :2]
    return math.atan2(after[1], after[0]) - math.atan2(before[1], before[0])


@pytest.mark.slow
def test_turn_rotates_the_held_edge(make_world, a1_robot, small_scene):
    assert abs(_edge_angle(make_world, a1_robot, small_scene, 0.0)) < 0.1
    turned = _edge_angle(make_world, a1_robot, small_scene, -0.6)
    # the cloth springs back a little once the helper lets go
    assert -0.7 < turned < -0.35


@pytest.mark.slow
def test_a_pin_holds_the_far_end_still_while_the_helper_drags(make_world, a1_robot, small_scene):
    # pulling the left edge outwards drags the whole cloth along, unless the right end is held
    drag = {"grasp": (0.0, 0.5), "radius": 0.1, "move": (-0.12, 0.0), "duration": 1.0}
    # looked at right after the helper lets go (the stretched cloth then springs back)
    grid, free = _perturbed(make_world, a1_robot, small_scene, Perturbation(**drag), 0.0)
    _, pinned = _perturbed(make_world, a1_robot, small_scene, Perturbation(
        **drag, pin=[(1.0, 0.5)], pin_radius=0.15), 0.0)  # fmt: skip
    rest = _rest(make_world, a1_robot, small_scene)
    right = grid.nearest_vertex((1.0, 0.5))
    left = grid.nearest_vertex((0.0, 0.5))
    moved_free = np.linalg.norm(free[right, :2] - rest[right, :2])
    moved_pinned = np.linalg.norm(pinned[right, :2] - rest[right, :2])
    assert moved_free > 0.05
    assert moved_pinned < 0.005
    assert np.linalg.norm(pinned[left, :2] - rest[left, :2] - [-0.12, 0.0]) < 0.04
