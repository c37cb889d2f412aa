"""DeformationControl on the complete fake context: the real IK moves the fake arm, a
scripted cloth follows the gripper, and the node's outcome follows from the cloth's."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.bt import BehaviorTreeFactory, NodeStatus, Tree
from clothbt.nodes import register_task_nodes
from clothbt.testing import FakeTaskContext, fake_task_context

TARGETS = {1: (0.15, -0.1), 2: (-0.15, -0.1), 3: (-0.15, -0.25), 4: (0.15, -0.25)}
OFFSET = np.array([0.04, -0.03])  # m: every feature starts this far from its target


def grasped_cloth(follows: float = 1.0) -> FakeTaskContext:
    """Features `OFFSET` off their targets, held at feature 3: they move with the tcp by
    `follows` times its displacement (1: a rigid cloth; 0: the cloth does not follow)."""
    ctx = fake_task_context(TARGETS)
    ids = ctx.feature_ids()
    start = np.array([[*(ctx.targets[i] + OFFSET), ctx.table_height] for i in ids])
    tcp0 = ctx.tcp_position()

    def positions(_time_s: float) -> np.ndarray:
        moved = follows * (ctx.tcp_position() - tcp0)
        return start + np.array([moved[0], moved[1], 0.0])

    ctx.features.set_xyz(positions)
    ctx.gripper.close()
    ctx.clock.advance(ctx.robot.gripper.close_duration)
    ctx.memory.hold(3, start[ids.index(3), :2], tcp0[:2])
    return ctx


def run(ctx: FakeTaskContext, ports: str, hide: dict[float, list[int]] | None = None,
        seconds: float = 40.0) -> tuple[NodeStatus, Tree]:  # fmt: skip
    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    xml = (f'<root BTCPP_format="4"><BehaviorTree ID="T"><DeformationControl features="1;2;3;4" '
           f'final_error="{{error}}" {ports}/></BehaviorTree></root>')  # fmt: skip
    tree = factory.create_tree_from_text(xml, clock=ctx.clock, services=ctx)
    pending = dict(hide or {})  # s after the start -> features to hide then
    start = ctx.clock.now()
    status = tree.tick_once()
    while status is NodeStatus.RUNNING and ctx.clock.now() - start < seconds:
        for at in [at for at in pending if ctx.clock.now() - start >= at]:
            ctx.features.hide(*pending.pop(at))
        ctx.clock.advance(ctx.control_period)
        status = tree.tick_once()
    return status, tree


def stacked_error(ctx: FakeTaskContext) -> float:
    frame = ctx.features.features()
    xy = {int(i): frame.xyz[k, :2] for k, i in enumerate(frame.ids)}
    return float(np.linalg.norm([np.linalg.norm(xy[i] - ctx.targets[i]) for i in TARGETS]))


def test_a_cloth_that_follows_the_gripper_is_brought_to_its_targets():
    ctx = grasped_cloth()
    assert stacked_error(ctx) == pytest.approx(2 * 0.05)
    status, tree = run(ctx, 'tolerance="0.003"')
    assert status is NodeStatus.SUCCESS, ctx.log.events
    assert stacked_error(ctx) < 2 * 0.003 and tree.root_blackboard["error"] < 2 * 0.003
    assert "features within 0.003 m" in ctx.log.events[-1][1]


def test_hidden_features_are_predicted_through_the_memory():
    """Features 1 and 3 (the held one) vanish a moment after the start; the held one moves
    with the gripper, the other through J: the control goes on and succeeds."""
    ctx = grasped_cloth()
    status, _ = run(ctx, 'tolerance="0.003"', hide={0.2: [1, 3]})
    assert status is NodeStatus.SUCCESS, ctx.log.events
    assert not ctx.features.features().visible[[0, 2]].any()  # they stayed hidden
    ctx.features.show()
    assert stacked_error(ctx) < 2 * 0.003  # where they truly are


def test_a_feature_never_seen_holds_the_gripper_then_fails():
    ctx = grasped_cloth()
    ctx.features.hide(2)  # before any frame: the memory has nothing on it
    start = ctx.tcp_position()
    status, _ = run(ctx, 'blind_timeout="1.0"')
    assert status is NodeStatus.FAILURE
    assert "controlled features not visible" in ctx.log.events[-1][1]
    assert ctx.clock.now() - 0.5 == pytest.approx(1.0 + ctx.control_period, abs=0.05)
    np.testing.assert_allclose(ctx.tcp_position()[:2], start[:2], atol=1e-3)  # held still


def test_a_cloth_that_does_not_follow_stagnates():
    ctx = grasped_cloth(follows=0.0)
    status, _ = run(ctx, 'stagnation_window="2.0" timeout="20"')
    assert status is NodeStatus.FAILURE
    assert "stagnated (local minimum)" in ctx.log.events[-1][1]
    assert ctx.clock.now() - 0.5 == pytest.approx(1.8, abs=0.1)  # 90 % of the window


def test_stagnating_below_the_stacked_tolerance_is_success():
    ctx = grasped_cloth(follows=0.0)
    status, _ = run(ctx, 'stagnation_window="2.0" stacked_tolerance="0.2"')
    assert status is NodeStatus.SUCCESS
    assert "converged below the stacked tolerance" in ctx.log.events[-1][1]


def test_losing_the_cloth_fails_at_once():
    ctx = grasped_cloth()
    ctx.gripper.open()
    status, _ = run(ctx, "")
    assert status is NodeStatus.FAILURE and "contact with the cloth lost" in ctx.log.events[-1][1]
