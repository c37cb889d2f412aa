"""SubTree: child blackboards, remapping, _autoremap, @root keys, includes (BT.CPP 4).

BT.CPP sources: src/blackboard.cpp (getEntry / createEntry with remapping and
autoremapping; keys starting with '_' are private), tests/gtest_subtree.cpp.
"""

from __future__ import annotations

import pytest

from clothbt.bt import (
    BehaviorTreeError,
    InputPort,
    NodeStatus,
    OutputPort,
    SyncActionNode,
    TreeLoadError,
)

SUCCESS = NodeStatus.SUCCESS
FAILURE = NodeStatus.FAILURE
RUNNING = NodeStatus.RUNNING
IDLE = NodeStatus.IDLE


class Copy(SyncActionNode):
    """out := in (strings)."""

    @classmethod
    def provided_ports(cls):
        return [InputPort("in", str), OutputPort("out", str)]

    def tick(self) -> NodeStatus:
        self.set_output("out", self.get_input("in"))
        return SUCCESS


@pytest.fixture
def said(factory):
    """Messages of `<Say message="..."/>` nodes, in tick order."""
    messages: list[str] = []

    def say(node):
        messages.append(node.get_input("message"))
        return SUCCESS

    factory.register_simple_action("Say", say, ports=[InputPort("message", str)])
    factory.register_node_type(Copy)
    return messages


def test_subtree_has_its_own_blackboard(make_tree, subtree_xml):
    tree = make_tree(
        '<Sequence><Script code="outer := 1"/><SubTree ID="Inner"/></Sequence>',
        subtree_xml("Inner", '<Script code="inner := 2"/>'),
    )
    assert tree.tick_once() is SUCCESS
    assert "inner" not in tree.root_blackboard
    assert tree.root_blackboard["outer"] == 1


def test_subtree_does_not_see_parent_keys_without_remapping(make_tree, subtree_xml):
    tree = make_tree(
        '<SubTree ID="Inner"/>', subtree_xml("Inner", '<ScriptCondition code="secret == 1"/>')
    )
    tree.root_blackboard["secret"] = 1
    with pytest.raises(BehaviorTreeError, match="secret"):  # unknown variable in the subtree
        tree.tick_once()


def test_subtree_port_remapping_in_and_out(make_tree, subtree_xml, said):
    # BT.CPP gtest_subtree.cpp SubTree.GoodRemapping
    tree = make_tree(
        "<Sequence>"
        "  <Script code=\"thoughts := 'hello'\"/>"
        '  <SubTree ID="CopySubtree" in_arg="{thoughts}" out_arg="{greetings}"/>'
        '  <Say message="{greetings}"/>'
        "</Sequence>",
        subtree_xml("CopySubtree", '<Copy in="{in_arg}" out="{out_arg}"/>'),
    )
    assert tree.tick_once() is SUCCESS
    assert said == ["hello"]
    assert tree.root_blackboard["greetings"] == "hello"


def test_subtree_missing_input_remapping_fails_at_tick(make_tree, subtree_xml, said):
    # BT.CPP gtest_subtree.cpp SubTree.BadRemapping: in_arg is not remapped
    tree = make_tree(
        '<SubTree ID="CopySubtree" out_arg="{greetings}"/>',
        subtree_xml("CopySubtree", '<Copy in="{in_arg}" out="{out_arg}"/>'),
    )
    with pytest.raises(BehaviorTreeError, match="in_arg"):
        tree.tick_once()


def test_subtree_script_writes_a_remapped_entry(make_tree, subtree_xml):
    # BT.CPP gtest_subtree.cpp SubTree.ScriptRemap
    tree = make_tree(
        '<Sequence><Script code="value := 0"/><SubTree ID="Sub" value="{value}"/></Sequence>',
        subtree_xml("Sub", '<Script code="value := 1"/>'),
    )
    tree.tick_once()
    assert tree.root_blackboard["value"] == 1


def test_subtree_literal_port_value(make_tree, subtree_xml, said):
    tree = make_tree(
        '<SubTree ID="Talk" param="World"/>', subtree_xml("Talk", '<Say message="{param}"/>')
    )
    assert tree.tick_once() is SUCCESS
    assert said == ["World"]


