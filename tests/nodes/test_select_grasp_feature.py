"""SelectGraspFeature (the regrasp after a local minimum) and the feature memory, on fakes."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from clothbt.bt import BehaviorTreeFactory, NodeStatus
from clothbt.nodes import register_task_nodes
from clothbt.testing import FakeArm, fake_task_context

# The base stands at the origin facing +x; its arm base is 0.1 m ahead, 0.45 m up.
TARGETS = {1: (0.5, 0.3), 2: (0.3, 0.3), 3: (0.3, -0.1), 4: (0.9, -0.1)}
TABLE_HEIGHT = 0.28


def context():
    ctx = fake_task_context(TARGETS, table_height=TABLE_HEIGHT)
    ctx.scene = SimpleNamespace(tolerance=0.03)
    ctx.kinematics = SimpleNamespace(
        configuration=lambda base_pose, q: np.asarray(base_pose, float),
        arm_base_position_in_world=lambda q: np.array([q[0] + 0.1, q[1], 0.45]),
    )
    ctx.reach = 0.6  # m, from the arm base (the table top is 0.17 m below it)
    ctx.arm = FakeArm(ctx.clock, [f"j{i}" for i in range(6)], [1.5] * 6, [0.0] * 6,
                      start=[0.3] * 6)  # fmt: skip
    return ctx


def run(ctx, xml: str) -> tuple[list[NodeStatus], object]:
    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    tree = factory.create_tree_from_text(
        f'<root BTCPP_format="4"><BehaviorTree ID="T">{xml}</BehaviorTree></root>',
        clock=ctx.clock, services=ctx,
    )  # fmt: skip
    statuses = [tree.tick_once()]
    while statuses[-1] is NodeStatus.RUNNING and len(statuses) < 100:
        ctx.clock.advance(0.05)
        statuses.append(tree.tick_once())
    return statuses, tree


SELECT = '<SelectGraspFeature tolerance="0.005" feature_id="{f}" grasp_point="{g}"/>'


def test_lets_go_stows_the_arm_then_picks_the_worst_feature_in_reach():
    ctx = context()
    ctx.gripper.close()
    ctx.clock.advance(1.0)
    ctx.features.move(2, (0.33, 0.32, TABLE_HEIGHT))  # 3.6 cm off, in reach
    ctx.features.move(3, (0.31, -0.1, TABLE_HEIGHT))  # 1 cm off, in reach
    ctx.features.move(4, (0.95, -0.1, TABLE_HEIGHT))  # 5 cm off, but 0.86 m from the arm
    statuses, tree = run(ctx, SELECT)
    assert statuses[0] is NodeStatus.RUNNING  # the arm is on its way home first
    assert statuses[-1] is NodeStatus.SUCCESS
    assert ctx.arm.is_home() and not ctx.gripper.is_closed() and ctx.held is None
    assert tree.root_blackboard["f"] == 2
    assert tree.root_blackboard["g"] == pytest.approx([0.33, 0.32, TABLE_HEIGHT])
    assert any("regrasp: feature 2" in message for _, message in ctx.log.events)


def test_fails_and_says_so_when_nothing_reachable_is_off():
    ctx = context()
    ctx.features.move(4, (0.95, -0.1, TABLE_HEIGHT))  # off, out of reach
    ctx.features.move(1, (0.502, 0.3, TABLE_HEIGHT))  # 2 mm: within tolerance
    statuses, _ = run(ctx, SELECT)
    assert statuses[-1] is NodeStatus.FAILURE
    message = ctx.log.events[-1][1]
    assert "no reachable feature to fix" in message and "4 (0.050 m)" in message


def test_candidates_limit_the_choice():
    ctx = context()
    ctx.features.move(2, (0.33, 0.32, TABLE_HEIGHT))
    ctx.features.move(3, (0.31, -0.1, TABLE_HEIGHT))
    _, tree = run(ctx, SELECT.replace("/>", ' features="1;3"/>'))
    assert tree.root_blackboard["f"] == 3


def test_the_task_remembers_where_a_hidden_feature_was_last_seen():
    ctx = context()
    assert ctx.features.last_seen(2) is None  # nothing read yet
    ctx.features.features()
    ctx.clock.advance(2.0)
    ctx.features.hide(2)
    ctx.features.features()
    xy, seen_at = ctx.features.last_seen(2)
    assert xy == pytest.approx(TARGETS[2]) and seen_at == pytest.approx(0.0)
    ctx.features.move(2, (0.2, 0.2, TABLE_HEIGHT))  # the fake's own interface still works


def test_it_looks_with_the_arm_folded_to_the_survey_angles_then_goes_home():
    ctx = context()
    survey = [0.0, -0.6, 2.6, 0.0, 1.2, 0.0]
    ctx.robot = SimpleNamespace(arm=SimpleNamespace(
        survey_angles=lambda: survey, max_joint_velocity=[1.5] * 6))  # fmt: skip
    ctx.features.move(2, (0.33, 0.32, TABLE_HEIGHT))
    seen_at: list[np.ndarray] = []
    read = ctx.features.sensor.features

    def features():
        seen_at.append(ctx.arm.joint_positions().copy())
        return read()

    ctx.features.sensor.features = features
    statuses, tree = run(ctx, SELECT)
    assert statuses[-1] is NodeStatus.SUCCESS and tree.root_blackboard["f"] == 2
    assert np.allclose(seen_at[0], survey, atol=0.011)  # it looked with the arm folded
    assert ctx.arm.is_home()  # and came back home to grasp
