"""The scene's initial deformation, made by a hidden helper gripper."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from clothbt.config import Perturbation

from ._grasp import AnchorHolder

if TYPE_CHECKING:
    from ._world import SimWorld

RELEASE_PAUSE = 0.2  # s held still at the end before letting go


def run_perturbation(
    world: SimWorld, helper: AnchorHolder, pin: AnchorHolder, perturbation: Perturbation
) -> None:
    """Grasp the cloth at uv, move it by (dx, dy) and turn it by `turn` about the grasp
    point along a smooth path that rises to `lift` half way and comes back down, hold
    briefly, release."""
    grid = world.cloth_grid
    vertices = world.cloth_vertices()
    centre_vertex = grid.nearest_vertex(perturbation.grasp)
    start = vertices[centre_vertex].copy()
    held = _within(vertices, start, perturbation.radius) | {centre_vertex}
    helper.move_to(start.tolist())
    helper.hold(sorted(held))
    pinned: set[int] = set()
    for uv in perturbation.pin:
        pinned |= _within(vertices, vertices[grid.nearest_vertex(uv)], perturbation.pin_radius)
    pin.move_to((0.0, 0.0, 0.0))
    pin.hold(sorted(pinned - held))
    steps = max(1, round(perturbation.duration / world.dt))
    dx, dy = perturbation.move
    for k in range(1, steps + 1):
        s = k / steps
        blend = s * s * (3.0 - 2.0 * s)
        target = start + np.array(
            [dx * blend, dy * blend, perturbation.lift * math.sin(math.pi * blend)]
        )
        yaw = perturbation.turn * blend
        quaternion = (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))
        world.move_helper_and_step(target.tolist(), quaternion)
    world.move_helper_and_step(target.tolist(), quaternion, steps=round(RELEASE_PAUSE / world.dt))
    helper.release()
    pin.release()


def _within(vertices: np.ndarray, centre: np.ndarray, radius: float) -> set[int]:
    """Indices of the vertices within `radius` (m) of `centre`."""
    return set(np.flatnonzero(np.linalg.norm(vertices - centre, axis=1) <= radius).tolist())
