"""fake_task_context() is a complete TaskContext: every field is set to an object of its
declared type, every Protocol field passes its contract from the kit, and the control
models are the real ones (they agree with the fake devices)."""

from __future__ import annotations

import dataclasses
import typing
from pathlib import Path

import numpy as np
import pytest

import clothbt.adapters as adapters
import clothbt.config as config
import clothbt.control as control
import clothbt.task as task
from clothbt.adapters import KnownTableHeight
from clothbt.task import TaskContext
from clothbt.testing import (
    ContractViolation,
    check_task_context,
    fake_task_context,
    task_context_contracts,
)

TARGETS = {1: (0.3, 0.0), 2: (-0.3, 0.0), 3: (-0.3, -0.3), 4: (0.3, -0.3)}
ROOT = Path(__file__).resolve().parents[2]
CONTRACTED = ["base", "arm", "gripper", "features", "table_height_sensor", "cloth", "clock"]


def field_types() -> dict[str, typing.Any]:
    """TaskContext's declared field types, resolved (they are imported for type checking
    only, so that importing clothbt.task stays light)."""
    names = {**vars(adapters), **vars(config), **vars(control), **vars(task), "np": np}
    hints = typing.get_type_hints(TaskContext, localns=names)
    return {f.name: hints[f.name] for f in dataclasses.fields(TaskContext)}


def is_protocol(kind: typing.Any) -> bool:
    return isinstance(kind, type) and bool(getattr(kind, "_is_protocol", False))


def test_every_field_is_typed_by_a_protocol_a_dataclass_or_a_concrete_class():
    for name, kind in field_types().items():
        assert kind is not typing.Any, f"TaskContext.{name} is typed Any"
        origin = typing.get_origin(kind)
        assert origin is not typing.Union and type(None) not in typing.get_args(kind), (
            f"TaskContext.{name} may be None: {kind}"
        )


@pytest.mark.parametrize("name", list(field_types()))
def test_the_fake_sets_every_field_to_its_declared_type(name):
    ctx = fake_task_context(TARGETS)
    kind = field_types()[name]
    value = getattr(ctx, name)
    assert value is not None
    origin = typing.get_origin(kind) or kind
    assert isinstance(value, origin), f"{name}: {type(value).__name__} is not {kind}"
    if origin is dict:
        key_type, value_type = typing.get_args(kind)
        assert all(isinstance(k, key_type) and isinstance(v, value_type) for k, v in value.items())


def test_the_kit_has_a_contract_for_every_protocol_field():
    protocols = {name for name, kind in field_types().items() if is_protocol(kind)}
    assert protocols == set(task_context_contracts(fake_task_context(TARGETS)))


@pytest.mark.parametrize("name", [n for n, k in field_types().items() if is_protocol(k)])
def test_every_protocol_field_of_the_fake_passes_its_contract(name):
    report = task_context_contracts(fake_task_context(TARGETS))[name].run()
    assert report.passed, str(report)
    assert any(r.outcome == "passed" for r in report.results)


def test_check_task_context_runs_them_all_and_names_a_broken_adapter():
    assert len(check_task_context(fake_task_context(TARGETS))) == len(CONTRACTED)
    ctx = fake_task_context(TARGETS)
    ctx.table_height_sensor = KnownTableHeight(ctx.table_height * 1000.0)  # mm for m
    with pytest.raises(ContractViolation, match=r"(?s)TableHeightSensor.*280.0000 m.*metres"):
        check_task_context(ctx)


def test_the_control_models_are_real_and_agree_with_the_fake_devices():
    ctx = fake_task_context(TARGETS)
    start = ctx.tcp_position()
    assert abs(start[2] - ctx.table_height) < 0.5  # the tcp of the shipped arm, at home
    velocity = np.array([0.05, 0.0, 0.0])  # m/s, world
    result = ctx.ik.solve(ctx.configuration(), velocity)
    assert result.ok
    ctx.arm.send_joint_velocities(result.arm_joint_velocities)
    ctx.clock.advance(0.1)
    moved = ctx.tcp_position() - start
    np.testing.assert_allclose(moved, velocity * 0.1, atol=1e-3)  # the IK's model is the arm's
    x, y, _ = ctx.base.pose()
    assert not ctx.keep_out.contains(np.array([x, y]))  # the robot starts outside it
    assert ctx.keep_out.contains(np.array(ctx.table.centre_xy))
    assert 0.3 < ctx.reach < 1.0
    assert ctx.reaches(ctx.tcp_position()) and not ctx.reaches(ctx.tcp_position() + 2.0)


def test_the_fake_scene_holds_the_targets_on_its_table():
    ctx = fake_task_context(TARGETS, table_height=0.31)
    assert ctx.scene.table.height == ctx.table_height == 0.31
    assert ctx.table_height_sensor.table_height() == 0.31  # fakes perceive it exactly
    for fid, xy in TARGETS.items():
        np.testing.assert_allclose(ctx.targets[fid], xy)
        assert ctx.table.contains_xy(np.array(xy))
    frame = ctx.observe()
    assert frame.visible.all() and np.allclose(frame.xyz[:, 2], 0.31)


def test_a_shipped_scene_file_and_another_robot_can_be_used():
    ctx = fake_task_context(
        scene=ROOT / "scenes/condition1.yaml", robot=ROOT / "robots/husky_xarm6.yaml"
    )
    assert ctx.robot.name == "husky_xarm6" and ctx.arm.joint_names == ctx.robot.arm.joints
    assert ctx.feature_ids() == [f.id for f in ctx.scene.features]
    start = ctx.scene.start_pose_for("husky_xarm6")
    assert ctx.base.pose() == pytest.approx((*start.position, start.yaw))


def test_the_memory_remembers_what_observe_saw_and_where_the_tcp_was():
    ctx = fake_task_context(TARGETS)
    assert ctx.memory.last_seen(2) is None  # nothing read yet
    ctx.observe()
    ctx.clock.advance(2.0)
    ctx.features.hide(2)
    ctx.observe()
    seen = ctx.memory.last_seen(2)
    assert seen is not None and seen.time == 0.0
    assert seen.xy == pytest.approx(TARGETS[2])
    assert seen.tcp_xy == pytest.approx(ctx.tcp_position()[:2])


def test_without_targets_or_scene_it_says_what_it_needs():
    with pytest.raises(ValueError, match="needs targets"):
        fake_task_context()
