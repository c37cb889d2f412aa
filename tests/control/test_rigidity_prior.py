"""The diminishing-rigidity prior for the deformation Jacobian."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.control.deformation import (
    BroydenJacobian,
    DeformationController,
    diminishing_rigidity,
)

from ._cloth_maps import CLOTH_CORNERS, DiminishingRigidityMap


def test_prior_is_the_jacobian_of_a_diminishing_rigidity_cloth():
    cloth = DiminishingRigidityMap(CLOTH_CORNERS, grasped=2, length=0.3, linear=True)
    step = 1e-6
    finite_differences = np.column_stack([
        (cloth(cloth.x0 + step * axis) - cloth(cloth.x0 - step * axis)) / (2 * step)
        for axis in np.eye(2)
    ])  # fmt: skip
    prior = diminishing_rigidity(CLOTH_CORNERS, cloth.x0, 0.3)
    assert prior.shape == (8, 2)
    assert np.allclose(prior, finite_differences, atol=1e-6)
    assert np.allclose(prior[4:6], np.eye(2))  # the grasped corner moves with the gripper


def test_prior_length_must_be_positive():
    with pytest.raises(ValueError, match="rigidity length must be > 0 m"):
        diminishing_rigidity(CLOTH_CORNERS, CLOTH_CORNERS[0], 0.0)


def test_from_the_prior_the_first_command_pulls_the_grasped_corner_home():
    """Far corners off by as much as the grasped one: the identity prior averages their
    errors and sends the gripper the wrong way; the rigidity prior does not."""
    corners = np.asarray(CLOTH_CORNERS, dtype=float)
    grasped = 2
    y = corners.copy()
    y[grasped] += [0.02, 0.0]  # the grasped corner is 2 cm right of its target
    for far in (0, 1, 3):
        y[far] += [-0.03, 0.0]  # the others 3 cm left of theirs
    y_star = corners.reshape(-1)
    home = -1.0  # the grasped corner must move in -x
    identity = DeformationController(BroydenJacobian(8, 2), gain=3.5, max_speed=0.05)
    prior = DeformationController(
        BroydenJacobian(8, 2, J0=diminishing_rigidity(y, y[grasped], 0.2)),
        gain=3.5, max_speed=0.05,
    )  # fmt: skip
    assert identity.command(y.reshape(-1), y_star)[0] * home < 0.0
    assert prior.command(y.reshape(-1), y_star)[0] * home > 0.0
