"""What BehaviorTree.CPP 4.10 recorded in ../shared/groot2, and the protocol it used.

`Step` and the tick protocol are those of ../shared/bt_traces/README.md: the k-th
on_start/on_running call of a Step (k over the node's life) returns token k mod n of its
`seq` port and writes k + 1 to `count`; the root blackboard gets x = 0 and y = 0; the tree
is ticked up to 12 times while RUNNING, then halted.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from clothbt.bt import (
    BehaviorTreeFactory,
    InputPort,
    ManualClock,
    NodeStatus,
    OutputPort,
    StatefulActionNode,
    Tree,
)

REPO = Path(__file__).resolve().parents[2]
SHARED = REPO.parent / "shared" / "groot2"
BTLOG_DIR = SHARED / "btlog"
LIVE_DIR = SHARED / "live"
BTLOG_TREES = ("a_sequence", "b_subtree", "c_parallel_halt")

_TOKENS = {"R": NodeStatus.RUNNING, "S": NodeStatus.SUCCESS, "F": NodeStatus.FAILURE}


def need_shared() -> None:
    if not SHARED.is_dir():
        pytest.skip(f"the BT.CPP reference data is not at {SHARED} (clone the repo beside it)")


class Step(StatefulActionNode):
    # No docstring: BT.CPP's Step has no metadata in its model.

    @classmethod
    def provided_ports(cls):
        return [InputPort("seq", str), OutputPort("count", int)]

    def __init__(self, name, config):
        super().__init__(name, config)
        self.calls = 0  # k, never reset by a halt
        self.halts = 0

    def _next(self, how: str) -> NodeStatus:
        tokens = self.get_input("seq").split(";")
        status = _TOKENS[tokens[self.calls % len(tokens)].strip()]
        self._log(f"[step] {self.name} uid={self.uid} {how} k={self.calls} -> {status.name}")
        self.calls += 1
        self.set_output("count", self.calls)
        return status

    def on_start(self) -> NodeStatus:
        return self._next("onStart")

    def on_running(self) -> NodeStatus:
        return self._next("onRunning")

    def on_halted(self) -> None:
        self.halts += 1
        self._log(f"[step] {self.name} uid={self.uid} onHalted")

    def _log(self, line: str) -> None:
        """What BT.CPP's recording runner printed, into a list given as `services`."""
        if isinstance(self.services, list):
            self.services.append(line)


def step_factory() -> BehaviorTreeFactory:
    factory = BehaviorTreeFactory()
    factory.register_node_type(Step)
    return factory


def reference_tree(xml_text: str, clock=None, log: list[str] | None = None) -> Tree:
    factory = step_factory()
    tree = factory.create_tree_from_text(xml_text, clock=clock or ManualClock(), services=log)
    tree.root_blackboard["x"] = 0
    tree.root_blackboard["y"] = 0
    return tree


def tick_protocol(tree: Tree, max_ticks: int = 12, between=None) -> list[NodeStatus]:
    """Up to `max_ticks` tick_exactly_once() while RUNNING, then halt_tree()."""
    statuses = []
    for _ in range(max_ticks):
        statuses.append(tree.tick_exactly_once())
        if statuses[-1] is not NodeStatus.RUNNING:
            break
        if between is not None:
            between()
    tree.halt_tree()
    return statuses


# -- comparing XML as Groot2 reads it ---------------------------------------------------
def _element(e: ET.Element) -> tuple:
    return (e.tag, dict(e.attrib), [_element(c) for c in e])


def trees_of(xml_text: str) -> list[tuple]:
    """Every <BehaviorTree> with its nodes: tags, attributes, children in order."""
    root = ET.fromstring(xml_text)
    return [_element(e) for e in root if e.tag == "BehaviorTree"]


def models_of(xml_text: str) -> dict[str, tuple]:
    """ID -> (kind, {(direction, port name): (type, default)}); descriptions left out."""
    root = ET.fromstring(xml_text)
    (model,) = [e for e in root if e.tag == "TreeNodesModel"]
    models = {}
    for node in model:
        ports = {
            (p.tag, p.attrib["name"]): (p.attrib.get("type"), p.attrib.get("default"))
            for p in node
            if p.tag.endswith("_port")
        }
        models[node.attrib["ID"]] = (node.tag, ports)
    return models
