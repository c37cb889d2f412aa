"""Real devices: adapters named in the robot file, their checks and the safety watchdog;
the OpenCV camera + ArUco feature sensor and its camera file."""

from __future__ import annotations

from clothbt.config import DeviceOptions, HardwareConfig

from ._errors import (
    DeviceTimeoutError,
    HardwareConfigError,
    HardwareError,
    WatchdogTrippedError,
)
from ._loader import HardwareAdapters, build_hardware_adapters, import_object
from ._protocol_check import protocol_problems
from ._watchdog import SafetyWatchdog
from .camera import CameraError, OpenCVCameraFeatureSensor
from .camera_cloth import NoClothSensor, OpenCVCameraClothSensor, hardware_cloth_sensor
from .camera_config import CameraPose, HardwareCameraConfig, Intrinsics, load_camera_config

__all__ = [
    "CameraError",
    "CameraPose",
    "DeviceOptions",
    "DeviceTimeoutError",
    "HardwareAdapters",
    "HardwareCameraConfig",
    "HardwareConfig",
    "HardwareConfigError",
    "HardwareError",
    "Intrinsics",
    "NoClothSensor",
    "OpenCVCameraClothSensor",
    "OpenCVCameraFeatureSensor",
    "SafetyWatchdog",
    "WatchdogTrippedError",
    "build_hardware_adapters",
    "hardware_cloth_sensor",
    "import_object",
    "load_camera_config",
    "protocol_problems",
]
