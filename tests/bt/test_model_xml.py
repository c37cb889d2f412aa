"""TreeNodesModel: written as BT.CPP 4.10 writes it for Groot2, read back for SubTree models."""

from __future__ import annotations

from clothbt.bt import (
    BehaviorTreeFactory,
    BidirectionalPort,
    InputPort,
    ManualClock,
    NodeStatus,
    OutputPort,
    PortDirection,
    StatefulActionNode,
    SyncActionNode,
)
from clothbt.bt._model_xml import read_tree_nodes_model
from clothbt.bt._xml import parse_xml


class MoveBy(StatefulActionNode):
    """Move the base by dx metres."""

    @classmethod
    def provided_ports(cls):
        return [
            InputPort("dx", float, default=0.1, description="metres"),
            OutputPort("done", bool, description="set when the move ended"),
        ]

    def on_start(self):
        return NodeStatus.SUCCESS

    def on_running(self):
        return NodeStatus.SUCCESS


class Typed(SyncActionNode):
    @classmethod
    def provided_ports(cls):
        return [
            InputPort("n", int),
            InputPort("label", str, "a <b>"),
            InputPort("xs", list[float]),
            InputPort("ids", list[int]),
            InputPort("words", list[str]),
            InputPort("status", NodeStatus, NodeStatus.FAILURE),
            BidirectionalPort("anything"),
        ]

    def tick(self):
        return NodeStatus.SUCCESS


def test_model_lists_user_nodes_with_ports_and_round_trips():
    factory = BehaviorTreeFactory()
    factory.register_node_type(MoveBy)
    xml = factory.tree_nodes_model_xml()
    assert "Sequence" not in xml and "SubTree" not in xml  # BT.CPP leaves built-ins out
    (model,) = read_tree_nodes_model(parse_xml(xml).children[0], None)
    assert model.id == "MoveBy" and model.type.value == "Action"
    assert model.description == "Move the base by dx metres."
    dx, done = model.ports["dx"], model.ports["done"]
    assert (dx.direction, dx.type, dx.default, dx.description) == (
        PortDirection.INPUT, float, "0.1", "metres",
    )  # fmt: skip
    assert done.direction is PortDirection.OUTPUT and done.type is bool


def test_model_is_written_as_bt_cpp_writes_it():
    factory = BehaviorTreeFactory()
    factory.register_node_type(MoveBy)
    factory.register_node_type(Typed)
    assert factory.tree_nodes_model_xml() == (
        '<root BTCPP_format="4">\n'
        "    <TreeNodesModel>\n"
        '        <Action ID="MoveBy">\n'
        '            <input_port name="dx" type="double" default="0.1">metres</input_port>\n'
        '            <output_port name="done" type="bool">set when the move ended</output_port>\n'
        "            <MetadataFields>\n"
        '                <Metadata description="Move the base by dx metres."/>\n'
        "            </MetadataFields>\n"
        "        </Action>\n"
        '        <Action ID="Typed">\n'
        '            <input_port name="n" type="int"/>\n'
        '            <input_port name="label" type="std::string" default="a &lt;b&gt;"/>\n'
        '            <input_port name="xs" type="std::vector&lt;double&gt;"/>\n'
        '            <input_port name="ids" type="std::vector&lt;int&gt;"/>\n'
        '            <input_port name="words" type="std::vector&lt;std::string&gt;"/>\n'
        '            <input_port name="status" type="BT::NodeStatus" default="FAILURE"/>\n'
        '            <inout_port name="anything" type="BT::AnyTypeAllowed"/>\n'
        "        </Action>\n"
        "    </TreeNodesModel>\n"
        "</root>\n"
    )


def test_builtins_on_request_with_bt_cpp_types_and_the_subtree_model():
    everything = BehaviorTreeFactory().tree_nodes_model_xml(include_builtin=True)
    assert '<input_port name="success_count" type="int" default="-1">' in everything
    assert '<input_port name="delay_msec" type="unsigned int">' in everything
    assert '<input_port name="code" type="BT::AnyTypeAllowed">' in everything  # ScriptCondition
    assert '<input_port name="entry" type="BT::Any">' in everything
    assert (
        '<SubTree ID="SubTree">\n            <input_port name="_autoremap" type="bool"'
        ' default="false">' in everything
    )
    assert '<Control ID="Sequence"/>' in everything  # built-ins carry no metadata
    models = read_tree_nodes_model(parse_xml(everything).children[0], None)
    by_id = {m.id: m for m in models}
    assert by_id["LoopDouble"].ports["value"].type is float
    assert by_id["Precondition"].ports["if"].type is str
    assert "_autoremap" not in by_id["SubTree"].ports


def test_model_type_names_read_back_as_python_types():
    factory = BehaviorTreeFactory()
    factory.register_node_type(Typed)
    (model,) = read_tree_nodes_model(parse_xml(factory.tree_nodes_model_xml()).children[0], None)
    types = {name: port.type for name, port in model.ports.items()}
    assert types == {
        "n": int, "label": str, "xs": list[float], "ids": list[int], "words": list[str],
        "status": NodeStatus, "anything": None,
    }  # fmt: skip


def test_subtree_model_defaults_and_types_apply():
    xml = """
    <root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main">
        <Sequence>
          <SubTree ID="Count" target="{out}"/>
          <SubTree ID="Count" name="second" start="10" target="{out2}"/>
        </Sequence>
      </BehaviorTree>
      <BehaviorTree ID="Count">
        <Script code="target := start + 1"/>
      </BehaviorTree>
      <TreeNodesModel>
        <SubTree ID="Count">
          <input_port name="start" type="int" default="1"/>
          <output_port name="target" type="int"/>
        </SubTree>
      </TreeNodesModel>
    </root>"""
    tree = BehaviorTreeFactory().create_tree_from_text(xml, clock=ManualClock())
    assert tree.tick_once() is NodeStatus.SUCCESS
    assert tree.root_blackboard["out"] == 2  # default "1" converted to int
    assert tree.root_blackboard["out2"] == 11
