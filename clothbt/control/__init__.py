"""Control layer: Pinocchio kinematics, OSQP differential IK, the Broyden deformation
controller and the base MPC. Pure numpy / Pinocchio / OSQP: no simulator, no behavior tree.

Subpackages: `kinematics`, `ik`, `deformation`, `mpc`; the names below are the ones the nodes
use most.
"""

from __future__ import annotations

from ._errors import ControlError, RobotDescriptionError, UnreachableGoalError
from ._qp import SolveStatus
from .deformation import (
    BroydenJacobian,
    DeformationController,
    StagnationDetector,
    TableBarrierDeformationController,
)
from .ik import DifferentialIk, DifferentialIkSettings, IkResult
from .kinematics import (
    MobileManipulatorDescription,
    MobileManipulatorKinematics,
    description_from_robot_config,
)
from .mpc import BaseKeepOut, BaseMpc, BaseMpcSettings, MpcResult, Workspace
from .reach import tabletop_reach
from .standing_pose import standing_pose_for_grasp
from .table import TableTop

__all__ = [
    "BaseKeepOut",
    "BaseMpc",
    "BaseMpcSettings",
    "BroydenJacobian",
    "ControlError",
    "DeformationController",
    "DifferentialIk",
    "DifferentialIkSettings",
    "IkResult",
    "MobileManipulatorDescription",
    "MobileManipulatorKinematics",
    "MpcResult",
    "RobotDescriptionError",
    "SolveStatus",
    "StagnationDetector",
    "TableBarrierDeformationController",
    "TableTop",
    "UnreachableGoalError",
    "Workspace",
    "description_from_robot_config",
    "standing_pose_for_grasp",
    "tabletop_reach",
]
