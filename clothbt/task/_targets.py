"""Where the features must go: the targets of a scene."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..config import SceneConfig


def scene_targets(scene: SceneConfig) -> dict[int, np.ndarray]:
    """Feature id -> target xy (m, world): the override, else the feature on the spread cloth."""
    cloth = scene.cloth
    c, s = math.cos(cloth.pose.yaw), math.sin(cloth.pose.yaw)
    targets = {}
    for feature in scene.features:
        if feature.id in scene.targets:
            targets[feature.id] = np.asarray(scene.targets[feature.id], float)
            continue
        local = np.array([(feature.uv[0] - 0.5) * cloth.size[0],
                          (feature.uv[1] - 0.5) * cloth.size[1]])  # fmt: skip
        targets[feature.id] = np.asarray(cloth.pose.position, float) + np.array(
            [c * local[0] - s * local[1], s * local[0] + c * local[1]]
        )
    return targets
