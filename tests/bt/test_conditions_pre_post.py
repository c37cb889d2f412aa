"""Pre- and post-condition attributes and SKIPPED propagation (BT.CPP 4).

BT.CPP src/tree_node.cpp: checkPreConditions() evaluates _failureIf, _successIf, _skipIf,
_while (in that order) only while the node is IDLE (or SKIPPED); a RUNNING node checks only
_while, and halts itself when it turns false. A precondition's status replaces tick().
checkPostConditions() runs for every completed status (also one set by a precondition):
_onSuccess or _onFailure, then _post. _onHalted runs in haltNode() after halt(). A SKIPPED
node keeps its IDLE status (tests/gtest_preconditions.cpp, gtest_skipping.cpp).
"""

from __future__ import annotations

import pytest

from clothbt.bt import NodeStatus

SUCCESS = NodeStatus.SUCCESS
FAILURE = NodeStatus.FAILURE
RUNNING = NodeStatus.RUNNING
SKIPPED = NodeStatus.SKIPPED
IDLE = NodeStatus.IDLE


# ----------------------------------------------------------------------- preconditions
@pytest.mark.parametrize(
    ("attribute", "expected"),
    [("_failureIf", FAILURE), ("_successIf", SUCCESS), ("_skipIf", SKIPPED)],
)
def test_true_precondition_replaces_the_tick(make_tree, rec, attribute, expected):
    tree = make_tree(f'<Act name="a" {attribute}="x == 1"/>')
    tree.root_blackboard["x"] = 1
    assert tree.tick_once() is expected
    assert rec.ticks["a"] == 0


@pytest.mark.parametrize("attribute", ["_failureIf", "_successIf", "_skipIf"])
def test_false_precondition_lets_the_node_tick(make_tree, rec, attribute):
    tree = make_tree(f'<Act name="a" result="FAILURE" {attribute}="x == 1"/>')
    tree.root_blackboard["x"] = 2
    assert tree.tick_once() is FAILURE
    assert rec.ticks["a"] == 1


def test_failure_if_is_checked_before_success_if_and_skip_if(make_tree):
    tree = make_tree('<Act name="a" _skipIf="true" _successIf="true" _failureIf="true"/>')
    assert tree.tick_once() is FAILURE


def test_success_if_is_checked_before_skip_if(make_tree):
    tree = make_tree('<Act name="a" _skipIf="true" _successIf="true"/>')
    assert tree.tick_once() is SUCCESS


def test_skipping_logic_sequence_example(make_tree, rec):
    # BT.CPP gtest_skipping.cpp SkippingLogic.Sequence
    tree = make_tree(
        "<Sequence>"
        '  <Script code="A:=1"/>'
        '  <Act name="TestA" _successIf="A==2" _failureIf="A!=1" _skipIf="A==1"/>'
        '  <Act name="TestB"/>'
        "</Sequence>"
    )
    assert tree.tick_while_running(sleep_time=0.0) is SUCCESS
    assert rec.ticks == {"TestB": 1}


def test_preconditions_are_checked_only_when_idle(make_tree, rec, tick_n):
    # BT.CPP gtest_preconditions.cpp Preconditions.Issue615_NoSkipWhenRunning_B
    tree = make_tree('<Busy name="b" ticks="9" _skipIf="check == false"/>')
    tree.root_blackboard["check"] = False
    assert tree.tick_once() is SKIPPED
    tree.root_blackboard["check"] = True
    assert tree.tick_once() is RUNNING
    tree.root_blackboard["check"] = False
    assert tree.tick_once() is RUNNING  # RUNNING: _skipIf is not evaluated


def test_precondition_on_running_decorator_is_ignored(make_tree):
    # BT.CPP gtest_preconditions.cpp Preconditions.Issue615_NoSkipWhenRunning_A
    tree = make_tree(
        '<KeepRunningUntilFailure _skipIf="check == true"><AlwaysSuccess/>'
        "</KeepRunningUntilFailure>"
    )
    tree.root_blackboard["check"] = False
    assert tree.tick_once() is RUNNING
    tree.root_blackboard["check"] = True
    assert tree.tick_once() is RUNNING


def test_skipped_node_keeps_its_idle_status(make_tree):
    tree = make_tree('<Sequence><Act name="a" _skipIf="true"/><Busy name="b"/></Sequence>')
    assert tree.tick_exactly_once() is RUNNING
    assert tree.find("a").status is IDLE


