"""The PyBullet adapters pass the contract kit (one small world shared by every clause)."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import pytest

from clothbt.testing import robot_contracts

ROOT = Path(__file__).parents[2]


@pytest.mark.slow
def test_sim_adapters_pass_their_contracts():
    from clothbt.adapters.sim import GroundTruthFeatureSensor, SimWorld
    from clothbt.config import load_robot, load_scene

    robot = load_robot(ROOT / "robots" / "a1_gluon.yaml")
    scene = load_scene(ROOT / "scenes" / "test_small.yaml")
    with SimWorld(robot, scene) as world:
        adapters = SimpleNamespace(
            base=world.base,
            arm=world.arm,
            gripper=world.gripper,
            features=GroundTruthFeatureSensor(world, rate_hz=30.0),
            clock=world.clock,  # sleep() steps the physics
        )
        options = {"base": {"command_s": 1.0, "settle_s": 0.4}}
        for contract in robot_contracts(robot, adapters, scene, **options):
            report = contract.run()
            assert report.passed, str(report)
            skipped = [r.clause for r in report.results if r.outcome == "skipped"]
            assert skipped == ["timeout_is_reported"]  # a simulation cannot go silent
