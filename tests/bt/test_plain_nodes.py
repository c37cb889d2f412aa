"""The builder's fast path (clothbt/bt/_plain_nodes.py) sets the attributes of
TreeNode.__init__ (ControlNode's) itself instead of calling it, and makes the node's
NodeConfig only when it is asked for: the nodes it makes must be the nodes the calls make,
for every plain built-in and for user classes without, with their own __init__, or with
their own __new__ (called as they are)."""

from __future__ import annotations

import pytest

from clothbt.bt import BehaviorTreeFactory, ManualClock, NodeStatus, SyncActionNode
from clothbt.bt._config import NodeConfig
from clothbt.bt._plain_nodes import plain_entries

_UNSET = object()


class Plain(SyncActionNode):
    def tick(self) -> NodeStatus:
        return NodeStatus.SUCCESS


class WithInit(SyncActionNode):
    def __init__(self, name, config):
        super().__init__(name, config)
        self.extra = [name]

    def tick(self) -> NodeStatus:
        return NodeStatus.SUCCESS


class WithNew(SyncActionNode):
    def __new__(cls, *args, **kwargs):
        node = super().__new__(cls)
        node.extra = ["WithNew"]
        return node

    def tick(self) -> NodeStatus:
        return NodeStatus.SUCCESS


def factory() -> BehaviorTreeFactory:
    f = BehaviorTreeFactory()
    for node_class in (Plain, WithInit, WithNew):
        f.register_node_type(node_class)
    f.register_simple_action("Simple", lambda node: NodeStatus.SUCCESS)
    return f


def element_for(node_id: str, low: int, high: int | None) -> str:
    children = "<AlwaysSuccess/>" * max(low, 1 if high is None else min(high, 2))
    return f"<{node_id}>{children}</{node_id}>" if children else f"<{node_id}/>"


def reference(node):
    """The node the class call makes from the same config (children not attached)."""
    return type(node)(node.name, node.config)


def own_attributes(node) -> dict:
    # What a fast-path node keeps to make its config from (the config is compared).
    attributes = {k: v for k, v in vars(node).items() if not k.startswith("_config_")}
    for attached in ("children", "child"):  # filled in by the builder afterwards
        if attached in attributes:
            attributes[attached] = "attached"
    return attributes


def test_every_plain_built_in_and_user_node_is_made_as_its_class_makes_it():
    f = factory()
    entries = plain_entries(f._manifests)
    expected = {"Sequence", "Inverter", "AlwaysSuccess", "Plain", "WithInit", "WithNew", "Simple"}
    assert expected <= set(entries)
    body = "".join(element_for(node_id, e[3], e[4]) for node_id, e in sorted(entries.items()))
    tree = f.create_tree_from_text(
        f'<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence>{body}</Sequence>'
        "</BehaviorTree></root>", clock=ManualClock(),
    )  # fmt: skip
    lazy = [node for node in tree.nodes if "config" not in vars(node)]  # none asked for yet
    built = {node.registration_id for node in tree.nodes}
    assert set(entries) <= built
    assert {node.registration_id for node in lazy} >= {"Sequence", "AlwaysSuccess", "Plain"}
    for node in tree.nodes:
        assert own_attributes(node) == own_attributes(reference(node)), node.registration_id
    assert all(vars(node)["config"] is node.config for node in lazy)  # made once, then kept


def test_a_config_made_when_asked_is_the_one_the_builder_would_make():
    f = factory()
    xml = (
        '<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence name="top">'
        "<Sequence><Inverter><AlwaysFailure/></Inverter><Plain/></Sequence>"
        '<Sequence><Plain/><Plain/><Plain name="named"/></Sequence>'
        "</Sequence></BehaviorTree></root>"
    )
    lazy_tree = f.create_tree_from_text(xml, clock=ManualClock())
    # Asked for in reverse order: a child's config makes its parents' first.
    configs = [node.config for node in reversed(lazy_tree.nodes)][::-1]
    f._plain_nodes.clear()  # no fast path: every node through _build_node and NodeConfig()
    slow_tree = f.create_tree_from_text(xml, clock=ManualClock())
    assert [type(n) for n in slow_tree.nodes] == [type(n) for n in lazy_tree.nodes]
    for config, node in zip(configs, slow_tree.nodes, strict=True):
        made = node.config
        assert (config.path, config.uid, config.line, config.file, config.registration_id) == (
            made.path, made.uid, made.line, made.file, made.registration_id)  # fmt: skip
        assert config.blackboard is lazy_tree.root_blackboard
        assert config.context is lazy_tree.nodes[0].config.context
        assert config.document is lazy_tree.nodes[0].config.document
        assert dict(config.attributes) == dict(made.attributes)
        assert (dict(config.inputs), dict(config.outputs), config.conditions) == ({}, {}, None)


def test_a_fast_path_config_has_every_attribute_of_one_made_by_nodeconfig():
    f = factory()
    tree = f.create_tree_from_text(
        '<root BTCPP_format="4"><BehaviorTree ID="Main">'
        '<Sequence name="top"><Inverter><AlwaysFailure/></Inverter><Plain/></Sequence>'
        "</BehaviorTree></root>", clock=ManualClock(),
    )  # fmt: skip
    _, inverter, failure, plain = tree.nodes
    for node in (inverter, failure, plain):  # made by the fast path
        config = node.config
        made = NodeConfig(config.blackboard, config.manifest, config.context, None,
                          config.uid, config.document, config.inputs, config.outputs,
                          config._parent, config._index, config._name, config.element)  # fmt: skip
        for slot in NodeConfig.__slots__:
            assert getattr(config, slot, _UNSET) is getattr(made, slot, _UNSET), slot
    assert [n.path for n in tree.nodes] == [
        "Main/top", "Main/top/Inverter", "Main/top/Inverter/AlwaysFailure", "Main/top/Plain",
    ]  # fmt: skip
    assert [n.uid for n in tree.nodes] == [1, 2, 3, 4]
    assert tree.tick_exactly_once() is NodeStatus.SUCCESS


@pytest.mark.parametrize("node_id", ["WithInit", "WithNew"])
def test_an_own_init_or_new_is_called(node_id):
    tree = factory().create_tree_from_text(
        f'<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence><{node_id}/></Sequence>'
        "</BehaviorTree></root>", clock=ManualClock(),
    )  # fmt: skip
    node = tree.nodes[1]
    assert node.registration_id == node_id
    assert getattr(node, "extra", [node_id]) == [node_id]
    assert tree.tick_exactly_once() is NodeStatus.SUCCESS