def test_skip_is_reevaluated_on_every_tick(make_tree, rec):
    tree = make_tree('<Act name="a" _skipIf="skip"/>')
    tree.root_blackboard["skip"] = True
    assert tree.tick_once() is SKIPPED
    tree.root_blackboard["skip"] = False
    assert tree.tick_once() is SUCCESS
    tree.root_blackboard["skip"] = True
    assert tree.tick_once() is SKIPPED
    assert rec.ticks["a"] == 1


def test_preconditions_chain_through_on_success_scripts(make_tree, rec):
    # BT.CPP gtest_preconditions.cpp Preconditions.Issue533
    tree = make_tree(
        "<Sequence>"
        '  <Act name="A" _skipIf="A!=1"/>'
        '  <Act name="B" _skipIf="A!=2" _onSuccess="A=1"/>'
        '  <Act name="C" _skipIf="A!=3" _onSuccess="A=2"/>'
        "</Sequence>"
    )
    tree.root_blackboard["A"] = 3
    tree.tick_once()
    assert (rec.ticks["A"], rec.ticks["B"], rec.ticks["C"]) == (0, 0, 1)
    tree.tick_once()
    assert (rec.ticks["A"], rec.ticks["B"], rec.ticks["C"]) == (0, 1, 1)
    tree.tick_once()
    assert (rec.ticks["A"], rec.ticks["B"], rec.ticks["C"]) == (1, 1, 1)


def test_preconditions_basic_example(make_tree, rec):
    # BT.CPP gtest_preconditions.cpp Preconditions.Basic
    tree = make_tree(
        "<Sequence>"
        '  <Script code="A:=1"/>'
        '  <Act name="TestA" _successIf="A==1"/>'
        '  <Act name="TestB" _successIf="A==2"/>'
        "  <Fallback>"
        '    <Act name="TestC" _failureIf="A==1"/>'
        '    <Act name="TestD" _failureIf="A!=1"/>'
        "  </Fallback>"
        "</Sequence>"
    )
    assert tree.tick_while_running(sleep_time=0.0) is SUCCESS
    assert rec.ticks == {"TestB": 1, "TestD": 1}


def test_preconditions_on_a_control_node(make_tree, rec):
    tree = make_tree(
        '<Sequence><Sequence name="inner" _skipIf="skip"><Act name="a"/></Sequence>'
        '<Act name="b"/></Sequence>'
    )
    tree.root_blackboard["skip"] = True
    assert tree.tick_once() is SUCCESS
    assert rec.names() == ["b"]


# ------------------------------------------------------------------------------ _while
def test_while_false_when_idle_skips(make_tree, rec):
    tree = make_tree('<Busy name="b" _while="go"/>')
    tree.root_blackboard["go"] = False
    assert tree.tick_once() is SKIPPED
    assert rec.starts["b"] == 0


def test_while_turning_false_halts_the_running_node_and_skips(make_tree, rec):
    tree = make_tree('<Busy name="b" ticks="9" _while="go" _onHalted="halted := true"/>')
    tree.root_blackboard["go"] = True
    assert tree.tick_once() is RUNNING
    assert tree.tick_once() is RUNNING
    tree.root_blackboard["go"] = False
    assert tree.tick_once() is SKIPPED
    assert rec.halts["b"] == 1
    assert tree.root_blackboard["halted"] is True
    assert tree.find("b").status is IDLE


def test_while_on_a_retry_pauses_it_inside_a_parallel(make_tree, clock):
    # BT.CPP gtest_parallel.cpp Parallel.PauseWithRetry, on the simulated clock
    tree = make_tree(
        "<Parallel>"
        "  <Sequence>"
        '    <Sleep msec="150"/><Script code="paused := false"/><Sleep msec="150"/>'
        "  </Sequence>"
        "  <Sequence>"
        '    <Script code="paused := true; done := false"/>'
        '    <RetryUntilSuccessful _while="paused" num_attempts="-1" _onHalted="done = true">'
        "      <AlwaysFailure/>"
        "    </RetryUntilSuccessful>"
        "  </Sequence>"
        "</Parallel>"
    )
    done_at = None
    status = tree.tick_exactly_once()
    while status is RUNNING and clock.now() < 1.0:
        clock.advance(0.001)
        if done_at is None and tree.root_blackboard["done"]:
            done_at = clock.now()
        status = tree.tick_exactly_once()
    assert status is SUCCESS
    assert done_at == pytest.approx(0.150, abs=0.0025)
    assert clock.now() == pytest.approx(0.300, abs=0.0025)


