"""The fast tick paths keep BT.CPP's observable statuses, and hooks still see every tick.

The busiest controls inline their children's execute_tick() (TreeNode._plain), and a
Sequence in a new activation sets a child that moved on IDLE at once instead of SUCCESS
then IDLE (nothing can look in between). These tests pin what must not change: the
statuses left after a tick, the transitions an observer records, and a per-node tick
entry (the seam a breakpoint hook uses).
"""

from __future__ import annotations

import pytest

from clothbt.bt import NodeStatus

SUCCESS = NodeStatus.SUCCESS
FAILURE = NodeStatus.FAILURE
RUNNING = NodeStatus.RUNNING
IDLE = NodeStatus.IDLE


@pytest.mark.parametrize("observed", [False, True])
def test_children_that_succeeded_before_a_running_one_show_success(make_tree, statuses,
                                                                     observed):  # fmt: skip
    # BT.CPP SequenceNode: the children ticked keep SUCCESS until the Sequence completes.
    tree = make_tree(
        '<Sequence><Act name="a"/><Sequence name="inner"><Act name="b"/></Sequence>'
        '<Busy name="c" ticks="2"/><Act name="d"/></Sequence>'
    )
    seen = []
    if observed:
        tree.subscribe(lambda t, node, prev, new: seen.append((node.name, new)))
    assert tree.tick_exactly_once() is RUNNING
    assert statuses(tree, ["a", "inner", "b", "c", "d"]) == {
        "a": SUCCESS, "inner": SUCCESS, "b": IDLE, "c": RUNNING, "d": IDLE
    }  # fmt: skip
    assert tree.tick_exactly_once() is RUNNING
    assert tree.tick_exactly_once() is SUCCESS
    assert statuses(tree, ["a", "inner", "c", "d"]) == dict.fromkeys(["a", "inner", "c", "d"], IDLE)
    if observed:
        assert ("a", SUCCESS) in seen and ("a", IDLE) in seen and ("d", SUCCESS) in seen


def test_a_sequence_ticked_through_leaves_every_child_idle(make_tree, statuses):
    tree = make_tree('<Sequence><Act name="a"/><Act name="b" result="FAILURE"/><Act name="c"/>'
                     "</Sequence>")  # fmt: skip
    assert tree.tick_exactly_once() is FAILURE
    assert statuses(tree, ["a", "b", "c"]) == dict.fromkeys("abc", IDLE)


def test_a_reactive_sequence_halts_its_other_children(make_tree, statuses):
    # BT.CPP ReactiveSequence: when a child is RUNNING, haltChild(i) for every other child.
    tree = make_tree('<ReactiveSequence><Act name="a"/><Check name="b"/><Busy name="c" ticks="3"/>'
                     "</ReactiveSequence>")  # fmt: skip
    assert tree.tick_exactly_once() is RUNNING
    assert statuses(tree, ["a", "b", "c"]) == {"a": IDLE, "b": IDLE, "c": RUNNING}


def test_a_tick_entry_hook_sees_every_tick_of_its_node(make_tree, rec):
    tree = make_tree('<Sequence><Act name="a"/><Act name="b"/></Sequence>')
    node = tree.find("b")
    calls = []

    def hook() -> NodeStatus:
        calls.append(node.name)
        return node._execute_tick_full()

    node._set_tick_entry(hook)
    assert not node._plain
    for _ in range(3):
        assert tree.tick_exactly_once() is SUCCESS
    assert calls == ["b"] * 3 and rec.ticks["b"] == 3
    node._set_tick_entry(None)
    assert node._plain and "execute_tick" not in vars(node)
    tree.tick_exactly_once()
    assert calls == ["b"] * 3 and rec.ticks["b"] == 4


@pytest.mark.parametrize("name", ["a", "b", "inner"])
def test_an_instance_tick_wrapper_is_called_by_the_inlined_loops(make_tree, name):
    # clothbt.groot2's breakpoints give a node its own `tick` (the class's, wrapped).
    tree = make_tree(
        '<ReactiveSequence><Act name="a"/><Sequence name="inner"><Busy name="b" ticks="1"/>'
        "</Sequence></ReactiveSequence>"
    )
    node = tree.find(name)
    calls = []
    real = type(node).tick.__get__(node)

    def wrapped() -> NodeStatus:
        calls.append(node.name)
        return real()

    node.tick = wrapped
    assert tree.tick_exactly_once() is RUNNING
    assert tree.tick_exactly_once() is SUCCESS
    assert calls == [name, name]
    del node.tick
    tree.tick_exactly_once()
    assert calls == [name, name]
