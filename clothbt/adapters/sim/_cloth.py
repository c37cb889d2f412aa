"""The cloth soft body: loading from the scene, vertex read-out, numerical health."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pybullet as p

from clothbt.config import SceneConfig

from ._cloth_mesh import ClothGrid
from ._errors import SimulationError
from ._transforms import yaw_quaternion


class SimCloth:
    """A mass-spring cloth lying spread at `scene.cloth.pose` on the table top.

    `positions()` returns vertices in `grid` order (index ``j * nx + i``), whatever order
    PyBullet keeps internally.
    """

    def __init__(self, client: int, scene: SceneConfig, cache_dir: Path | None = None):
        cloth = scene.cloth
        self._client = client
        self.grid = ClothGrid(*cloth.resolution, *cloth.size, cloth.triangulation)
        self._limits = scene.simulation
        obj_path = self.grid.write_obj(cache_dir)
        height = scene.table.height + cloth.physics.collision_margin
        self.body_id = p.loadSoftBody(
            str(obj_path),
            basePosition=[cloth.pose.position[0], cloth.pose.position[1], height],
            baseOrientation=yaw_quaternion(cloth.pose.yaw),
            mass=cloth.mass,
            useMassSpring=1,
            useBendingSprings=int(cloth.physics.use_bending_springs),
            springElasticStiffness=cloth.physics.elastic_stiffness,
            springDampingStiffness=cloth.physics.damping_stiffness,
            springBendingStiffness=cloth.physics.bending_stiffness,
            frictionCoeff=cloth.friction,
            collisionMargin=cloth.physics.collision_margin,
            useFaceContact=1,
            useSelfCollision=0,
            physicsClientId=client,
        )
        # a sleeping soft body lets an anchor move only its own vertex
        p.changeDynamics(
            self.body_id,
            -1,
            activationState=p.ACTIVATION_STATE_DISABLE_SLEEPING,
            physicsClientId=client,
        )
        self._order = self._match_vertex_order(scene)
        self._previous: np.ndarray | None = None

    def _raw_positions(self) -> np.ndarray:
        _, vertices = p.getMeshData(
            self.body_id, -1, flags=p.MESH_DATA_SIMULATION_MESH, physicsClientId=self._client
        )
        return np.asarray(vertices, dtype=float)

    def _match_vertex_order(self, scene: SceneConfig) -> np.ndarray | None:
        """Map grid index -> PyBullet index (None when they are the same)."""
        raw = self._raw_positions()
        if len(raw) != self.grid.vertex_count:
            raise SimulationError(
                f"cloth mesh has {len(raw)} simulated vertices, expected "
                f"{self.grid.vertex_count} for resolution {scene.cloth.resolution}"
            )
        expected = self.expected_spread_positions(scene)
        if np.allclose(raw, expected, atol=1e-4):
            return None
        distances = np.linalg.norm(expected[:, None, :] - raw[None, :, :], axis=2)
        order = np.argmin(distances, axis=1)
        if len(set(order.tolist())) != len(order):
            raise SimulationError("could not match PyBullet's cloth vertices to the grid")
        return order

    def expected_spread_positions(self, scene: SceneConfig) -> np.ndarray:
        """(n, 3) m in world: the cloth lying flat at its pose (as loaded)."""
        pose = scene.cloth.pose
        c, s = np.cos(pose.yaw), np.sin(pose.yaw)
        local = self.grid.rest_positions_in_cloth
        world = np.empty_like(local)
        world[:, 0] = pose.position[0] + c * local[:, 0] - s * local[:, 1]
        world[:, 1] = pose.position[1] + s * local[:, 0] + c * local[:, 1]
        world[:, 2] = scene.table.height + scene.cloth.physics.collision_margin
        return world

    def positions(self) -> np.ndarray:
        """(n, 3) m, vertex positions in the world, grid order."""
        raw = self._raw_positions()
        return raw if self._order is None else raw[self._order]

    def pybullet_index(self, grid_index: int) -> int:
        """The PyBullet node index of a grid vertex (for anchors)."""
        return grid_index if self._order is None else int(self._order[grid_index])

    def check_health(self, x: np.ndarray, elapsed: float, when: Callable[[], str]) -> None:
        """Raise SimulationError on NaN, too fast or overstretched vertices.

        x: (n, 3) positions now (grid order); elapsed: s since the previous check (for
        the speed); when(): names the moment in messages, e.g. ``t=1.250 s``.
        """
        if not np.isfinite(x).all():
            bad = int(np.flatnonzero(~np.isfinite(x).all(axis=1))[0])
            raise SimulationError(
                f"{when()}: cloth vertex {bad} became NaN/inf: the cloth exploded "
                f"(lower cloth.physics.elastic_stiffness or simulation.timestep)"
            )
        if self._previous is not None:
            speed = np.linalg.norm(x - self._previous, axis=1) / elapsed
            worst = int(np.argmax(speed))
            if speed[worst] > self._limits.max_vertex_speed:
                raise SimulationError(
                    f"{when()}: cloth vertex {worst} moved at {speed[worst]:.2f} m/s "
                    f"(limit simulation.max_vertex_speed = {self._limits.max_vertex_speed}): "
                    f"the cloth is unstable; lower cloth.physics.elastic_stiffness, the "
                    f"simulation.timestep or the commanded speeds"
                )
        edges = self.grid.edges
        lengths = np.linalg.norm(x[edges[:, 0]] - x[edges[:, 1]], axis=1)
        stretch = lengths / self.grid.edge_rest_lengths
        worst = int(np.argmax(stretch))
        if stretch[worst] > self._limits.max_edge_stretch:
            a, b = edges[worst]
            raise SimulationError(
                f"{when()}: cloth edge {a}-{b} stretched to {stretch[worst]:.2f} x its "
                f"rest length (limit simulation.max_edge_stretch = "
                f"{self._limits.max_edge_stretch}): the cloth is torn apart, e.g. held by "
                f"the gripper and pulled too far"
            )
        self._previous = x

    def apply_texture(self, path: str | Path) -> None:
        try:
            texture = p.loadTexture(str(path), physicsClientId=self._client)
        except p.error:
            texture = -1
        if texture < 0:
            raise SimulationError(f"PyBullet could not load the cloth texture {path}")
        p.changeVisualShape(
            self.body_id, -1, textureUniqueId=texture, flags=0, physicsClientId=self._client
        )
