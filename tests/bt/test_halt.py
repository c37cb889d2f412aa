"""Halting: every RUNNING node is halted exactly once, and only RUNNING nodes (BT.CPP 4).

BT.CPP src/control_node.cpp haltChild()/resetChildren(): a child is haltNode()-ed only if
RUNNING, then reset to IDLE; StatefulActionNode::halt() calls onHalted() only if RUNNING.
Tree::haltTree() halts the root, then calls haltNode() on every node once more (a no-op
for halt(), but each node's _onHalted script runs again).
"""

from __future__ import annotations

from clothbt.bt import NodeStatus, StatefulActionNode

SUCCESS = NodeStatus.SUCCESS
FAILURE = NodeStatus.FAILURE
RUNNING = NodeStatus.RUNNING
IDLE = NodeStatus.IDLE


def test_halt_tree_halts_every_running_node_exactly_once(make_tree, rec):
    tree = make_tree(
        '<Parallel name="par">'
        '  <Busy name="a" ticks="9"/>'
        '  <Sequence name="seq"><Act name="s0"/><Busy name="b" ticks="9"/></Sequence>'
        '  <Inverter name="inv"><Busy name="c" ticks="9"/></Inverter>'
        '  <Busy name="quick" ticks="0"/>'
        "</Parallel>"
    )
    assert tree.tick_exactly_once() is RUNNING
    tree.halt_tree()
    assert rec.halts == {"a": 1, "b": 1, "c": 1}
    assert all(node.status is IDLE for node in tree.nodes)
    tree.halt_tree()  # nothing is running any more
    assert rec.halts == {"a": 1, "b": 1, "c": 1}


def test_halt_tree_on_an_idle_tree_halts_nothing(make_tree, rec):
    tree = make_tree('<Sequence><Busy name="a"/></Sequence>')
    tree.halt_tree()
    assert sum(rec.halts.values()) == 0


def test_completed_node_is_not_halted(make_tree, rec, tick_n):
    tree = make_tree('<Sequence><Busy name="a" ticks="1"/><Busy name="b" ticks="9"/></Sequence>')
    tick_n(tree, 3)
    tree.halt_tree()
    assert rec.halts == {"b": 1}


def test_tree_restarts_from_scratch_after_halt(make_tree, rec, tick_n):
    tree = make_tree('<Sequence><Busy name="a" ticks="1"/><Busy name="b" ticks="9"/></Sequence>')
    tick_n(tree, 3)  # a done, b running
    tree.halt_tree()
    assert tree.tick_exactly_once() is RUNNING
    assert rec.starts == {"a": 2, "b": 1}
    assert tree.find("a").status is RUNNING


def test_sequence_failure_halts_nothing_when_no_sibling_runs(make_tree, rec):
    tree = make_tree(
        '<Sequence><Busy name="a" ticks="0"/><Act name="f" result="FAILURE"/></Sequence>'
    )
    assert tree.tick_once() is FAILURE
    assert sum(rec.halts.values()) == 0


def test_parallel_failure_halts_each_running_sibling_once(make_tree, rec):
    tree = make_tree(
        '<Parallel success_count="1"><Busy name="a" ticks="9"/><Busy name="b" ticks="9"/>'
        '<Act name="done" result="FAILURE"/></Parallel>'
    )
    # failure_count defaults to 1: the first tick fails and halts both running Busy nodes
    assert tree.tick_exactly_once() is FAILURE
    assert rec.halts == {"a": 1, "b": 1}
    tree.halt_tree()
    assert rec.halts == {"a": 1, "b": 1}


def test_timeout_halts_its_child_once_and_not_again_on_halt_tree(make_tree, clock, rec):
    tree = make_tree('<Timeout msec="10"><Busy name="b" ticks="9"/></Timeout>')
    tree.tick_exactly_once()
    clock.advance(0.02)
    assert tree.tick_exactly_once() is FAILURE
    tree.halt_tree()
    assert rec.halts == {"b": 1}


def test_reactive_fallback_halts_running_child_once_per_interruption(make_tree, rec):
    tree = make_tree(
        '<ReactiveFallback><Check name="c" result="{c}"/><Busy name="b" ticks="99"/>'
        "</ReactiveFallback>"
    )
    for flip in [FAILURE, SUCCESS, FAILURE, SUCCESS]:
        tree.root_blackboard["c"] = flip
        tree.tick_exactly_once()
    assert rec.halts["b"] == 2
    assert rec.starts["b"] == 2


def test_halt_tree_runs_on_halted_scripts_as_bt_cpp_does(make_tree):
    # BT.CPP Tree::haltTree(): rootNode()->haltNode() (the Sequence's script, and b's, which
    # was RUNNING), then haltNode() on every node (root included): the root's script runs
    # twice, b's twice; on_halted() of b itself runs once (only while RUNNING).
    tree = make_tree(
        '<Sequence _onHalted="seq := seq + 1">'
        '  <Busy name="b" ticks="9" _onHalted="b := b + 1"/>'
        "</Sequence>"
    )
    tree.root_blackboard["seq"] = 0
    tree.root_blackboard["b"] = 0
    tree.tick_once()
    tree.halt_tree()
    assert (tree.root_blackboard["seq"], tree.root_blackboard["b"]) == (2, 2)


