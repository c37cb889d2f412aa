"""The cloth's back side in the camera's images: plain cloth where the cloth is turned over.

TinyRenderer draws only the faces that look at the camera, so a part of the cloth turned
over (a folded corner) would vanish from the image and the cloth or table under it would
show through. Its markers are printed on one side only, so a folded-over marker must not
be seen at all, mirrored or not. The back side is drawn as plain cloth: the same mesh with
every triangle's winding reversed, in a render-only PyBullet client of its own (a second
soft body in the physics client would change the cloth's dynamics), laid onto the cloth's
vertices before each image and lifted by `BACK_SIDE_LIFT` (the simulated cloth has no
self-collision, so a folded flap lies at the height of the layer under it and must be
drawn above it). The two images are merged by depth: nearer wins.
"""

from __future__ import annotations

import contextlib
import tempfile
from pathlib import Path

import cv2
import numpy as np
import pybullet as p

from ._cloth_mesh import ClothGrid
from ._errors import SimulationError

BACK_SIDE_LIFT = 0.003  # m: a turned-over flap is drawn this far above the layer under it
PLAIN_CLOTH_RGB = (190, 205, 225)  # the marker texture's cloth colour
# TinyRenderer lights the reversed mesh from behind (its normals follow the front mesh's
# winding), so the back side is drawn unlit, in the colour the lit front shows from above:
# measured 0.94 of the texture's (the same for the three channels)
FRONT_SHADING = 0.94
_STEP = 1e-6  # s: the one physics step that hands the mesh to the renderer barely moves it


class ClothBackSide:
    """Draws the back side of a cloth of `grid` into images rendered with the same view
    and projection. `positions` given to `render` are (n, 3) m in the world, grid order."""

    def __init__(self, grid: ClothGrid, colour_rgb=PLAIN_CLOTH_RGB, cache_dir: Path | None = None):
        self.grid = grid
        self.client = p.connect(p.DIRECT)
        if self.client < 0:
            raise SimulationError("could not open PyBullet's render-only client")
        c = self.client
        p.resetSimulation(p.RESET_USE_DEFORMABLE_WORLD, physicsClientId=c)
        p.setGravity(0.0, 0.0, 0.0, physicsClientId=c)
        p.setTimeStep(_STEP, physicsClientId=c)
        self.body_id = p.loadSoftBody(
            str(grid.write_obj(cache_dir, back_side=True)),
            mass=1.0, useMassSpring=1, useBendingSprings=0, springElasticStiffness=1e-3,
            collisionMargin=1e-4, physicsClientId=c,
        )  # fmt: skip
        _, raw = p.getMeshData(self.body_id, -1, flags=p.MESH_DATA_SIMULATION_MESH,
                               physicsClientId=c)  # fmt: skip
        raw = np.asarray(raw, dtype=float)
        rest = grid.rest_positions_in_cloth
        distances = np.linalg.norm(rest[:, None, :] - raw[None, :, :], axis=2)
        self._order = np.argmin(distances, axis=1)  # grid index -> PyBullet node index
        self.set_colour(colour_rgb)
        self._drawn: np.ndarray | None = None

    def set_colour(self, rgb) -> None:
        """The cloth's plain colour (RGB, 0-255), as the front shows it."""
        lit = np.clip(np.asarray(rgb, float) * FRONT_SHADING, 0, 255).astype(np.uint8)
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "back.png"
            cv2.imwrite(str(path), np.full((4, 4, 3), lit[::-1], dtype=np.uint8))
            texture = p.loadTexture(str(path), physicsClientId=self.client)
        p.changeVisualShape(self.body_id, -1, textureUniqueId=texture, flags=0,
                            physicsClientId=self.client)  # fmt: skip

    def faces_away(self, positions: np.ndarray, camera_position: np.ndarray) -> bool:
        """True when some triangle of the cloth shows its back to the camera."""
        t = self.grid.triangles
        a, b, c = positions[t[:, 0]], positions[t[:, 1]], positions[t[:, 2]]
        normals = np.cross(b - a, c - a)
        return bool(np.any(np.einsum("ij,ij->i", normals, camera_position - a) < 0.0))

    def render(
        self, positions: np.ndarray, width: int, height: int, view, projection
    ) -> tuple[np.ndarray, np.ndarray]:
        """(bgr (h, w, 3) uint8, depth buffer (h, w)) of the back side alone."""
        if self._drawn is None or not np.array_equal(self._drawn, positions):
            raw = np.empty_like(positions)
            raw[self._order] = positions + np.array([0.0, 0.0, BACK_SIDE_LIFT])
            p.resetMeshData(self.body_id, vertices=raw.tolist(), physicsClientId=self.client)
            p.stepSimulation(physicsClientId=self.client)
            self._drawn = positions.copy()
        _, _, rgba, depth, _ = p.getCameraImage(
            width, height, view, projection, shadow=0, renderer=p.ER_TINY_RENDERER,
            lightAmbientCoeff=1.0, lightDiffuseCoeff=0.0, lightSpecularCoeff=0.0,
            flags=p.ER_NO_SEGMENTATION_MASK, physicsClientId=self.client,
        )  # fmt: skip
        pixels = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)
        return pixels[:, :, 2::-1], np.asarray(depth, dtype=np.float32).reshape(height, width)

    def close(self) -> None:
        if self.client >= 0 and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = -1

    def __del__(self) -> None:
        with contextlib.suppress(Exception):
            self.close()
