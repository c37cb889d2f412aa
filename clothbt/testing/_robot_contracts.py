"""The four contracts for one robot, with the limits taken from its robot file."""

from __future__ import annotations

from typing import Any

from ._contract import Contract, ContractReport, ContractViolation
from ._contract_arm import ArmContract
from ._contract_base import BaseLimits, MobileBaseContract
from ._contract_features import FeatureSensorContract
from ._contract_gripper import GripperContract


def robot_contracts(
    robot: Any, adapters: Any, scene: Any = None, **options: Any
) -> list[Contract[Any]]:
    """Contracts for `adapters.base`, `.arm`, `.gripper` and `.features` on `adapters.clock`.

    robot: the RobotConfig (speed limits: `base.max_velocity`, `arm.max_joint_velocity`).
    adapters: e.g. what `build_hardware_adapters` returns, or a SimWorld plus a sensor.
    scene: if given, frames must list exactly its feature ids, in file order.
    options: per-device keyword options, e.g. `base={"command_s": 1.0}`.
    """
    clock = adapters.clock
    ids = [feature.id for feature in scene.features] if scene is not None else None
    return [
        MobileBaseContract(
            lambda: adapters.base, clock, BaseLimits.from_config(robot.base.max_velocity),
            **options.get("base", {}),
        ),
        ArmContract(
            lambda: adapters.arm, clock, robot.arm.max_joint_velocity, **options.get("arm", {})
        ),
        GripperContract(lambda: adapters.gripper, clock, **options.get("gripper", {})),
        FeatureSensorContract(
            lambda: adapters.features, clock, expected_ids=ids, **options.get("features", {})
        ),
    ]  # fmt: skip


def check_robot(
    robot: Any, adapters: Any, scene: Any = None, **options: Any
) -> list[ContractReport]:
    """Run every contract of `robot_contracts`; raise `ContractViolation` for the first
    adapter that breaks one (its message lists every broken clause)."""
    reports = []
    for contract in robot_contracts(robot, adapters, scene, **options):
        report = contract.run()
        if not report.passed:
            raise ContractViolation(report)
        reports.append(report)
    return reports
