"""Robot file model (`robots/*.yaml`): a mobile base, an arm mounted on it, a gripper."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from ._hardware import HardwareConfig
from ._types import (
    MAX_ANGLE_RAD,
    Duration,
    ExistingFile,
    Name,
    Pose3D,
    PositiveVec2,
    SourcedModel,
    StrictModel,
)

# rad (revolute) or m (prismatic fingers): a joint value
JointValue = Annotated[float, Field(ge=-MAX_ANGLE_RAD, le=MAX_ANGLE_RAD)]
Speed = Annotated[float, Field(gt=0.0, le=50.0)]  # m/s, m/s^2, rad/s or rad/s^2
Height = Annotated[float, Field(ge=0.0, le=5.0)]  # m above the ground
MAX_JOINTS = 64


class PlanarLimits(StrictModel):
    """Limits of a planar base motion, in the base frame: forward x, lateral y, yaw rate."""

    linear: Speed = Field(description="forward, m/s (or m/s^2)")
    lateral: float = Field(
        ge=0.0, le=50.0, description="sideways, m/s (or m/s^2); 0 = non-holonomic"
    )
    angular: Speed = Field(description="yaw, rad/s (or rad/s^2)")


class BaseConfig(StrictModel):
    """The mobile platform. Its origin is the URDF root link; x forward, z up."""

    type: Literal["legged", "wheeled"]
    urdf: ExistingFile
    root_link: Name = Field(description="name of the URDF root link (the floating base)")
    standing_height: Height = Field(description="m, root link origin above ground")
    max_velocity: PlanarLimits
    max_acceleration: PlanarLimits
    footprint: PositiveVec2 = Field(
        description="m, length (x) and width (y) of the rectangle around the base origin "
        "that must keep `safe_distance` from the table"
    )
    standing_joints: dict[Name, JointValue] = Field(
        default_factory=dict, max_length=MAX_JOINTS,
        description="rad, joint angles held while standing (legged)",
    )  # fmt: skip
    lying_height: float | None = Field(
        default=None, gt=0.0, le=5.0, description="m, root link height when lying down (legged)"
    )
    lying_joints: dict[Name, JointValue] = Field(
        default_factory=dict, max_length=MAX_JOINTS,
        description="rad, joint angles when lying down (legged)",
    )  # fmt: skip
    stand_up_duration: Duration = Field(default=1.5, description="s, lying to standing")

    @model_validator(mode="after")
    def _legged_needs_postures(self) -> BaseConfig:
        if self.type == "legged":
            if not self.standing_joints:
                raise ValueError("a legged base needs 'standing_joints'")
            if self.lying_height is None or not self.lying_joints:
                raise ValueError("a legged base needs 'lying_height' and 'lying_joints'")
        return self


class ArmConfig(StrictModel):
    """The manipulator, rigidly mounted on a link of the base."""

    urdf: ExistingFile
    root_link: Name = Field(description="name of the arm URDF's root link, placed at mount_pose")
    mount_link: Name = Field(description="base link the arm is bolted to")
    mount_pose: Pose3D = Field(description="pose of the arm root in the mount link frame")
    joints: list[Name] = Field(
        min_length=1, max_length=MAX_JOINTS, description="controlled joints, in command order"
    )
    home: list[JointValue] = Field(max_length=MAX_JOINTS, description="rad, one per joint")
    max_joint_velocity: list[Speed] = Field(
        max_length=MAX_JOINTS, description="rad/s, one per joint"
    )
    start: list[JointValue] | None = Field(
        default=None, description="rad, angles when the robot is switched on; default: home"
    )
    survey: list[JointValue] | None = Field(
        default=None,
        description="rad, angles that keep the arm out of the overhead camera's view while the "
        "robot looks at the cloth; default: home",
    )
    tcp_frame: Name = Field(description="URDF link whose frame (plus tcp_offset) is the tool point")
    tcp_offset: Pose3D = Field(default_factory=Pose3D, description="tool point in tcp_frame")

    @model_validator(mode="after")
    def _one_value_per_joint(self) -> ArmConfig:
        n = len(self.joints)
        if len(set(self.joints)) != n:
            raise ValueError("joint names must be unique")
        for field in ("home", "max_joint_velocity", "start", "survey"):
            if getattr(self, field) is not None and len(getattr(self, field)) != n:
                got = len(getattr(self, field))
                raise ValueError(f"'{field}' needs one value per joint ({n}), got {got}")
        return self

    def survey_angles(self) -> list[float]:
        """rad, joint angles for looking at the cloth with the arm out of the way."""
        return list(self.survey) if self.survey is not None else list(self.home)

    def start_angles(self) -> list[float]:
        """rad, joint angles at power-on."""
        return list(self.start) if self.start is not None else list(self.home)


GraspSide = Annotated[float, Field(gt=0.0, le=1.0)]  # m


class GraspRegion(StrictModel):
    """Box in the tool frame (centred on the tool point) whose cloth vertices a closing
    gripper holds (the paper's fixed-point contact)."""

    size: tuple[GraspSide, GraspSide, GraspSide] = Field(
        description="m, box edge lengths along the tool frame x, y (finger closing axis), z"
    )


class GripperConfig(StrictModel):
    """A parallel gripper. In simulation the fingers move for show; grasping is an anchor."""

    type: Literal["two_finger"] = "two_finger"
    finger_joints: list[Name] = Field(
        default_factory=list, max_length=MAX_JOINTS, description="URDF joints moved"
    )
    open_positions: list[JointValue] = Field(
        default_factory=list, max_length=MAX_JOINTS, description="finger joint values"
    )
    closed_positions: list[JointValue] = Field(
        default_factory=list, max_length=MAX_JOINTS, description="finger joint values"
    )
    opening: float = Field(gt=0.0, le=1.0, description="m, distance between fingertips when open")
    close_duration: Duration = Field(default=0.5, description="s to close or open")
    grasp_region: GraspRegion

    @model_validator(mode="after")
    def _one_value_per_finger(self) -> GripperConfig:
        n = len(self.finger_joints)
        for field in ("open_positions", "closed_positions"):
            if len(getattr(self, field)) != n:
                got = len(getattr(self, field))
                raise ValueError(f"'{field}' needs one value per finger joint ({n}), got {got}")
        return self


class RobotConfig(SourcedModel):
    """A robot file. Paths are resolved (absolute) after loading."""

    name: Name
    description: str = Field(default="", max_length=10_000)
    base: BaseConfig
    arm: ArmConfig
    gripper: GripperConfig
    hardware: HardwareConfig | None = Field(
        default=None, description="adapters for --backend hardware (docs/hardware-adapters.md)"
    )
