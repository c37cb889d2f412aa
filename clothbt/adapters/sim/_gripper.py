"""Simulated two-finger gripper: the fingers move for show, grasping is an anchor."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from clothbt.config import GripperConfig

from ._grasp import AnchorHolder, pinched_triangle_vertices, top_layer, vertices_in_box
from ._transforms import rotation_from_quaternion


class SimGripper:
    """Implements `clothbt.adapters.Gripper`.

    When the fingers finish closing (after `close_duration`), every cloth vertex inside
    the grasp region (a box centred on the tool point, in the tool frame) is anchored to
    the tool; with no vertex inside, the mesh triangle whose surface passes between the
    fingers (within half the region's depth) is (coarse meshes); nothing if the fingers
    closed above the cloth. Where a flap lies folded over the cloth, only the top layer
    (the turned-over part) is held (see `top_layer`). `open()` releases at once.
    """

    def __init__(
        self,
        config: GripperConfig,
        holder: AnchorHolder,
        cloth_positions: Callable[[], np.ndarray],
        cloth_triangles: np.ndarray | None = None,
    ):
        self._config = config
        self._triangles = cloth_triangles
        self._holder = holder
        self._cloth_positions = cloth_positions
        self._open_q = np.array(config.open_positions, dtype=float)
        self._closed_q = np.array(config.closed_positions, dtype=float)
        self._closure = 0.0  # 0 open .. 1 closed
        self._target = 0.0
        self._tcp_position: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self._tcp_quaternion: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)

    # -- Gripper ---------------------------------------------------------------------------
    def open(self) -> None:
        self._holder.release()
        self._target = 0.0

    def close(self) -> None:
        self._target = 1.0

    def is_closed(self) -> bool:
        return self._closure >= 1.0

    def is_grasping(self) -> bool:
        return self._holder.holding

    # -- simulation side -------------------------------------------------------------------
    @property
    def held_vertices(self) -> list[int]:
        """Grid indices of the anchored cloth vertices."""
        return list(self._holder.held_vertices)

    def finger_positions(self) -> list[float]:
        return (self._open_q + (self._closed_q - self._open_q) * self._closure).tolist()

    def advance(self, dt: float) -> None:
        if self._closure == self._target:
            return
        step = dt / self._config.close_duration
        was_closed = self.is_closed()
        if self._target > self._closure:
            self._closure = min(1.0, self._closure + step)
        else:
            self._closure = max(0.0, self._closure - step)
        if self.is_closed() and not was_closed:
            self._grasp()

    def follow_tool(self, position, quaternion) -> None:
        """Called by the world whenever the tool point moved (m, quaternion x y z w)."""
        self._tcp_position = position
        self._tcp_quaternion = quaternion
        self._holder.move_to(position, quaternion)

    def _grasp(self) -> None:
        tcp_position = np.asarray(self._tcp_position, dtype=float)
        inside = vertices_in_box(
            self._cloth_positions(),
            tcp_position,
            rotation_from_quaternion(self._tcp_quaternion),
            self._config.grasp_region.size,
        )
        if self._triangles is not None:
            if inside:
                inside = top_layer(inside, self._cloth_positions(), self._triangles)
            else:
                depth = 0.5 * self._config.grasp_region.size[2]
                inside = pinched_triangle_vertices(
                    self._cloth_positions(), self._triangles, tcp_position, depth
                )
        self._holder.hold(inside)
