"""Robot and scene files: pydantic models, loading with errors that name file and field."""

from __future__ import annotations

from ._errors import ConfigError, ConfigProblem
from ._hardware import DeviceOptions, HardwareConfig
from ._load import load_robot, load_scene, robot_json_schema, scene_json_schema
from ._robot import (
    ArmConfig,
    BaseConfig,
    GraspRegion,
    GripperConfig,
    PlanarLimits,
    RobotConfig,
)
from ._scene import (
    FOLD_MAX_BENDING_STIFFNESS,
    CameraConfig,
    ClothConfig,
    ClothPhysics,
    FeatureConfig,
    Perturbation,
    SceneConfig,
    SimulationConfig,
    TableConfig,
)
from ._types import PlanarPose, Pose3D, resolve_path
from ._yaml import read_yaml_file

__all__ = [
    "FOLD_MAX_BENDING_STIFFNESS",
    "ArmConfig",
    "BaseConfig",
    "CameraConfig",
    "ClothConfig",
    "ClothPhysics",
    "ConfigError",
    "ConfigProblem",
    "DeviceOptions",
    "FeatureConfig",
    "GraspRegion",
    "GripperConfig",
    "HardwareConfig",
    "Perturbation",
    "PlanarLimits",
    "PlanarPose",
    "Pose3D",
    "RobotConfig",
    "SceneConfig",
    "SimulationConfig",
    "TableConfig",
    "load_robot",
    "load_scene",
    "read_yaml_file",
    "resolve_path",
    "robot_json_schema",
    "scene_json_schema",
]
