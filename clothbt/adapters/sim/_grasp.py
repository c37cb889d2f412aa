"""Fixed-point contact: cloth vertices anchored to a hidden kinematic body.

Both the robot's gripper and the scene's hidden helper gripper hold cloth this way: a
massless, collision-free body follows the tool point and every grasped vertex is
anchored to it (`createSoftBodyAnchor`), keeping its offset in the tool frame.
"""

from __future__ import annotations

import numpy as np
import pybullet as p

from ._cloth import SimCloth


class AnchorHolder:
    def __init__(self, client: int, cloth: SimCloth):
        self._client = client
        self._cloth = cloth
        self.body_id = p.createMultiBody(
            baseMass=0.0, baseCollisionShapeIndex=-1, physicsClientId=client
        )
        self._anchors: list[int] = []
        self.held_vertices: list[int] = []

    def move_to(self, position, quaternion=(0.0, 0.0, 0.0, 1.0)) -> None:
        p.resetBasePositionAndOrientation(
            self.body_id, position, quaternion, physicsClientId=self._client
        )

    def hold(self, grid_vertices: list[int]) -> None:
        """Anchor these vertices where they are now, relative to the holder's pose."""
        for vertex in grid_vertices:
            anchor = p.createSoftBodyAnchor(
                self._cloth.body_id,
                self._cloth.pybullet_index(int(vertex)),
                self.body_id,
                -1,
                physicsClientId=self._client,
            )
            self._anchors.append(anchor)
            self.held_vertices.append(int(vertex))

    def release(self) -> None:
        for anchor in self._anchors:
            p.removeConstraint(anchor, physicsClientId=self._client)
        self._anchors.clear()
        self.held_vertices.clear()

    @property
    def holding(self) -> bool:
        return bool(self._anchors)


def vertices_in_box(
    vertices_in_world: np.ndarray,
    box_centre_in_world: np.ndarray,
    box_rotation_in_world: np.ndarray,
    box_size: tuple[float, float, float],
) -> list[int]:
    """Indices of the vertices inside an oriented box (size = edge lengths, m)."""
    local = (vertices_in_world - box_centre_in_world) @ box_rotation_in_world
    inside = np.all(np.abs(local) <= np.asarray(box_size) / 2.0, axis=1)
    return np.flatnonzero(inside).tolist()


def pinched_triangle_vertices(
    vertices_in_world: np.ndarray,
    triangles: np.ndarray,
    tool_position_in_world: np.ndarray,
    depth: float,
) -> list[int]:
    """Vertices of the cloth triangle the fingers pinch, when no vertex lies between them.

    A mesh vertex every few centimetres is a modelling choice, not the fabric: fingers
    closing on the cloth surface between vertices still hold it. The triangle under the
    tool point (in xy) whose surface is within `depth` (m) of the tool point vertically is
    the one pinched (the nearest; where a part lies turned over on the cloth, a turned-over
    triangle: that layer is on top, see `top_layer`); none when the fingers close above or
    beside the cloth.
    """
    a, b, c = (vertices_in_world[triangles[:, k]] for k in range(3))
    p = np.asarray(tool_position_in_world, dtype=float)
    v0, v1, v2 = b[:, :2] - a[:, :2], c[:, :2] - a[:, :2], p[:2] - a[:, :2]
    det = v0[:, 0] * v1[:, 1] - v0[:, 1] * v1[:, 0]
    valid = np.abs(det) > 1e-12
    det = np.where(valid, det, 1.0)
    w1 = (v2[:, 0] * v1[:, 1] - v2[:, 1] * v1[:, 0]) / det
    w2 = (v0[:, 0] * v2[:, 1] - v0[:, 1] * v2[:, 0]) / det
    w0 = 1.0 - w1 - w2
    inside = valid & (w0 >= 0.0) & (w1 >= 0.0) & (w2 >= 0.0)
    if not np.any(inside):
        return []
    surface_z = w0 * a[:, 2] + w1 * b[:, 2] + w2 * c[:, 2]
    gap = np.where(inside, np.abs(surface_z - p[2]), np.inf)
    best = int(np.argmin(gap))
    if gap[best] > depth:
        return []
    # layers of a fold lie at one height (no self-collision): the turned-over one is on top
    facing_down = inside & (det < 0.0) & (gap <= depth)
    if facing_down.any() and not facing_down[best]:
        best = int(np.argmin(np.where(facing_down, gap, np.inf)))
    return [int(v) for v in triangles[best]]


def turned_over_vertices(vertices_in_world: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(n,) bool: vertices whose triangles mostly face down (the grid's triangles are
    counter-clockwise seen from +z when the cloth lies spread), i.e. cloth turned over."""
    a, b, c = (vertices_in_world[triangles[:, k], :2] for k in range(3))
    ab, ac = b - a, c - a
    facing_down = (ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0]) < 0.0
    votes = np.zeros(len(vertices_in_world))
    counts = np.zeros(len(vertices_in_world))
    for k in range(3):
        np.add.at(votes, triangles[:, k], facing_down)
        np.add.at(counts, triangles[:, k], 1.0)
    return votes > 0.5 * np.maximum(counts, 1.0)


def top_layer(
    candidates: list[int], vertices_in_world: np.ndarray, triangles: np.ndarray
) -> list[int]:
    """The vertices of `candidates` in the top layer where the fingers close on a fold.

    The simulated cloth has no self-collision, so a flap folded over the cloth lies at the
    height of the layer under it; the part turned over is the one on top (the renderer
    draws it there too). Fingers closing from above on both layers hold the top one: the
    turned-over vertices when the candidates mix both, else all of them.
    """
    if not candidates:
        return candidates
    turned = turned_over_vertices(vertices_in_world, triangles)[candidates]
    if turned.any() and not turned.all():
        return [v for v, t in zip(candidates, turned, strict=True) if t]
    return candidates
