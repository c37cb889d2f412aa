"""A third party's plugin folder, written against the public API only (clothbt.task,
clothbt.bt, clothbt.testing), is loaded, ticked on the complete fake context and moves the
fake arm through the real IK."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np

from clothbt.bt import BehaviorTreeFactory, NodeStatus
from clothbt.testing import fake_task_context

PLUGIN = '''
"""Lift the tcp by `height` m above where it starts, then report where the memory last saw
a feature."""

from __future__ import annotations

import numpy as np

from clothbt.bt import InputPort, NodeStatus, OutputPort, PortInfo, StatefulActionNode
from clothbt.task import TaskNode, TcpMotion


class LiftAndRecall(TaskNode, StatefulActionNode):
    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [InputPort("height", float, 0.05, "m"), InputPort("feature_id", int),
                OutputPort("last_seen_xy", list[float])]

    def on_start(self) -> NodeStatus:
        self.task.observe()
        self._motion = TcpMotion(self.task)
        self._goal = self._motion.tcp_position() + np.array([0.0, 0.0, self.get_input("height")])
        return NodeStatus.RUNNING

    def on_running(self) -> NodeStatus:
        if not self._motion.move_towards(self._goal, 0.1, 0.002):
            return NodeStatus.RUNNING
        seen = self.task.memory.last_seen(self.get_input("feature_id"))
        if seen is None:
            return NodeStatus.FAILURE
        self.set_output("last_seen_xy", [float(v) for v in seen.xy])
        return NodeStatus.SUCCESS

    def on_halted(self) -> None:
        self.task.arm.stop()
'''


def test_a_plugin_of_public_names_runs_on_the_fake_context(tmp_path: Path):
    folder = tmp_path / "their_plugins"
    folder.mkdir()
    (folder / "lift_and_recall.py").write_text(PLUGIN)
    imported = {
        node.module
        for node in ast.walk(ast.parse(PLUGIN))
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("clothbt")
    }
    assert imported == {"clothbt.bt", "clothbt.task"}  # public modules only
    factory = BehaviorTreeFactory()
    factory.load_plugin_directory(folder)
    xml = ('<root BTCPP_format="4"><BehaviorTree ID="T"><LiftAndRecall feature_id="2" '
           'last_seen_xy="{xy}"/></BehaviorTree></root>')  # fmt: skip
    for hidden_from_start, expected in ((False, NodeStatus.SUCCESS), (True, NodeStatus.FAILURE)):
        ctx = fake_task_context({1: (0.2, 0.0), 2: (-0.2, 0.0)})
        tree = factory.create_tree_from_text(xml, clock=ctx.clock, services=ctx)
        start = ctx.tcp_position()
        if hidden_from_start:
            ctx.features.hide(2)
        status = tree.tick_once()  # the first frame: feature 2 seen unless hidden already
        ctx.features.hide(2)
        while status is NodeStatus.RUNNING and ctx.clock.now() < 10.0:
            ctx.clock.advance(ctx.control_period)
            status = tree.tick_once()
        assert status is expected
        np.testing.assert_allclose(ctx.tcp_position() - start, [0.0, 0.0, 0.05], atol=0.003)
        if expected is NodeStatus.SUCCESS:  # the memory's answer, while the camera lost it
            assert tree.root_blackboard["xy"] == [-0.2, 0.0]
