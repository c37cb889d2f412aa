"""SelectGraspFeature (the regrasp after a local minimum) and the feature memory, on the
complete fake context (real kinematics, IK and reach of the shipped A1 + Gluon robot)."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.bt import BehaviorTreeFactory, NodeStatus, Tree
from clothbt.nodes import register_task_nodes
from clothbt.testing import FakeTaskContext, fake_task_context

# The robot stands in front of the table's -y side, facing +y; 1-3 lie within the arm's
# reach of about 0.6 m from the arm base, 4 far beyond it.
TARGETS = {1: (0.25, -0.2), 2: (0.0, -0.25), 3: (-0.2, -0.3), 4: (0.3, 0.3)}
TABLE_HEIGHT = 0.28


def context() -> FakeTaskContext:
    ctx = fake_task_context(TARGETS, table_height=TABLE_HEIGHT)
    arm_base = ctx.arm_base_position()
    for fid, reached in ((1, True), (2, True), (3, True), (4, False)):
        assert ctx.reaches(np.asarray(TARGETS[fid]), arm_base) is reached  # the premise
    return ctx


def run(ctx: FakeTaskContext, xml: str) -> tuple[list[NodeStatus], Tree]:
    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    tree = factory.create_tree_from_text(
        f'<root BTCPP_format="4"><BehaviorTree ID="T">{xml}</BehaviorTree></root>',
        clock=ctx.clock, services=ctx,
    )  # fmt: skip
    statuses = [tree.tick_once()]
    while statuses[-1] is NodeStatus.RUNNING and len(statuses) < 200:
        ctx.clock.advance(0.05)
        statuses.append(tree.tick_once())
    return statuses, tree


SELECT = '<SelectGraspFeature tolerance="0.005" feature_id="{f}" grasp_point="{g}"/>'


def test_lets_go_stows_the_arm_then_picks_the_worst_feature_in_reach():
    ctx = context()
    ctx.gripper.close()
    ctx.clock.advance(1.0)
    ctx.memory.hold(3, np.array(TARGETS[3]), ctx.tcp_position())
    ctx.features.move(2, (0.03, -0.23, TABLE_HEIGHT))  # 3.6 cm off, in reach
    ctx.features.move(3, (-0.19, -0.3, TABLE_HEIGHT))  # 1 cm off, in reach
    ctx.features.move(4, (0.35, 0.3, TABLE_HEIGHT))  # 5 cm off, out of reach
    statuses, tree = run(ctx, SELECT)
    assert statuses[0] is NodeStatus.RUNNING  # the arm is on its way to the survey angles
    assert statuses[-1] is NodeStatus.SUCCESS
    assert ctx.arm.is_home() and not ctx.gripper.is_closed() and ctx.memory.held is None
    assert tree.root_blackboard["f"] == 2
    assert tree.root_blackboard["g"] == pytest.approx([0.03, -0.23, TABLE_HEIGHT])
    assert any("regrasp: feature 2" in message for _, message in ctx.log.events)


def test_fails_and_says_so_when_nothing_reachable_is_off():
    ctx = context()
    ctx.features.move(4, (0.35, 0.3, TABLE_HEIGHT))  # off, out of reach
    ctx.features.move(1, (0.252, -0.2, TABLE_HEIGHT))  # 2 mm: within tolerance
    statuses, _ = run(ctx, SELECT)
    assert statuses[-1] is NodeStatus.FAILURE
    message = ctx.log.events[-1][1]
    assert "no reachable feature to fix" in message and "4 (0.050 m)" in message


def test_candidates_limit_the_choice():
    ctx = context()
    ctx.features.move(2, (0.03, -0.23, TABLE_HEIGHT))
    ctx.features.move(3, (-0.19, -0.3, TABLE_HEIGHT))
    _, tree = run(ctx, SELECT.replace("/>", ' features="1;3"/>'))
    assert tree.root_blackboard["f"] == 3


def test_it_looks_with_the_arm_folded_to_the_survey_angles_then_goes_home():
    ctx = context()
    survey = np.asarray(ctx.robot.arm.survey_angles())
    assert np.max(np.abs(survey - ctx.arm.joint_positions())) > 0.5  # home is not survey
    ctx.features.move(2, (0.03, -0.23, TABLE_HEIGHT))
    seen_at: list[np.ndarray] = []
    read = ctx.features.features

    def features():
        seen_at.append(ctx.arm.joint_positions().copy())
        return read()

    ctx.features.features = features  # type: ignore[method-assign]
    statuses, tree = run(ctx, SELECT)
    assert statuses[-1] is NodeStatus.SUCCESS and tree.root_blackboard["f"] == 2
    assert np.allclose(seen_at[0], survey, atol=0.011)  # it looked with the arm folded
    assert ctx.arm.is_home()  # and came back home to grasp