def test_subtree_remapping_with_equal_sign_uses_the_same_name(make_tree, subtree_xml, said):
    tree = make_tree(
        '<SubTree ID="Talk" param="{=}"/>', subtree_xml("Talk", '<Say message="{param}"/>')
    )
    tree.root_blackboard["param"] = "same name"
    assert tree.tick_once() is SUCCESS
    assert said == ["same name"]


def test_sibling_subtrees_read_the_current_parent_value(make_tree, subtree_xml, said):
    # BT.CPP gtest_subtree.cpp SubTree.SiblingPorts_Issue_72
    tree = make_tree(
        "<Sequence>"
        "  <Script code=\"myParam := 'hello'\"/>"
        '  <SubTree ID="Talk" param="{myParam}"/>'
        "  <Script code=\"myParam = 'world'\"/>"
        '  <SubTree ID="Talk" param="{myParam}"/>'
        "</Sequence>",
        subtree_xml("Talk", '<Say message="{param}"/>'),
    )
    assert tree.tick_once() is SUCCESS
    assert said == ["hello", "world"]


def test_subtree_autoremap_reads_and_writes_parent_keys(make_tree, subtree_xml, said):
    tree = make_tree(
        '<Sequence><Script code="param := \'auto\'"/><SubTree ID="Talk" _autoremap="true"/>'
        "</Sequence>",
        subtree_xml(
            "Talk", '<Sequence><Say message="{param}"/><Script code="reply := 7"/></Sequence>'
        ),
    )
    assert tree.tick_once() is SUCCESS
    assert said == ["auto"]
    assert tree.root_blackboard["reply"] == 7


def test_subtree_autoremap_keeps_underscore_keys_private(make_tree, subtree_xml):
    tree = make_tree(
        '<SubTree ID="Sub" _autoremap="true"/>',
        subtree_xml("Sub", '<Script code="_scratch := 1; public := 2"/>'),
    )
    assert tree.tick_once() is SUCCESS
    assert "_scratch" not in tree.root_blackboard
    assert tree.root_blackboard["public"] == 2


def test_subtree_autoremap_combined_with_explicit_ports(make_tree, subtree_xml, said):
    # BT.CPP gtest_subtree.cpp SubTree.SubtreePlusB
    tree = make_tree(
        "<Sequence>"
        "  <Script code=\"myParam := 'Hello World'; param3 := 'Auto remapped'\"/>"
        '  <SubTree ID="Sub" _autoremap="1" param1="{myParam}" param2="Straight Talking"/>'
        "</Sequence>",
        subtree_xml(
            "Sub",
            '<Sequence><Say message="{param1}"/><Say message="{param2}"/>'
            '<Say message="{param3}"/></Sequence>',
        ),
    )
    assert tree.tick_once() is SUCCESS
    assert said == ["Hello World", "Straight Talking", "Auto remapped"]


def test_nested_autoremapped_subtrees_reach_the_root(make_tree, subtree_xml, said):
    # BT.CPP gtest_subtree.cpp SubTree.SubtreeNav2_Issue563
    tree = make_tree(
        "<Sequence>"
        '  <SetBlackboard output_key="the_message" value="hello world"/>'
        '  <SubTree ID="Tree2" _autoremap="true"/>'
        '  <Say message="{reply}"/>'
        "</Sequence>",
        subtree_xml("Tree2", '<SubTree ID="Tree3" _autoremap="true"/>'),
        subtree_xml("Tree3", '<SubTree ID="Talker" _autoremap="true"/>'),
        subtree_xml(
            "Talker",
            '<Sequence><Say message="{the_message}"/><Script code="reply := \'done\'"/></Sequence>',
        ),
    )
    assert tree.tick_once() is SUCCESS
    assert said == ["hello world", "done"]


def test_subtree_autoremap_false_with_explicit_remap(make_tree, subtree_xml, rec):
    # BT.CPP gtest_subtree.cpp SubTree.SubtreeIssue592
    tree = make_tree(
        "<Sequence>"
        "  <Script code=\"variable := 'test'\"/>"
        "  <Script code=\"var := 'test'\"/>"
        '  <SubTree ID="Inner" _autoremap="false" variable="{var}"/>'
        '  <SubTree ID="Inner" _autoremap="true"/>'
        "</Sequence>",
        subtree_xml("Inner", '<Sequence><Act name="A" _skipIf="variable != \'test\'"/></Sequence>'),
    )
    assert tree.tick_once() is SUCCESS
    assert rec.ticks["A"] == 2


