"""The simple cloth-task nodes on fakes: their status sequences and their errors."""

from __future__ import annotations

import pytest

from clothbt.bt import BehaviorTreeFactory, ManualClock, NodeStatus
from clothbt.nodes import register_task_nodes
from clothbt.task import NoRobotError
from clothbt.testing import fake_task_context

TARGETS = {1: (0.3, 0.0), 2: (-0.3, 0.0), 3: (-0.3, -0.3), 4: (0.3, -0.3)}


def factory() -> BehaviorTreeFactory:
    f = BehaviorTreeFactory()
    register_task_nodes(f)
    return f


def tree_of(body: str, ctx):
    xml = f'<root BTCPP_format="4"><BehaviorTree ID="T">{body}</BehaviorTree></root>'
    return factory().create_tree_from_text(xml, clock=ctx.clock, services=ctx)


def context(**kwargs):
    return fake_task_context(TARGETS, **kwargs)  # the scene's tolerance: 0.03 m


def test_is_cloth_flattened_needs_every_feature_visible_and_within_tolerance():
    ctx = context()
    tree = tree_of("<IsClothFlattened/>", ctx)
    assert tree.tick_once() is NodeStatus.SUCCESS
    ctx.features.move(2, (-0.25, 0.0, 0.28))  # 5 cm off
    assert tree.tick_once() is NodeStatus.FAILURE
    ctx.features.move(2, (-0.28, 0.0, 0.28))  # 2 cm off: within the scene's 3 cm
    assert tree.tick_once() is NodeStatus.SUCCESS
    ctx.features.hide(4)  # cannot confirm a hidden feature
    assert tree.tick_once() is NodeStatus.FAILURE


def test_is_cloth_flattened_tolerance_port_overrides_the_scene():
    ctx = context()
    ctx.features.move(2, (-0.28, 0.0, 0.28))
    assert tree_of('<IsClothFlattened tolerance="0.01"/>', ctx).tick_once() is NodeStatus.FAILURE


def test_initialize_runs_until_the_arm_is_home_and_the_base_stands():
    ctx = context()
    tree = tree_of("<InitializeWholeRobotSystem/>", ctx)
    statuses = []
    for _ in range(200):
        statuses.append(tree.tick_once())
        if statuses[-1] is not NodeStatus.RUNNING:
            break
        ctx.clock.advance(0.05)
    assert statuses[0] is NodeStatus.RUNNING
    assert statuses[-1] is NodeStatus.SUCCESS
    assert ctx.arm.is_home() and ctx.base.is_standing()
    assert any("initialised" in message for _, message in ctx.log.events)


def test_initialize_fails_after_its_timeout():
    ctx = context()
    ctx.arm.is_home = lambda: False  # an arm that never gets there
    tree = tree_of('<InitializeWholeRobotSystem timeout="1.0"/>', ctx)
    assert tree.tick_once() is NodeStatus.RUNNING
    ctx.clock.advance(1.5)
    assert tree.tick_once() is NodeStatus.FAILURE


def test_release_and_stop():
    ctx = context()
    tree = tree_of("<Sequence><ReleaseCloth/><StopRobot/></Sequence>", ctx)
    ctx.gripper.close()
    assert tree.tick_once() is NodeStatus.SUCCESS
    ctx.clock.advance(1.0)
    assert not ctx.gripper.is_closed()


def test_locate_feature_outputs_the_measured_grasp_point():
    ctx = context(feature_xyz={3: (-0.2, -0.25, 0.29)})
    tree = tree_of('<LocateFeature feature_id="3" grasp_point="{g}"/>', ctx)
    assert tree.tick_once() is NodeStatus.SUCCESS
    assert tree.root_blackboard["g"] == pytest.approx([-0.2, -0.25, 0.28])
    ctx.features.hide(3)
    assert tree.tick_once() is NodeStatus.FAILURE


def test_a_robot_node_without_a_robot_says_which_backend_to_use():
    xml = '<root BTCPP_format="4"><BehaviorTree ID="T"><IsClothFlattened/></BehaviorTree></root>'
    tree = factory().create_tree_from_text(xml, clock=ManualClock())  # constructing is fine
    with pytest.raises(NoRobotError, match="--backend sim"):
        tree.tick_once()


def test_cloth_nodes_are_in_the_exported_model_with_port_descriptions():
    model = factory().tree_nodes_model_xml()
    assert '<Action ID="DeformationControl">' in model
    assert '<input_port name="gain" type="double" default="3.5">K, 1/s</input_port>' in model
    assert '<Condition ID="IsClothFlattened">' in model
    assert '<output_port name="grasp_point" type="std::vector&lt;double&gt;">' in model
