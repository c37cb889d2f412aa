"""ArUco feature sensor on a real camera: any source `cv2.VideoCapture` opens (a webcam,
a RealSense colour stream, a video file) or a folder of images.

Live devices are read by a background thread that keeps only the newest frame, so
`features()` never waits for the camera; files and folders are replayed one frame per
`features()` call, stamped with their time in the recording.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Mapping
from pathlib import Path

import cv2
import numpy as np

from clothbt.adapters import FeatureFrame
from clothbt.config import SceneConfig
from clothbt.perception import ArucoMarkerDetector, MarkerFeatureEstimator

from ._errors import HardwareError
from .camera_config import HardwareCameraConfig, load_camera_config

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")


class CameraError(HardwareError):
    """A camera could not be opened or stopped delivering frames."""


class _ImageFolderFrames:
    def __init__(self, folder: Path, rate_hz: float):
        self._files = sorted(f for f in folder.iterdir() if f.suffix.lower() in IMAGE_SUFFIXES)
        if not self._files:
            raise CameraError(f"image folder {folder} holds no {'/'.join(IMAGE_SUFFIXES)} files")
        self._period = 1.0 / rate_hz
        self._next = 0

    def read(self) -> tuple[np.ndarray, float] | None:
        if self._next >= len(self._files):
            return None
        index, self._next = self._next, self._next + 1
        image = cv2.imread(str(self._files[index]), cv2.IMREAD_COLOR)
        if image is None:
            raise CameraError(f"cannot read image {self._files[index]}")
        return image, index * self._period

    def close(self) -> None:
        pass


class _VideoFileFrames:
    def __init__(self, capture: cv2.VideoCapture):
        self._capture = capture

    def read(self) -> tuple[np.ndarray, float] | None:
        ok, image = self._capture.read()
        if not ok:
            return None
        return image, self._capture.get(cv2.CAP_PROP_POS_MSEC) / 1000.0

    def close(self) -> None:
        self._capture.release()


class _DeviceFrames:
    """Grabs continuously in a thread; `read()` returns the newest frame once."""

    def __init__(self, capture: cv2.VideoCapture, name: str):
        self._capture = capture
        self._name = name
        self._lock = threading.Lock()
        self._latest: tuple[np.ndarray, float] | None = None
        self._fresh = False
        self._failed = False
        self._running = True
        self._thread = threading.Thread(target=self._grab, name=f"camera-{name}", daemon=True)
        self._thread.start()

    def _grab(self) -> None:
        while self._running:
            ok, image = self._capture.read()
            stamp = time.monotonic()
            with self._lock:
                if not ok:
                    self._failed = True
                    return
                self._latest, self._fresh = (image, stamp), True

    def read(self) -> tuple[np.ndarray, float] | None:
        with self._lock:
            if self._failed and not self._fresh:
                raise CameraError(f"camera {self._name} stopped delivering frames")
            if not self._fresh:
                return None
            self._fresh = False
            return self._latest

    def close(self) -> None:
        self._running = False
        self._thread.join(timeout=2.0)
        self._capture.release()


class OpenCVCameraFeatureSensor:
    """`FeatureSensor` on frames of a real camera described by a camera file.

    `marker_of_feature` maps each feature id to its ArUco id (the scene's features).
    Until the first frame arrives every feature is reported not visible. When a
    recording ends, the last frame stays the answer and `exhausted` becomes True.
    """

    def __init__(self, config: HardwareCameraConfig, marker_of_feature: Mapping[int, int]):
        self.config = config
        self.camera = config.pinhole_camera()
        self.estimator = MarkerFeatureEstimator(
            self.camera,
            marker_of_feature,
            config.plane_height,
            detector=ArucoMarkerDetector(config.dictionary),
            marker_size_m=config.marker_size,
        )
        self._frames = _open(config)
        n = len(self.estimator.feature_ids)
        self._frame = FeatureFrame(
            self.estimator.feature_ids.copy(), np.full((n, 3), np.nan), np.zeros(n, bool), 0.0
        )
        self.exhausted = False
        self.last_image: np.ndarray | None = None
        self.last_stamp: float | None = None  # s, the last image's time

    @classmethod
    def from_files(cls, camera_file: str | Path, scene: SceneConfig) -> OpenCVCameraFeatureSensor:
        """The sensor of `camera_file` reporting `scene`'s features."""
        return cls(load_camera_config(camera_file), {f.id: f.marker for f in scene.features})

    def features(self) -> FeatureFrame:
        frame = self._frames.read()
        if frame is None:
            self.exhausted = not isinstance(self._frames, _DeviceFrames)
            return self._frame
        image, stamp = frame
        height, width = image.shape[:2]
        if (width, height) != (self.camera.width, self.camera.height):
            raise CameraError(
                f"camera {self.config.source} delivers {width}x{height} frames but the "
                f"intrinsics are for {self.camera.width}x{self.camera.height}: set the "
                f"camera's resolution or recalibrate"
            )
        self.last_image, self.last_stamp = image, float(stamp)
        estimate = self.estimator.estimate(image, stamp)
        self._frame = FeatureFrame(estimate.ids, estimate.xyz, estimate.visible, estimate.timestamp)
        return self._frame

    def close(self) -> None:
        self._frames.close()

    def __enter__(self) -> OpenCVCameraFeatureSensor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _open(config: HardwareCameraConfig) -> _ImageFolderFrames | _VideoFileFrames | _DeviceFrames:
    source = config.source
    if isinstance(source, str) and Path(source).is_dir():
        return _ImageFolderFrames(Path(source), config.rate_hz)
    capture = cv2.VideoCapture(source)
    if not capture.isOpened():
        raise CameraError(f"OpenCV cannot open camera source {source!r}")
    if isinstance(source, int):
        capture.set(cv2.CAP_PROP_FRAME_WIDTH, config.resolution[0])
        capture.set(cv2.CAP_PROP_FRAME_HEIGHT, config.resolution[1])
        return _DeviceFrames(capture, str(source))
    return _VideoFileFrames(capture)
