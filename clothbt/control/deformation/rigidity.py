"""A diminishing-rigidity prior for the deformation Jacobian (Berenson, IROS 2013)."""

from __future__ import annotations

import numpy as np


def diminishing_rigidity(
    feature_xy_in_world: np.ndarray, grasp_xy_in_world: np.ndarray, length: float
) -> np.ndarray:
    """Initial planar deformation Jacobian: feature i moves exp(-d_i / length) times as far
    as the gripper, along the gripper's motion, d_i (m) its distance from the grasp point.

    The paper starts from the identity (every feature moves like the gripper); that prior
    is wrong for features far from a grasp and makes the first steps drag the grasped part
    the wrong way when the far features' errors dominate. Returns (2k, 2); `length` in m.
    """
    if not length > 0.0:
        raise ValueError(f"rigidity length must be > 0 m, got {length}")
    features = np.asarray(feature_xy_in_world, dtype=float).reshape(-1, 2)
    grasp = np.asarray(grasp_xy_in_world, dtype=float).reshape(2)
    weights = np.exp(-np.linalg.norm(features - grasp, axis=1) / length)
    return np.kron(weights[:, None], np.eye(2))