# -------------------------------------------------------------------- postconditions
def test_on_success_and_on_failure_run_after_completion(make_tree):
    tree = make_tree(
        "<Sequence>"
        '  <Act name="a" _onSuccess="ok := true" _onFailure="bad := true"/>'
        '  <Act name="b" result="FAILURE" _onSuccess="ok2 := true" _onFailure="bad2 := true"/>'
        "</Sequence>"
    )
    assert tree.tick_once() is FAILURE
    bb = tree.root_blackboard
    assert bb["ok"] is True and bb["bad2"] is True
    assert "bad" not in bb and "ok2" not in bb


def test_post_runs_after_on_success_whatever_the_result(make_tree):
    tree = make_tree(
        "<Sequence>"
        '  <Act name="a" _onSuccess="x := 1" _post="x := x * 10"/>'
        '  <Act name="b" result="FAILURE" _post="y := 5"/>'
        "</Sequence>"
    )
    tree.tick_once()
    assert tree.root_blackboard["x"] == 10
    assert tree.root_blackboard["y"] == 5


def test_postconditions_do_not_run_while_running(make_tree, tick_n):
    tree = make_tree('<Busy name="b" ticks="2" _post="n := 1" _onSuccess="s := 1"/>')
    tick_n(tree, 2)
    assert "n" not in tree.root_blackboard and "s" not in tree.root_blackboard
    assert tree.tick_exactly_once() is SUCCESS
    assert tree.root_blackboard["n"] == 1 and tree.root_blackboard["s"] == 1


def test_postconditions_run_when_a_precondition_decides_the_status(make_tree, rec):
    # BT.CPP TreeNode::executeTick calls checkPostConditions for any completed status
    tree = make_tree('<Act name="a" _failureIf="true" _onFailure="hit := true" _post="p := 1"/>')
    assert tree.tick_once() is FAILURE
    assert tree.root_blackboard["hit"] is True
    assert tree.root_blackboard["p"] == 1
    assert rec.ticks["a"] == 0


def test_skipped_node_runs_no_postcondition(make_tree):
    tree = make_tree('<Act name="a" _skipIf="true" _post="p := 1" _onSuccess="s := 1"/>')
    assert tree.tick_once() is SKIPPED
    assert "p" not in tree.root_blackboard and "s" not in tree.root_blackboard


def test_on_halted_runs_when_a_reactive_parent_halts_the_node(make_tree):
    tree = make_tree(
        '<ReactiveSequence><Check name="c" result="{c}"/>'
        '<Busy name="b" ticks="9" _onHalted="halts := halts + 1"/></ReactiveSequence>'
    )
    tree.root_blackboard["halts"] = 0
    tree.root_blackboard["c"] = SUCCESS
    tree.tick_once()
    tree.root_blackboard["c"] = FAILURE
    assert tree.tick_once() is FAILURE
    assert tree.root_blackboard["halts"] == 1


def test_a_parent_halt_runs_on_halted_only_for_a_running_child(make_tree):
    # BT.CPP control_node.cpp resetChildren(): haltNode() only for a RUNNING child.
    tree = make_tree(
        '<Sequence><Act name="a" _onHalted="h := 1"/><Busy name="b" ticks="9"/></Sequence>'
    )
    tree.tick_once()
    tree.root.halt_node()
    assert "h" not in tree.root_blackboard


def test_halt_tree_runs_on_halted_of_every_node_running_or_not(make_tree):
    # BT.CPP bt_factory.cpp Tree::haltTree(): after rootNode()->haltNode(), a visitor calls
    # haltNode() on every node "just in case" (trace hand-T5_haltTree_runs_onHalted_of_idle_nodes)
    tree = make_tree(
        '<Sequence><Act name="a" _onHalted="h := 1"/><Busy name="b" ticks="9"/></Sequence>'
    )
    tree.tick_once()
    tree.halt_tree()
    assert tree.root_blackboard["h"] == 1


