"""Test support for clothbt adapters and nodes: simple fakes and a contract-test kit.

Fakes (deterministic, integrate exactly on any clock, e.g. `clothbt.bt.ManualClock`):
`FakeBase`, `FakeArm`, `FakeGripper`, `FakeFeatureSensor`, `FakeClothSensor` (a polygon you
set), and `fake_task_context()`: a complete `clothbt.task.TaskContext` (a `FakeTaskContext`)
of them with the real configuration and control models.

Contract kit: run it against your own adapter to check it honours its Protocol::

    from clothbt.bt import WallClock
    from clothbt.testing import BaseLimits, check_mobile_base

    check_mobile_base(lambda: MyBase("10.0.0.2"), WallClock(), BaseLimits(0.4, 0.25, 0.8))

`check_*` raise `ContractViolation` (an AssertionError, so pytest shows it) listing every
broken clause; the `*Contract` classes run single clauses for `pytest.mark.parametrize`.
"""

from __future__ import annotations

from ._contract import (
    ClauseResult,
    ContractReport,
    ContractViolation,
)
from ._contract_arm import ArmContract, check_arm
from ._contract_base import BaseLimits, MobileBaseContract, check_mobile_base
from ._contract_clock import ClockContract, check_clock
from ._contract_cloth import ClothSensorContract, check_cloth_sensor
from ._contract_features import FeatureSensorContract, check_feature_sensor
from ._contract_gripper import GripperContract, check_gripper
from ._contract_table_height import TableHeightSensorContract, check_table_height_sensor
from ._fake_arm import FakeArm
from ._fake_base import FakeBase
from ._fake_cloth import FakeClothSensor
from ._fake_device import FakeDevice
from ._fake_features import FakeFeatureSensor
from ._fake_gripper import FakeGripper
from ._robot_contracts import check_robot, robot_contracts
from ._task_context import FakeTaskContext, fake_task_context
from ._task_contracts import check_task_context, task_context_contracts

__all__ = [
    "ArmContract",
    "BaseLimits",
    "ClauseResult",
    "ClockContract",
    "ClothSensorContract",
    "ContractReport",
    "ContractViolation",
    "FakeArm",
    "FakeBase",
    "FakeClothSensor",
    "FakeDevice",
    "FakeFeatureSensor",
    "FakeGripper",
    "FakeTaskContext",
    "FeatureSensorContract",
    "GripperContract",
    "MobileBaseContract",
    "TableHeightSensorContract",
    "check_arm",
    "check_clock",
    "check_cloth_sensor",
    "check_feature_sensor",
    "check_gripper",
    "check_mobile_base",
    "check_robot",
    "check_table_height_sensor",
    "check_task_context",
    "fake_task_context",
    "robot_contracts",
    "task_context_contracts",
]