def test_at_key_names_the_root_blackboard_from_inside_a_subtree(make_tree, subtree_xml, said):
    tree = make_tree(
        '<SubTree ID="Isolated"/>',
        subtree_xml(
            "Isolated",
            '<Sequence><Copy in="{@shared}" out="{@result}"/><Say message="{@result}"/></Sequence>',
        ),
    )
    tree.root_blackboard["shared"] = "from root"
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["result"] == "from root"
    assert said == ["from root"]


def test_subtree_port_defaults_from_tree_nodes_model(make_tree, subtree_xml):
    # BT.CPP gtest_subtree.cpp SubTree.SubtreeModels
    model = (
        "<TreeNodesModel>"
        '  <SubTree ID="MySub">'
        '    <input_port name="in_value" default="42"/>'
        '    <input_port name="in_name"/>'
        '    <output_port name="out_result" default="{output}"/>'
        '    <output_port name="out_state"/>'
        "  </SubTree>"
        "</TreeNodesModel>"
    )
    tree = make_tree(
        "<Sequence>"
        "  <Script code=\"my_name := 'john'\"/>"
        '  <SubTree ID="MySub" in_name="{my_name}" out_state="{my_state}"/>'
        "  <ScriptCondition code=\"output == 69 &amp;&amp; my_state == 'ACTIVE'\"/>"
        "</Sequence>",
        model,
        subtree_xml(
            "MySub",
            "<Sequence><ScriptCondition code=\"in_name == 'john' &amp;&amp; in_value == 42\"/>"
            "<Script code=\"out_result := 69; out_state := 'ACTIVE'\"/></Sequence>",
        ),
    )
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["output"] == 69


def test_nodes_inside_subtrees_are_found_and_report_progress(make_tree, subtree_xml, tick_n):
    tree = make_tree(
        '<Sequence><SubTree ID="Work" name="job"/><Act name="after"/></Sequence>',
        subtree_xml("Work", '<Busy name="inner" ticks="1"/>'),
    )
    assert tick_n(tree, 1) == [RUNNING]
    inner = tree.find("inner")
    assert inner.status is RUNNING
    assert tree.find("job").status is RUNNING
    assert "inner" in inner.path
    assert inner in tree.nodes
    assert tick_n(tree, 1) == [SUCCESS]


def test_two_instances_of_one_subtree_are_independent(make_tree, subtree_xml, rec):
    tree = make_tree(
        '<Parallel><SubTree ID="Work" name="first"/><SubTree ID="Work" name="second"/></Parallel>',
        subtree_xml("Work", '<Busy name="inner" ticks="1"/>'),
    )
    assert tree.tick_exactly_once() is RUNNING
    inners = tree.find_all("inner")
    assert len(inners) == 2
    assert inners[0].path != inners[1].path
    assert all(node.status is RUNNING for node in inners)
    assert rec.starts["inner"] == 2
    assert tree.tick_exactly_once() is SUCCESS


def test_halting_a_subtree_halts_its_running_node(make_tree, subtree_xml, rec):
    tree = make_tree(
        '<SubTree ID="Work" _onHalted="halted := true"/>',
        subtree_xml("Work", '<Sequence><Busy name="inner" ticks="9"/></Sequence>'),
    )
    tree.tick_once()
    tree.halt_tree()
    assert rec.halts["inner"] == 1
    assert tree.find("inner").status is IDLE
    # the SubTree node's own scripts run on the parent's blackboard
    assert tree.root_blackboard["halted"] is True


def test_create_tree_by_id_after_registering_text(factory, xml_of, subtree_xml):
    factory.register_behavior_tree_from_text(
        '<root BTCPP_format="4">'
        + subtree_xml("Alpha", '<Script code="who := 1"/>')
        + subtree_xml("Beta", '<Sequence><SubTree ID="Alpha" _autoremap="true"/>'
                      '<Script code="who += 10"/></Sequence>')
        + "</root>"
    )  # fmt: skip
    tree = factory.create_tree("Beta")
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["who"] == 11