# --------------------------------------------------------------- SKIPPED propagation
@pytest.mark.parametrize(
    "body",
    [
        '<Sequence><Act name="a" _skipIf="true"/><Act name="b" _skipIf="true"/></Sequence>',
        '<Fallback><Act name="a" _skipIf="true"/><Act name="b" _skipIf="true"/></Fallback>',
        '<SequenceWithMemory><Act name="a" _skipIf="true"/></SequenceWithMemory>',
        '<ReactiveSequence><Act name="a" _skipIf="true"/></ReactiveSequence>',
        '<ReactiveFallback><Act name="a" _skipIf="true"/></ReactiveFallback>',
        '<AsyncSequence><Act name="a" _skipIf="true"/></AsyncSequence>',
        '<Parallel success_count="1"><Act name="a" _skipIf="true"/><Act name="b" _skipIf="true"/>'
        "</Parallel>",
        '<ParallelAll><Act name="a" _skipIf="true"/></ParallelAll>',
        '<Inverter><Act name="a" _skipIf="true"/></Inverter>',
        '<Repeat num_cycles="2"><Act name="a" _skipIf="true"/></Repeat>',
        '<Sequence><Sequence><Act name="a" _skipIf="true"/></Sequence></Sequence>',
        '<Switch2 variable="1" case_1="1" case_2="2"><Act name="a" _skipIf="true"/>'
        '<Act name="b"/><Act name="c"/></Switch2>',
    ],
    ids=lambda body: body[1 : body.index(">")].split()[0],
)
def test_parents_of_only_skipped_children_are_skipped(make_tree, rec, body):
    tree = make_tree(body)
    assert tree.tick_once() is SKIPPED
    assert sum(rec.ticks.values()) == 0


def test_skipped_branch_does_not_make_a_sequence_fail(make_tree, rec):
    tree = make_tree(
        '<Sequence><Sequence><Act name="a" _skipIf="true"/></Sequence><Act name="b"/></Sequence>'
    )
    assert tree.tick_once() is SUCCESS
    assert rec.names() == ["b"]


def test_skip_if_reevaluated_when_a_reactive_parent_reset_the_node(make_tree, rec):
    # BT.CPP gtest_reactive.cpp Reactive.Issue587: TestA runs only once
    tree = make_tree(
        "<Sequence>"
        '  <Script code="test := false"/>'
        "  <ReactiveSequence>"
        '    <RetryUntilSuccessful name="Retry 1" num_attempts="-1" _skipIf="test">'
        '      <Act name="TestA" _onSuccess="test = true"/>'
        "    </RetryUntilSuccessful>"
        '    <RetryUntilSuccessful name="Retry 2" num_attempts="5">'
        "      <AlwaysFailure/>"
        "    </RetryUntilSuccessful>"
        "  </ReactiveSequence>"
        "</Sequence>"
    )
    assert tree.tick_while_running(sleep_time=0.0) is FAILURE
    assert rec.ticks["TestA"] == 1


def test_subtree_of_a_skipped_tree_is_skipped(make_tree, subtree_xml):
    tree = make_tree('<SubTree ID="Sub"/>', subtree_xml("Sub", '<Act name="a" _skipIf="true"/>'))
    assert tree.tick_once() is SKIPPED


def test_precondition_on_a_subtree_node(make_tree, subtree_xml, rec):
    tree = make_tree(
        '<Sequence><SubTree ID="Sub" _skipIf="off"/><Act name="b"/></Sequence>',
        subtree_xml("Sub", '<Act name="a"/>'),
    )
    tree.root_blackboard["off"] = True
    assert tree.tick_once() is SUCCESS
    assert rec.names() == ["b"]


def test_while_on_a_control_node_halts_its_running_child_once(make_tree, rec):
    tree = make_tree('<Sequence _while="go"><Act name="a"/><Busy name="b" ticks="9"/></Sequence>')
    tree.root_blackboard["go"] = True
    assert tree.tick_once() is RUNNING
    tree.root_blackboard["go"] = False
    assert tree.tick_once() is SKIPPED
    assert rec.halts == {"b": 1}
    tree.root_blackboard["go"] = True
    assert tree.tick_once() is RUNNING
    assert rec.ticks["a"] == 2  # the Sequence restarted from its first child
