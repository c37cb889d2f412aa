"""The robot file's `hardware:` section: which adapter classes drive the real robot.

hardware:
  base: my_robot.base:UnitreeBase        # package.module:Class (or a factory function)
  arm: my_robot.arm:GluonArm
  gripper: my_robot.arm:GluonGripper
  features: clothbt.adapters.hardware:OpenCVCameraFeatureSensor
  options:                               # keyword arguments of each constructor
    arm: {host: 192.168.1.20, reply_timeout_s: 0.2}
  watchdog_timeout_s: 0.5
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, ConfigDict, Field

_IMPORT_PATH = re.compile(r"^[A-Za-z_]\w*(\.[A-Za-z_]\w*)*:[A-Za-z_]\w*(\.[A-Za-z_]\w*)*$")


def _import_path(value: str) -> str:
    if not _IMPORT_PATH.match(value):
        hint = " (separate the module from the class with ':')" if ":" not in value else ""
        raise ValueError(f"expected 'package.module:Class', got '{value}'{hint}")
    return value


ImportPath = Annotated[
    str,
    AfterValidator(_import_path),
    Field(description="package.module:Class (or a factory function) implementing the Protocol"),
]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class DeviceOptions(_Strict):
    """Keyword arguments passed to each adapter's constructor, per device."""

    base: dict[str, Any] = Field(default_factory=dict)
    arm: dict[str, Any] = Field(default_factory=dict)
    gripper: dict[str, Any] = Field(default_factory=dict)
    features: dict[str, Any] = Field(default_factory=dict)


class HardwareConfig(_Strict):
    """Adapters for `clothbt run --backend hardware`, named by import path.

    A constructor receives its `options` as keyword arguments, and also, when it has a
    parameter of that name: `config` (the robot file's base/arm/gripper section),
    `robot` (the whole RobotConfig), `scene` (the SceneConfig) and `clock` (the run's).
    """

    base: ImportPath = Field(description="implements clothbt.adapters.MobileBase")
    arm: ImportPath = Field(description="implements clothbt.adapters.Arm")
    gripper: ImportPath = Field(description="implements clothbt.adapters.Gripper")
    features: ImportPath = Field(description="implements clothbt.adapters.FeatureSensor")
    options: DeviceOptions = Field(default_factory=DeviceOptions)
    watchdog_timeout_s: float = Field(
        default=0.5,
        gt=0.0,
        le=60.0,
        description="s without a tree tick before base and arm are stopped",
    )
    command_timeout_s: float | None = Field(
        default=0.5,
        gt=0.0,
        le=60.0,
        description="s a non-zero velocity command may go unrefreshed before base and arm are "
        "stopped; null disables the check",
    )
    watchdog_period_s: float = Field(
        default=0.02,
        gt=0.0,
        le=10.0,
        description="s between watchdog checks on the background thread",
    )
