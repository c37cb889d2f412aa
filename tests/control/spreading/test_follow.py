"""The directional diminishing-rigidity model of how the cloth follows a grasp."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.control.spreading.follow import FollowModel

MODEL = FollowModel(pull_length=2.0, side_length=0.8, push_length=0.4, range_length=1.5)


def test_the_grasped_point_moves_with_the_gripper():
    w = MODEL.weights(np.array([[0.3, 0.2]]), np.array([0.3, 0.2]), np.array([1.0, 0.0]))
    assert w[0] == pytest.approx(1.0)


def test_cloth_behind_a_pull_follows_more_than_beside_more_than_ahead():
    grasp, drag = np.zeros(2), np.array([1.0, 0.0])
    behind, beside, ahead = [-0.5, 0.0], [0.0, 0.5], [0.5, 0.0]
    w = MODEL.weights(np.array([behind, beside, ahead]), grasp, drag)
    cut = (0.5 / 1.5) ** 2 * np.array([0.25, 0.625, 1.0])  # a quarter behind, all ahead
    np.testing.assert_allclose(w, np.exp(-0.5 / np.array([2.0, 0.8, 0.4]) - cut))
    assert w[0] > w[1] > w[2]


def test_weights_decay_with_distance_and_build_the_jacobian_prior():
    points = np.array([[-0.1 * k, 0.0] for k in range(1, 6)])
    w = MODEL.weights(points, np.zeros(2), np.array([0.0, 1.0]))
    assert np.all(np.diff(w) < 0)
    jacobian = MODEL.jacobian(points, np.zeros(2), np.array([0.0, 1.0]))
    assert jacobian.shape == (10, 2)
    np.testing.assert_allclose(jacobian[0::2, 0], w)
    np.testing.assert_allclose(jacobian[0::2, 1], 0.0)
    moved = MODEL.displacements(points, np.zeros(2), np.array([0.0, 0.2]))
    np.testing.assert_allclose(moved[:, 1], 0.2 * w)


def test_lengths_must_be_positive():
    with pytest.raises(ValueError, match="push_length"):
        FollowModel(push_length=0.0)


def test_the_fan_of_grasps_and_directions_matches_one_at_a_time():
    rng = np.random.default_rng(3)
    points, grasps = rng.uniform(-1, 1, (5, 2)), rng.uniform(-1, 1, (4, 2))
    angles = np.linspace(0, 2 * np.pi, 7, endpoint=False)
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    fan = MODEL.weights_fan(points, grasps, directions)
    for g, grasp in enumerate(grasps):
        for u, direction in enumerate(directions):
            np.testing.assert_allclose(fan[g, u], MODEL.weights(points, grasp, direction))
