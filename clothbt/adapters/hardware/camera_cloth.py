"""The cloth sensor on a real camera: the feature sensor's frames, segmented.

`OpenCVCameraClothSensor` shares the `OpenCVCameraFeatureSensor`'s frames (one camera,
one stream) and runs `clothbt.perception.ClothSegmenter` on each new one, the code the
simulated sensor runs on rendered images. The table top comes from the scene file, the
plane from the camera file (table height plus `plane_offset`, the cloth's thickness).
"""

from __future__ import annotations

import numpy as np

from clothbt.adapters import ClothObservation
from clothbt.config import SceneConfig
from clothbt.perception import ClothSegmenter

from .camera import OpenCVCameraFeatureSensor


def table_corners(scene: SceneConfig) -> np.ndarray:
    """(4, 2) m, world xy of the scene's table top, counter-clockwise."""
    table = scene.table
    hx, hy = table.size[0] / 2.0, table.size[1] / 2.0
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = np.cos(table.yaw), np.sin(table.yaw)
    return local @ np.array([[c, -s], [s, c]]).T + np.asarray(table.position, float)


class OpenCVCameraClothSensor:
    """`ClothSensor` on the frames of `camera` (an OpenCVCameraFeatureSensor) looking at
    `scene`'s table. A frame is segmented once (3-5 ms at 640 x 480); until the camera has
    delivered one, `cloth()` pulls a frame through it and reports no cloth if none came."""

    def __init__(self, camera: OpenCVCameraFeatureSensor, scene: SceneConfig):
        self.camera = camera
        self.segmenter = ClothSegmenter(
            camera.camera, table_corners(scene), camera.config.plane_height
        )
        self._segmented: np.ndarray | None = None  # the frame the observation is of
        self._observation = ClothObservation.nothing(0.0)

    def cloth(self) -> ClothObservation:
        if self.camera.last_image is None:
            self.camera.features()  # the first frame (non-blocking on live devices)
        image, stamp = self.camera.last_image, self.camera.last_stamp
        if image is None or stamp is None or image is self._segmented:
            return self._observation
        region = self.segmenter.segment(image)
        self._segmented = image
        self._observation = ClothObservation(stamp, region.outline_xy, region.area_m2)
        return self._observation


class NoClothSensor:
    """`ClothSensor` of a robot whose feature sensor gives no images: it sees no cloth."""

    def __init__(self, clock) -> None:
        self._clock = clock

    def cloth(self) -> ClothObservation:
        return ClothObservation.nothing(float(self._clock.now()))


def hardware_cloth_sensor(adapters, scene: SceneConfig):
    """The cloth sensor of a hardware run: on the feature sensor's camera when it is an
    `OpenCVCameraFeatureSensor`, else one that sees nothing (its nodes then find no cloth)."""
    camera = adapters.devices.get("features", adapters.features)
    if isinstance(camera, OpenCVCameraFeatureSensor):
        return OpenCVCameraClothSensor(camera, scene)
    return NoClothSensor(adapters.clock)
