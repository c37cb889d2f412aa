"""The grasp-anywhere nodes that need no cloth sensor, on the complete fake context:
walking to a standing pose (or staying), surveying, carrying a grasped point along an arc,
the contact check of a grasp away from the features, and DeformationControl's prior,
reach limit and early stop once the whole cloth is spread."""

from __future__ import annotations

import math

import numpy as np
import pytest

from clothbt.bt import BehaviorTreeFactory, NodeStatus, Tree
from clothbt.nodes import register_task_nodes
from clothbt.testing import FakeTaskContext, fake_task_context

TARGETS = {1: (0.15, -0.1), 2: (-0.15, -0.1), 3: (-0.15, -0.25), 4: (0.15, -0.25)}


def tree_of(body: str, ctx: FakeTaskContext) -> Tree:
    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    xml = f'<root BTCPP_format="4"><BehaviorTree ID="T">{body}</BehaviorTree></root>'
    return factory.create_tree_from_text(xml, clock=ctx.clock, services=ctx)


def run(tree: Tree, ctx: FakeTaskContext, seconds: float = 60.0) -> list[NodeStatus]:
    statuses = [tree.tick_once()]
    start = ctx.clock.now()
    while statuses[-1] is NodeStatus.RUNNING and ctx.clock.now() - start < seconds:
        ctx.clock.advance(ctx.control_period)
        statuses.append(tree.tick_once())
    return statuses


def test_walk_to_a_standing_pose_logs_a_stop_and_reuses_it():
    ctx = fake_task_context(TARGETS)
    x, y, yaw = ctx.base.pose()
    goal = [x + 0.4, y, yaw]
    statuses = run(tree_of(f'<WalkToStandingPose standing_pose="{";".join(map(str, goal))}"/>',
                           ctx), ctx)  # fmt: skip
    assert statuses[0] is NodeStatus.RUNNING and statuses[-1] is NodeStatus.SUCCESS
    assert np.allclose(ctx.base.pose()[:2], goal[:2], atol=0.03)
    assert len(ctx.log.standing_positions) == 1 and ctx.arm.is_home()
    # already there: no walk, no new standing position
    here = ";".join(map(str, ctx.base.pose()))
    statuses = run(tree_of(f'<WalkToStandingPose standing_pose="{here}"/>', ctx), ctx)
    assert len(statuses) <= 2 and statuses[-1] is NodeStatus.SUCCESS
    assert len(ctx.log.standing_positions) == 1


def test_survey_folds_the_arm_away_and_waits_for_a_fresh_frame():
    ctx = fake_task_context(TARGETS)
    statuses = run(tree_of("<SurveyCloth/>", ctx), ctx)
    assert statuses[0] is NodeStatus.RUNNING and statuses[-1] is NodeStatus.SUCCESS
    survey = np.asarray(ctx.robot.arm.survey_angles())
    assert np.allclose(ctx.arm.joint_positions(), survey, atol=0.01)
    assert not ctx.gripper.is_closed()


def grasping(ctx: FakeTaskContext) -> None:
    ctx.gripper.close()
    ctx.clock.advance(ctx.robot.gripper.close_duration)


def test_carry_follows_an_arc_to_the_place_lifted_on_the_way():
    ctx = fake_task_context(TARGETS)
    grasping(ctx)
    start = ctx.tcp_position()
    place = start + np.array([0.08, 0.05, 0.0])
    heights = []
    tree = tree_of(f'<CarryGraspedPoint place_point="{";".join(map(str, place))}" lift="0.05"/>',
                   ctx)  # fmt: skip
    status = tree.tick_once()
    while status is NodeStatus.RUNNING:
        ctx.clock.advance(ctx.control_period)
        heights.append(ctx.tcp_position()[2] - start[2])
        status = tree.tick_once()
    assert status is NodeStatus.SUCCESS
    assert np.linalg.norm(ctx.tcp_position() - place) < 0.01
    assert 0.035 < max(heights) < 0.06


