"""Exception hierarchy of the control layer: one root, `ControlError`."""

from __future__ import annotations

from ..errors import ClothbtError


class ControlError(ClothbtError):
    """Root of every error raised by `clothbt.control`."""


class RobotDescriptionError(ControlError):
    """The robot description cannot be turned into a kinematic model (bad URDF, joint, frame)."""


class UnreachableGoalError(ControlError):
    """A requested goal cannot be reached: inside the keep-out region, outside the workspace,
    or beyond the arm's reach."""