def test_main_tree_to_execute_picks_the_main_tree(factory):
    tree = factory.create_tree_from_text(
        '<root BTCPP_format="4" main_tree_to_execute="B">'
        '<BehaviorTree ID="A"><AlwaysFailure/></BehaviorTree>'
        '<BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>'
    )
    assert tree.tick_once() is SUCCESS


def test_include_path_is_relative_to_the_including_file(factory, tmp_path):
    (tmp_path / "parts").mkdir()
    (tmp_path / "parts" / "sub.xml").write_text(
        '<root BTCPP_format="4"><BehaviorTree ID="Sub">'
        '<Script code="from_include := 5"/></BehaviorTree></root>'
    )
    main = tmp_path / "main.xml"
    main.write_text(
        '<root BTCPP_format="4" main_tree_to_execute="Main">'
        '<include path="parts/sub.xml"/>'
        '<BehaviorTree ID="Main"><SubTree ID="Sub" _autoremap="true"/></BehaviorTree></root>'
    )
    tree = factory.create_tree_from_file(main)
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["from_include"] == 5


def test_register_behavior_tree_from_file(factory, tmp_path):
    path = tmp_path / "trees.xml"
    path.write_text(
        '<root BTCPP_format="4"><BehaviorTree ID="FromFile"><AlwaysFailure/></BehaviorTree></root>'
    )
    factory.register_behavior_tree_from_file(path)
    assert factory.create_tree("FromFile").tick_once() is FAILURE


def test_exception_inside_a_subtree_names_the_full_path(make_tree, subtree_xml):
    from clothbt.bt import NodeTickError

    tree = make_tree(
        '<Sequence><SubTree ID="Outer" name="outer"/></Sequence>',
        subtree_xml("Outer", '<SubTree ID="Inner" name="inner_call"/>'),
        subtree_xml("Inner", '<Boom name="exploder"/>'),
    )
    with pytest.raises(NodeTickError) as info:
        tree.tick_once()
    path = tree.find("exploder").path
    assert path in str(info.value)
    assert "exploder" in path
    assert tree.find(path) is tree.find("exploder")


def test_subtree_literal_is_converted_by_the_typed_port_inside(factory, xml_of, subtree_xml, clock):
    # BT.CPP gtest_ports.cpp PortTest.SubtreeStringInput_Issue489
    received = []

    def record(node):
        received.append(node.get_input("states"))
        return SUCCESS

    factory.register_simple_action("TakeStates", record, ports=[InputPort("states", list[float])])
    tree = factory.create_tree_from_text(
        xml_of(
            '<SubTree ID="Sub" states="3;7"/>',
            subtree_xml("Sub", '<TakeStates states="{states}"/>'),
        ),
        clock=clock,
    )
    assert tree.tick_once() is SUCCESS
    assert received == [[3.0, 7.0]]


def test_wake_up_signals_cross_subtree_boundaries(make_tree, subtree_xml, tick_n):
    body = '<AsyncSequence><Act name="a"/><Act name="b"/><Act name="c"/></AsyncSequence>'
    tree = make_tree('<SubTree ID="Steps"/>', subtree_xml("Steps", body))
    assert tick_n(tree, 3) == [RUNNING, RUNNING, SUCCESS]
    assert tree.tick_once() is SUCCESS


def test_subtree_port_remapped_to_a_root_key(make_tree, subtree_xml, said):
    tree = make_tree(
        '<Sequence><SubTree ID="Mid"/></Sequence>',
        subtree_xml("Mid", '<SubTree ID="Leaf" text="{@banner}"/>'),
        subtree_xml("Leaf", '<Say message="{text}"/>'),
    )
    tree.root_blackboard["banner"] = "from the root"
    assert tree.tick_once() is SUCCESS
    assert said == ["from the root"]