@pytest.mark.parametrize("limit", [0.04, 0.0])
def test_a_carry_that_drags_the_cloth_stops_and_its_grasp_is_remembered(limit):
    # laying a flap back leaves the cloth in place: a cloth that follows (here every feature
    # at 6 cm/s) was grasped below the flap; with no limit (a pull) the carry goes on. One
    # feature beside the fold line moving twice as fast does not stop it alone.
    ctx = fake_task_context(TARGETS)
    grasping(ctx)
    start, t0 = ctx.tcp_position(), ctx.clock.now()
    seen = ctx.features.features().xyz.copy()
    speed = np.array([[0.12], [0.06], [0.06], [0.06]])
    ctx.features.set_xyz(lambda t: seen + speed * np.array([t - t0, 0.0, 0.0]))
    place = ";".join(map(str, start + np.array([0.2, 0.0, 0.0])))
    body = f'<CarryGraspedPoint place_point="{place}" max_cloth_motion="{limit}"/>'
    statuses = run(tree_of(body, ctx), ctx)
    dragged = [m for _, m in ctx.log.events if "holds the cloth, not the flap" in m]
    if limit == 0.0:
        assert statuses[-1] is NodeStatus.SUCCESS and not dragged
        assert ctx.spreading.dragging_grasps == []
        return
    assert statuses[-1] is NodeStatus.FAILURE and len(dragged) == 1
    moved = float(dragged[0].split(" moved ")[1].split(" m ")[0])
    assert limit <= moved < limit + 0.01  # stopped at once
    assert np.linalg.norm(ctx.tcp_position()[:2] - start[:2]) < 0.1  # short of the place
    (grasp,) = ctx.spreading.dragging_grasps
    np.testing.assert_allclose(grasp, start[:2])


def test_carry_fails_when_the_cloth_is_lost():
    ctx = fake_task_context(TARGETS)
    place = ";".join(map(str, ctx.tcp_position() + np.array([0.1, 0.0, 0.0])))
    statuses = run(tree_of(f'<CarryGraspedPoint place_point="{place}"/>', ctx), ctx)
    assert statuses[-1] is NodeStatus.FAILURE
    assert any("lost the cloth" in message for _, message in ctx.log.events)


def test_a_grasp_away_from_the_features_is_checked_by_contact():
    ctx = fake_task_context(TARGETS)
    tcp = ctx.tcp_position()
    grasp = ";".join(map(str, [tcp[0] + 0.05, tcp[1], ctx.table_height]))
    body = (f'<MoveEndEffectorAndCheck grasp_point="{grasp}" grasp_offset="0" '
            'by_contact="true" feature_id="-1"/>')  # fmt: skip
    statuses = run(tree_of(body, ctx), ctx)
    assert statuses[-1] is NodeStatus.SUCCESS  # the fake gripper holds whatever it closes on
    assert any("reports contact" in message for _, message in ctx.log.events)
    ctx2 = fake_task_context(TARGETS)
    ctx2.gripper.is_grasping = lambda: False  # closes on nothing
    assert run(tree_of(body, ctx2), ctx2)[-1] is NodeStatus.FAILURE


def held_cloth(follows, start_offset=(0.04, -0.03), scaled=False) -> FakeTaskContext:
    """Features `start_offset` m off their targets (times their `follows` if `scaled`: one
    drag of the gripper then brings them all home); they move `follows` times the tcp."""
    ctx = fake_task_context(TARGETS)
    ids = ctx.feature_ids()
    gains = np.asarray(follows, float) * np.ones(len(ids))
    offsets = np.outer(gains if scaled else np.ones(len(ids)), start_offset)
    start = np.array([[*(ctx.targets[i] + offsets[k]), ctx.table_height]
                      for k, i in enumerate(ids)])  # fmt: skip
    tcp0 = ctx.tcp_position()

    def positions(_time_s: float) -> np.ndarray:
        moved = ctx.tcp_position() - tcp0
        return start + gains[:, None] * np.array([moved[0], moved[1], 0.0])

    ctx.features.set_xyz(positions)
    grasping(ctx)
    ctx.memory.hold(3, start[ids.index(3), :2], tcp0[:2])
    return ctx