def test_halting_an_async_sequence_resets_its_position(make_tree, rec):
    tree = make_tree('<AsyncSequence><Act name="a"/><Busy name="b" ticks="9"/></AsyncSequence>')
    tree.tick_exactly_once()  # a done, yielded
    tree.tick_exactly_once()  # b running
    tree.halt_tree()
    tree.tick_exactly_once()
    assert rec.ticks["a"] == 2


def test_halted_node_status_is_idle_and_on_halted_sees_the_node_name(factory, xml_of, clock):
    halted_names = []

    class Named(StatefulActionNode):
        def on_start(self):
            return RUNNING

        def on_running(self):
            return RUNNING

        def on_halted(self):
            halted_names.append((self.name, self.status))

    factory.register_node_type(Named)
    tree = factory.create_tree_from_text(
        xml_of('<Sequence><Named name="first"/></Sequence>'), clock=clock
    )
    tree.tick_once()
    tree.halt_tree()
    # on_halted is called while the node is still RUNNING, then it is reset to IDLE
    assert halted_names == [("first", RUNNING)]
    assert tree.find("first").status is IDLE


def test_halted_timeout_restarts_its_timer(make_tree, clock, rec):
    tree = make_tree(
        '<ReactiveSequence><Check name="c" result="{c}"/>'
        '<Timeout msec="100"><Busy name="b" ticks="99"/></Timeout></ReactiveSequence>'
    )
    tree.root_blackboard["c"] = SUCCESS
    assert tree.tick_exactly_once() is RUNNING
    clock.advance(0.08)
    tree.root_blackboard["c"] = FAILURE
    assert tree.tick_exactly_once() is FAILURE  # halts the Timeout and its child
    tree.root_blackboard["c"] = SUCCESS
    assert tree.tick_exactly_once() is RUNNING  # a new 100 ms window starts at 0.08 s
    clock.advance(0.05)
    assert tree.tick_exactly_once() is RUNNING  # 0.13 s: the old window would have expired
    assert rec.halts["b"] == 1
    assert rec.starts["b"] == 2


def test_halted_parallel_forgets_completed_children(make_tree, rec, tick_n):
    tree = make_tree('<Parallel><Busy name="a" ticks="1"/><Busy name="b" ticks="5"/></Parallel>')
    tick_n(tree, 2)  # a completed, b running
    tree.halt_tree()
    assert rec.halts == {"b": 1}
    tree.tick_exactly_once()
    assert rec.starts == {"a": 2, "b": 2}


def test_halted_repeat_and_retry_restart_their_counters(make_tree, rec, tick_n):
    tree = make_tree(
        "<Parallel>"
        '  <Repeat num_cycles="3"><Busy name="r" ticks="1"/></Repeat>'
        '  <RetryUntilSuccessful num_attempts="3"><Busy name="t" ticks="1" result="FAILURE"/>'
        "  </RetryUntilSuccessful>"
        "</Parallel>"
    )
    for _ in range(3):  # two cycles / attempts done, the third running
        tree.tick_exactly_once()
    tree.halt_tree()
    rec.clear()
    # after the halt both need all three cycles / attempts again (4 ticks, not 2)
    assert tick_n(tree, 4) == [RUNNING, RUNNING, RUNNING, FAILURE]
    assert rec.starts == {"r": 3, "t": 3}


def test_halted_if_then_else_reevaluates_its_condition(make_tree, rec):
    tree = make_tree(
        '<IfThenElse><Check name="c" result="{c}"/><Busy name="then" ticks="9"/>'
        '<Busy name="else" ticks="9"/></IfThenElse>'
    )
    tree.root_blackboard["c"] = SUCCESS
    tree.tick_exactly_once()
    tree.halt_tree()
    tree.root_blackboard["c"] = FAILURE
    assert tree.tick_exactly_once() is RUNNING
    assert rec.halts == {"then": 1}
    assert tree.find("else").status is RUNNING


def test_halt_tree_reaches_running_nodes_inside_subtrees_once(make_tree, subtree_xml, rec):
    tree = make_tree(
        '<ReactiveSequence><Check name="ok"/><SubTree ID="Work" _autoremap="true"/>'
        "</ReactiveSequence>",
        subtree_xml(
            "Work",
            '<Parallel><Busy name="p1" ticks="9"/><SubTree ID="Deeper"/></Parallel>',
        ),
        subtree_xml("Deeper", '<Timeout msec="1000"><Busy name="p2" ticks="9"/></Timeout>'),
    )
    assert tree.tick_exactly_once() is RUNNING
    tree.halt_tree()
    assert rec.halts == {"p1": 1, "p2": 1}
    assert all(node.status is IDLE for node in tree.nodes)