# ------------------------------------------------- literals kept as numbers (BT.CPP 4.9.1+)
def test_subtree_literals_are_kept_as_numbers(make_tree, subtree_xml):
    # BT.CPP 4.10 xml_parsing.cpp recursivelyCreateSubtree: a literal that is a whole
    # integer is stored as an int, one that parses as a real as a double, else as text
    # (traces hand-T3 and hand-T4: sx="5" then `sy := sx + 1` gives 6).
    tree = make_tree(
        '<SubTree ID="Sub" i="5" n="-12" d="2.5" e="1e3" t="5 apples" p="+5" out="{out}"/>',
        subtree_xml("Sub", '<Script code="out := i + n + d * 2 + e"/>'),
    )
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["out"] == 5 - 12 + 5.0 + 1000.0
    sub = tree.find("Sub").subtree_blackboard
    assert [type(sub[k]) for k in ("i", "n", "d", "e", "t", "p")] == [
        int, int, float, float, str, str
    ]  # fmt: skip


def test_a_subtree_literal_stays_in_the_subtree_with_autoremap(make_tree, subtree_xml):
    # BT.CPP: "constant string: just set that constant value into the BB. IMPORTANT: this
    # must not be autoremapped!!!"
    tree = make_tree(
        '<SubTree ID="Sub" _autoremap="true" level="3"/>',
        subtree_xml("Sub", '<Script code="copied := level"/>'),
    )
    tree.root_blackboard["level"] = 7
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["level"] == 7  # not overwritten by the literal
    assert tree.root_blackboard["copied"] == 3  # the write went through autoremapping


def test_an_int_literal_read_by_a_float_port_is_a_load_error(factory, xml_of, subtree_xml):
    # What made trees/deformation_control.xml fail in BT.CPP 4.10: "the port [rigidity] was
    # initially created with type [int] and, later type [double] was used somewhere else".
    factory.register_simple_action(
        "TakesLength", lambda node: SUCCESS, ports=[InputPort("length", float)]
    )
    xml = xml_of(
        '<SubTree ID="Sub" rigidity="0"/>',
        subtree_xml("Sub", '<TakesLength length="{rigidity}"/>'),
    )
    with pytest.raises(TreeLoadError) as info:
        factory.create_tree_from_text(xml)
    message = str(info.value)
    assert "'rigidity' was typed int by the SubTree literal rigidity=\"0\" (line 3)" in message
    assert "port 'length' of node 'TakesLength' (line 6) of type float" in message
    assert "0.0, not 0" in message
    assert info.value.line == 6
    factory.create_tree_from_text(xml.replace('rigidity="0"', 'rigidity="0.0"'))


def test_a_literal_whose_number_kind_contradicts_the_model_is_a_load_error(make_tree, subtree_xml):
    model = (
        '<TreeNodesModel><SubTree ID="Sub">'
        '<input_port name="rigidity" type="double"/><input_port name="count" type="int"/>'
        "</SubTree></TreeNodesModel>"
    )
    body = subtree_xml("Sub", "<AlwaysSuccess/>")
    with pytest.raises(TreeLoadError, match=r"port 'rigidity' is declared float .*; write 0\.0"):
        make_tree('<SubTree ID="Sub" rigidity="0" count="2"/>', model, body)
    with pytest.raises(TreeLoadError, match=r"'count' is declared int .* a whole number"):
        make_tree('<SubTree ID="Sub" rigidity="0.5" count="2.0"/>', model, body)
    assert make_tree('<SubTree ID="Sub" rigidity="0.5" count="2"/>', model, body).tick_once()


def test_a_mandatory_model_port_must_be_set(make_tree, subtree_xml):
    # BT.CPP: "In the <TreeNodesModel> the <Subtree ID="Sub"> is defining a mandatory port
    # called [goal], but you are not remapping it" (not checked with _autoremap).
    model = '<TreeNodesModel><SubTree ID="Sub"><input_port name="goal"/></SubTree></TreeNodesModel>'
    body = subtree_xml("Sub", "<AlwaysSuccess/>")
    with pytest.raises(TreeLoadError, match="declares the port 'goal' without a default"):
        make_tree('<SubTree ID="Sub"/>', model, body)
    assert make_tree('<SubTree ID="Sub" goal="{g}"/>', model, body).tick_once() is SUCCESS
    assert make_tree('<SubTree ID="Sub" _autoremap="1"/>', model, body).tick_once() is SUCCESS
