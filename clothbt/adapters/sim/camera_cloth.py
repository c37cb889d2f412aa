"""The simulated cloth sensor: the overhead camera's image of the table, segmented.

`SimCameraClothSensor.from_world(world)` renders, with TinyRenderer, the window of the
scene camera's image that the table top covers (the cloth can be seen nowhere else; robot
links outside the window are skipped) and hands it to `clothbt.perception.ClothSegmenter`,
the same code the hardware sensor runs on real frames. Rendering is the cost (the marker
windows of the feature sensor are far smaller), so the cloth is perceived at its own rate,
`rate_hz` (2 Hz by default), and only when asked: `cloth()` renders a new image when the
last is older than one period and otherwise returns the last observation. `scale` renders
and segments a smaller image (0.5: half the width and height, about a quarter the cost); by
default images are at most `MAX_WIDTH` pixels wide (the outline stays within 2 cm: a
pixel of a 640-pixel image of a 2.6 m table is 4.5 mm).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from clothbt.adapters import Clock, ClothObservation
from clothbt.config import SceneConfig
from clothbt.perception import ClothSegmenter, PinholeCamera

from ._geometry2d import rectangle_corners
from .camera import TinyRendererCamera
from .camera_back_side import ClothBackSide
from .camera_windows import PixelWindow

if TYPE_CHECKING:
    from ._world import SimWorld

DEFAULT_RATE_HZ = 2.0
MAX_WIDTH = 640  # px, the default image width (the feature camera's may be larger)


def scene_camera(scene: SceneConfig, scale: float = 1.0) -> PinholeCamera:
    """The scene's camera, its image `scale` times as wide and high."""
    block = scene.camera
    width, height = (max(8, round(v * scale)) for v in block.resolution)
    return PinholeCamera.from_fov(width, height, block.fov_deg, block.position,
                                  block.look_at, block.up)  # fmt: skip


class SimCameraClothSensor:
    """`ClothSensor` on rendered images of the table. `last_image` is the last image."""

    def __init__(
        self, renderer: TinyRendererCamera, segmenter: ClothSegmenter, clock: Clock,
        rate_hz: float = DEFAULT_RATE_HZ,
    ):  # fmt: skip
        if rate_hz <= 0:
            raise ValueError(f"rate_hz must be > 0 (got {rate_hz})")
        self.renderer = renderer
        self.segmenter = segmenter
        self._clock = clock
        self._period = 1.0 / rate_hz
        col0, row0, col1, row1 = segmenter.roi
        self.window = PixelWindow(col0, row0, col1, row1)
        self._observation: ClothObservation | None = None
        self.last_image: np.ndarray | None = None

    @classmethod
    def from_world(
        cls, world: SimWorld, scene: SceneConfig | None = None, *,
        rate_hz: float = DEFAULT_RATE_HZ, scale: float | None = None,
        pixel_noise_std: float = 0.0, seed: int | None = None,
    ) -> SimCameraClothSensor:  # fmt: skip
        """The cloth sensor of `scene` (default: the world's) on `world`'s camera."""
        scene = world.scene_config if scene is None else scene
        if scale is None:
            scale = min(1.0, MAX_WIDTH / scene.camera.resolution[0])
        camera = scene_camera(scene, scale)
        renderer = TinyRendererCamera(
            world.client, camera, pixel_noise_std=pixel_noise_std,
            seed=world.seed if seed is None else seed, never_cull=(world.cloth_id,),
            back_side=ClothBackSide(world.cloth_grid), cloth_positions=world.cloth_vertices,
        )  # fmt: skip
        table = scene.table
        corners = rectangle_corners(table.position, table.size, table.yaw)
        plane = scene.table.height + scene.cloth.physics.collision_margin
        return cls(renderer, ClothSegmenter(renderer.image_camera, corners, plane), world.clock,
                   rate_hz)  # fmt: skip

    def close(self) -> None:
        self.renderer.close()

    def capture(self) -> np.ndarray:
        """Render the table's window now (the rest of the image is background grey)."""
        return self.renderer.render_windows([self.window])

    def cloth(self) -> ClothObservation:
        now = self._clock.now()
        last = self._observation
        if last is None or now >= last.timestamp + self._period - 1e-9:
            self.last_image = self.capture()
            region = self.segmenter.segment(self.last_image)
            self._observation = ClothObservation(now, region.outline_xy, region.area_m2)
        assert self._observation is not None
        return self._observation
