"""A contract for every adapter a TaskContext holds: what `check_task_context` runs."""

from __future__ import annotations

from typing import Any

from clothbt.task import TaskContext

from ._contract import Contract, ContractReport, ContractViolation
from ._contract_arm import ArmContract
from ._contract_base import BaseLimits, MobileBaseContract
from ._contract_clock import ClockContract
from ._contract_cloth import ClothSensorContract
from ._contract_features import FeatureSensorContract
from ._contract_gripper import GripperContract
from ._contract_table_height import TableHeightSensorContract


def task_context_contracts(task: TaskContext) -> dict[str, Contract[Any]]:
    """Field name -> the contract of that adapter of `task` (base, arm, gripper, features,
    table_height_sensor, cloth, clock), with the limits of its robot file, the scene's feature
    ids, table and cloth. A new adapter field of TaskContext gets its contract here."""
    robot, clock = task.robot, task.clock
    return {
        "base": MobileBaseContract(
            lambda: task.base, clock, BaseLimits.from_config(robot.base.max_velocity)
        ),
        "arm": ArmContract(lambda: task.arm, clock, robot.arm.max_joint_velocity),
        "gripper": GripperContract(lambda: task.gripper, clock),
        "features": FeatureSensorContract(
            lambda: task.features, clock, expected_ids=task.feature_ids()
        ),
        "table_height_sensor": TableHeightSensorContract(
            lambda: task.table_height_sensor, expected_height=task.table_height
        ),
        "cloth": ClothSensorContract(
            lambda: task.cloth, table_corners_xy=task.table.corners_in_world()
        ),
        "clock": ClockContract(lambda: task.clock),
    }


def check_task_context(task: TaskContext) -> list[ContractReport]:
    """Run the contract of every adapter of `task`; raise `ContractViolation` for the first
    that breaks one (its message lists every broken clause). The adapters move: run it
    before a task, not during one."""
    reports = []
    for contract in task_context_contracts(task).values():
        report = contract.run()
        if not report.passed:
            raise ContractViolation(report)
        reports.append(report)
    return reports