def test_the_follow_weights_prior_starts_the_jacobian():
    # features 1 and 3 follow the grasp, 2 and 4 (far from it) do not, and they lag the
    # other way: with the paper's identity prior their errors cancel the others' and the
    # gripper barely moves; with the follow weights it brings 1 and 3 home
    ctx_errors = {}
    for name, prior in (("weights", 'prior="1.0;0.05;1.0;0.05"'), ("identity", "")):
        ctx = held_cloth([1.0, 0.0, 1.0, 0.0], start_offset=(0.0, 0.0))
        for fid, dx in ((1, -0.05), (3, -0.05), (2, 0.05), (4, 0.05)):
            ctx.features.move(fid, (ctx.targets[fid][0] + dx, ctx.targets[fid][1], 0.28))
        held_cloth_follow(ctx, {1: 1.0, 3: 1.0})
        body = f'<DeformationControl features="1;2;3;4" tolerance="0.005" {prior}/>'
        run(tree_of(body, ctx), ctx, seconds=20.0)
        frame = ctx.features.features()
        ctx_errors[name] = max(
            float(np.linalg.norm(frame.xy_of(f) - ctx.targets[f])) for f in (1, 3)
        )
    assert ctx_errors["weights"] < 0.01 < ctx_errors["identity"]
    ctx = held_cloth(1.0)
    with pytest.raises(Exception, match="prior has 2 weights for 4 features"):
        run(tree_of('<DeformationControl features="1;2;3;4" prior="1;1"/>', ctx), ctx)


def held_cloth_follow(ctx: FakeTaskContext, follows: dict[int, float]) -> None:
    """From now on the features in `follows` move that many times the tcp; others stay."""
    ids = ctx.feature_ids()
    start = ctx.features.features().xyz.copy()
    tcp0 = ctx.tcp_position()
    gains = np.array([follows.get(i, 0.0) for i in ids])

    def positions(_time_s: float) -> np.ndarray:
        moved = ctx.tcp_position() - tcp0
        return start + gains[:, None] * np.array([moved[0], moved[1], 0.0])

    ctx.features.set_xyz(positions)


def test_at_the_reach_limit_the_drag_ends_where_the_arm_reaches():
    # the features lie 0.6 m off: no drag within reach brings them home
    ctx = held_cloth(follows=1.0, start_offset=(0.0, -0.6))
    body = '<DeformationControl features="1;2;3;4" reach_limit="true" reach_margin="0.03"/>'
    statuses = run(tree_of(body, ctx), ctx)
    assert statuses[-1] is NodeStatus.SUCCESS
    assert any("limit of the arm's reach" in message for _, message in ctx.log.events)
    arm = ctx.arm_base_position()
    drop = arm[2] - ctx.table_height
    reach_xy = math.sqrt(ctx.reach**2 - drop**2)
    assert np.linalg.norm(ctx.tcp_position()[:2] - arm[:2]) <= reach_xy - 0.03 + 0.01


def test_control_stops_as_soon_as_the_whole_cloth_is_spread():
    # features 1, 2 are home already; regulating 3 and 4 only, the scene is spread once they
    # are within 3 cm less the margin, long before their own 5 mm tolerance
    ctx = held_cloth(0.0, start_offset=(0.0, 0.0))
    for fid in (3, 4):
        ctx.features.move(fid, (ctx.targets[fid][0], ctx.targets[fid][1] - 0.08, 0.28))
    held_cloth_follow(ctx, {3: 1.0, 4: 1.0})
    frame = ctx.observe()  # the memory sees 1 and 2 home
    assert frame.visible.all()
    body = ('<DeformationControl features="3;4" tolerance="0.005" stop_when_spread="true" '
            'spread_margin="0.003"/>')  # fmt: skip
    statuses = run(tree_of(body, ctx), ctx)
    assert statuses[-1] is NodeStatus.SUCCESS
    assert any("the cloth is spread" in message for _, message in ctx.log.events)
