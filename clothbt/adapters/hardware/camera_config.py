"""Camera file (YAML) of a real overhead camera: where frames come from, intrinsics,
distortion, the camera's pose in the world and the plane the markers lie on.

Example (`cameras/realsense_d435.yaml`)::

    source: 0                  # device index, a video file, or a folder of images
    resolution: [640, 480]     # px, the size the intrinsics were calibrated at
    intrinsics: {fx: 615.3, fy: 615.7, cx: 321.4, cy: 243.9}   # px, OpenCV convention
    distortion: [0.0, 0.0, 0.0, 0.0, 0.0]                      # k1 k2 p1 p2 [k3 ...]
    pose:                      # camera in the world frame (OpenCV axes: x right, y down, z forward)
      position: [0.0, 0.0, 1.48]
      quaternion_xyzw: [1.0, 0.0, 0.0, 0.0]       # or look_at: [x, y, z] with up: [x, y, z]
    table_height: 0.28         # m, world z of the table top
    plane_offset: 0.002        # m above the table top where the markers are (cloth thickness)

Relative paths in `source` are relative to the file.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from clothbt.config import ConfigError, ConfigProblem, read_yaml_file
from clothbt.perception import PerceptionError, PinholeCamera, look_at_rotation

Vec3 = tuple[float, float, float]
Positive = Annotated[float, Field(gt=0.0)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Intrinsics(_Strict):
    fx: Positive
    fy: Positive
    cx: float
    cy: float
    skew: float = 0.0


class CameraPose(_Strict):
    """`position` (m) plus either a unit quaternion (x, y, z, w) rotating camera axes into
    the world, or a `look_at` point with an `up` direction (image top)."""

    position: Vec3
    quaternion_xyzw: tuple[float, float, float, float] | None = None
    look_at: Vec3 | None = None
    up: Vec3 = (0.0, 1.0, 0.0)

    @model_validator(mode="after")
    def _one_orientation(self) -> CameraPose:
        if (self.quaternion_xyzw is None) == (self.look_at is None):
            raise ValueError("give exactly one of quaternion_xyzw and look_at")
        if self.quaternion_xyzw is not None:
            norm = float(np.linalg.norm(self.quaternion_xyzw))
            if abs(norm - 1.0) > 1e-3:
                raise ValueError(f"quaternion_xyzw must have unit norm (got {norm:.4f})")
        return self

    def rotation_world_from_camera(self) -> np.ndarray:
        if self.look_at is not None:
            return look_at_rotation(self.position, self.look_at, self.up)
        quaternion = np.asarray(self.quaternion_xyzw, dtype=float)  # the validator ensures one
        x, y, z, w = quaternion / np.linalg.norm(quaternion)
        return np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ])  # fmt: skip


class HardwareCameraConfig(_Strict):
    source: int | str = Field(description="device index, video file or image folder")
    resolution: tuple[Annotated[int, Field(gt=0)], Annotated[int, Field(gt=0)]]
    intrinsics: Intrinsics
    distortion: list[float] = Field(default_factory=list)
    pose: CameraPose
    table_height: float = Field(description="m, world z of the table top")
    plane_offset: float = Field(default=0.0, ge=0.0, description="m, markers above the table")
    dictionary: str = "DICT_4X4_50"
    marker_size: Positive | None = Field(default=None, description="m, enables a size check")
    rate_hz: Positive = Field(default=30.0, description="frames per s of an image folder")

    @property
    def plane_height(self) -> float:
        """m, world z of the plane the markers are located on."""
        return self.table_height + self.plane_offset

    def pinhole_camera(self) -> PinholeCamera:
        i = self.intrinsics
        k = np.array([[i.fx, i.skew, i.cx], [0.0, i.fy, i.cy], [0.0, 0.0, 1.0]])
        return PinholeCamera(
            self.resolution[0],
            self.resolution[1],
            k,
            self.pose.rotation_world_from_camera(),
            np.asarray(self.pose.position, dtype=float),
            np.asarray(self.distortion, dtype=float),
        )


def load_camera_config(path: str | Path) -> HardwareCameraConfig:
    """Read and validate a camera file; errors (`ConfigError`) name the file and field.

    A relative `source` path is made relative to the file's folder.
    """
    file = Path(path)
    shown = str(file)
    data = read_yaml_file(file, shown)  # bounded: size, depth, aliases; plain YAML only
    if not isinstance(data, dict):
        raise ConfigError(shown, [ConfigProblem("", "expected a mapping of keys")])
    try:
        config = HardwareCameraConfig.model_validate(data)
        camera = config.pinhole_camera()  # distortion length, rotation: checked here
    except ValidationError as exc:
        raise ConfigError(shown, [_problem(e) for e in exc.errors()]) from None
    except PerceptionError as exc:
        field = "distortion" if "distortion" in str(exc) else "pose"
        raise ConfigError(shown, [ConfigProblem(field, str(exc))]) from None
    del camera
    source = config.source
    if isinstance(source, str) and not source.isdigit():
        resolved = Path(source).expanduser()
        if not resolved.is_absolute():
            resolved = (file.resolve().parent / resolved).resolve()
        if not resolved.exists():
            raise ConfigError(
                shown, [ConfigProblem("source", f"no such file or folder: {resolved}")]
            )
        config = config.model_copy(update={"source": str(resolved)})
    elif isinstance(source, str):
        config = config.model_copy(update={"source": int(source)})
    return config


_SECTIONS: dict[str, type[BaseModel]] = {"intrinsics": Intrinsics, "pose": CameraPose}


def _problem(error: Mapping[str, Any]) -> ConfigProblem:
    parts = [p for p in error["loc"] if p not in ("int", "str")]
    field = ""
    for part in parts:
        field += f"[{part}]" if isinstance(part, int) else (f".{part}" if field else str(part))
    message = error["msg"].removeprefix("Value error, ")
    if error["type"] == "extra_forbidden":
        section = _SECTIONS.get(str(parts[0]), HardwareCameraConfig) if len(parts) > 1 else None
        allowed = sorted((section or HardwareCameraConfig).model_fields)
        message = f"unknown key; allowed here: {', '.join(allowed)}"
    return ConfigProblem(field, message)
