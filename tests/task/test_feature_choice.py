"""The task-level choices (which feature next, where to stand) and the walk they drive, on
the complete fake context of the shipped robot."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.bt import BehaviorTreeFactory, NodeStatus
from clothbt.nodes import register_task_nodes
from clothbt.task import NothingToFix, choose_regrasp, nearest_visible_feature, plan_walk
from clothbt.testing import fake_task_context

# The robot starts in front of the table's -y side; features 3 and 4 are on the far side.
TARGETS = {1: (0.3, -0.2), 2: (-0.3, -0.2), 3: (-0.3, 0.45), 4: (0.3, 0.45)}
HEIGHT = 0.28


def test_nothing_to_fix_says_so():
    ctx = fake_task_context(TARGETS)
    with pytest.raises(NothingToFix, match="no visible feature needs fixing"):
        plan_walk(ctx, ctx.observe(), tolerance=0.03, group_radius=0.45)


def test_the_walk_goes_to_the_nearest_feature_off_and_groups_its_neighbours():
    ctx = fake_task_context(TARGETS)
    ctx.features.move(1, (0.38, -0.2, HEIGHT))  # 8 cm off, near the robot
    ctx.features.move(4, (0.3, 0.55, HEIGHT))  # 10 cm off, far side
    ctx.features.hide(3)
    plan = plan_walk(ctx, ctx.observe(), tolerance=0.03, group_radius=0.62)
    assert plan.feature_id == 1
    assert plan.grasp_point == pytest.approx([0.38, -0.2, HEIGHT])
    assert plan.controlled == [1, 2]  # targets within 0.62 m (4's is 0.65 m); 3 is hidden
    assert not ctx.keep_out.contains(plan.standing_pose[:2])


def test_features_nearly_done_wait_for_the_badly_deformed_ones():
    ctx = fake_task_context(TARGETS)
    ctx.features.move(1, (0.34, -0.2, HEIGHT))  # 4 cm: within twice the 3 cm tolerance
    ctx.features.move(4, (0.3, 0.55, HEIGHT))  # 10 cm, further from the robot
    plan = plan_walk(ctx, ctx.observe(), tolerance=0.03, group_radius=0.2)
    assert plan.feature_id == 4 and plan.controlled == [4]


def test_the_regrasp_takes_the_worst_reachable_feature():
    ctx = fake_task_context(TARGETS)
    ctx.features.move(2, (-0.27, -0.18, HEIGHT))  # 3.6 cm off, in reach
    ctx.features.move(3, (-0.3, 0.55, HEIGHT))  # 10 cm off, out of reach from here
    choice = choose_regrasp(ctx, ctx.observe(), candidates={1, 2, 3, 4}, tolerance=0.005)
    assert choice.feature_id == 2 and choice.error == pytest.approx(0.036, abs=1e-3)
    with pytest.raises(NothingToFix, match=r"off: 3 \(0.100 m\)"):
        choose_regrasp(ctx, ctx.observe(), candidates={3}, tolerance=0.005)


def test_nearest_visible_feature():
    ctx = fake_task_context(TARGETS)
    frame = ctx.observe()
    assert nearest_visible_feature(frame, np.array([0.25, -0.25])) == 1
    assert nearest_visible_feature(frame, np.array([0.25, -0.25]), among=[2, 3]) == 2
    ctx.features.hide(1, 2, 3, 4)
    assert nearest_visible_feature(ctx.observe(), np.array([0.0, 0.0])) is None


def test_walk_to_feature_point_drives_the_fake_base_to_the_planned_pose():
    ctx = fake_task_context(TARGETS)
    ctx.features.move(4, (0.3, 0.55, HEIGHT))  # off on the far side: out of reach from here
    assert not ctx.reaches(np.array([0.3, 0.55]))
    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    xml = ('<root BTCPP_format="4"><BehaviorTree ID="T"><WalkToFeaturePoint '
           'feature_id="{f}" standing_pose="{pose}"/></BehaviorTree></root>')  # fmt: skip
    tree = factory.create_tree_from_text(xml, clock=ctx.clock, services=ctx)
    status = tree.tick_once()
    while status is NodeStatus.RUNNING and ctx.clock.now() < 60.0:
        ctx.clock.advance(ctx.control_period)
        status = tree.tick_once()
    assert status is NodeStatus.SUCCESS, ctx.log.events
    assert tree.root_blackboard["f"] == 4
    x, y, _ = ctx.base.pose()
    assert [x, y] == pytest.approx(tree.root_blackboard["pose"][:2], abs=0.05)
    assert ctx.reaches(np.array([0.3, 0.55])) and ctx.reaches(ctx.targets[4])
    assert len(ctx.log.standing_positions) == 1 and ctx.arm.is_home()
