"""validate = run: `check_file` reports every problem `create_tree_from_file` stops at.

A corpus of broken tree files, written here: each must fail both, and the error creating
the tree (what `clothbt run` prints) must be the first problem `check_file` reports (what
`clothbt validate` prints), as `file:line: what is wrong; the fix`.
"""

from __future__ import annotations

import textwrap

import pytest

from clothbt.bt import (
    BehaviorTreeFactory,
    InputPort,
    ManualClock,
    NodeStatus,
    OutputPort,
    SyncActionNode,
    TreeLoadError,
)

SUCCESS = NodeStatus.SUCCESS


class Tune(SyncActionNode):
    """A node with constrained ports, like DeformationControl's alpha in (0, 1]."""

    @classmethod
    def provided_ports(cls):
        return [
            InputPort("alpha", float, 0.1, "rate", range="(0, 1]"),
            InputPort("count", int, 1, range=(1, 10)),
            InputPort("mode", str, "fast", choices=("fast", "safe")),
            OutputPort("steps", int),
        ]

    def tick(self) -> NodeStatus:
        self.get_input("alpha")
        return SUCCESS


class Level(SyncActionNode):
    @classmethod
    def provided_ports(cls):
        return [InputPort("level", float)]

    def tick(self) -> NodeStatus:
        return SUCCESS


def factory() -> BehaviorTreeFactory:
    f = BehaviorTreeFactory()
    f.register_node_type(Tune)
    f.register_node_type(Level)
    return f


def document(body: str, *extra: str, root: str = 'main_tree_to_execute="Main"') -> str:
    """Line 1 <root>, line 2 <BehaviorTree ID="Main">, `body` from line 3."""
    return "\n".join(
        [f'<root BTCPP_format="4" {root}>', '<BehaviorTree ID="Main">', body, "</BehaviorTree>",
         *extra, "</root>"]
    )  # fmt: skip


SUB = '<BehaviorTree ID="Sub">\n<AlwaysSuccess/>\n</BehaviorTree>'
SUB_MODEL = (
    '<TreeNodesModel><SubTree ID="Sub"><input_port name="goal"/>'
    '<input_port name="rigidity" type="double" default="0.5"/></SubTree></TreeNodesModel>'
)

# (id, file text, line of the first problem, what its message says)
CORPUS = [
    ("unknown-node", document("<Sequnce><AlwaysSuccess/></Sequnce>"), 3, "did you mean 'Sequence'"),
    ("required-port", document("<Sleep/>"), 3, "input port 'msec' (int) has no default"),
    ("main-names-no-tree", document("<AlwaysSuccess/>", root='main_tree_to_execute="Man"'), 1,
     'main_tree_to_execute="Man" names no BehaviorTree'),
    ("literal-type", document('<Repeat num_cycles="many"><AlwaysSuccess/></Repeat>'), 3,
     "write an integer such as 3"),
    ("range", document('<Tune alpha="1.5"/>'), 3, "port 'alpha' must be in (0, 1], got 1.5"),
    ("range-open-end", document('<Tune alpha="0"/>'), 3, "write a value in (0, 1]"),
    ("range-int", document('<Tune count="11"/>'), 3, "port 'count' must be in [1, 10], got 11"),
    ("choices", document('<Tune mode="slow"/>'), 3, "must be one of fast, safe, got slow"),
    ("entry-types", document('<Sequence>\n<Tune steps="{n}"/>\n<Level level="{n}"/>\n</Sequence>'),
     5, "blackboard entry 'n' was typed int by port 'steps' of node 'Tune' (line 4)"),
    ("lt-in-attribute", document('<ScriptCondition code="x < 3"/>'), 3, "write &lt; for <"),
    ("amp-in-attribute", document('<ScriptCondition code="a && b"/>'), 3, "write &amp; for &"),
    ("script-syntax", document('<Script code="x := := 1"/>'), 3, "fix the script"),
    ("decorator-children", document("<Inverter><AlwaysSuccess/><AlwaysFailure/></Inverter>"), 3,
     "must have exactly 1 child, found 2; wrap the children in a <Sequence>"),
    ("unknown-port", document('<Sleep msec="1" mesc="2"/>'), 3, "has no port 'mesc'"),
    ("undefined-subtree", document('<SubTree ID="Missing"/>'), 3,
     "BehaviorTree 'Missing' is not defined"),
    ("recursive-subtree", document('<SubTree ID="Main"/>'), 3, "recursive SubTree: Main -> Main"),
    ("mandatory-model-port", document('<SubTree ID="Sub"/>', SUB, SUB_MODEL), 3,
     "declares the port 'goal' without a default"),
    ("literal-number-kind", document('<SubTree ID="Sub" goal="{g}" rigidity="1"/>', SUB,
                                     SUB_MODEL), 3, "write 1.0"),
    ("two-children-tree", document("<AlwaysSuccess/>\n<AlwaysFailure/>"), 2,
     "must have exactly one child, found 2"),
    ("no-main-tree", document("<AlwaysSuccess/>", SUB, root=""), 1,
     'none is chosen (Main, Sub); write main_tree_to_execute="ID"'),
    ("duplicate-tree", document("<AlwaysSuccess/>", SUB, SUB), 8, "'Sub' is defined twice"),
    ("missing-include", document("<AlwaysSuccess/>", '<include path="nowhere.xml"/>'), 5,
     "file not found"),
    ("tree-named-like-a-node", document('<SubTree ID="Sleep"/>',
                                        '<BehaviorTree ID="Sleep"><AlwaysSuccess/></BehaviorTree>'),
     5, "BehaviorTree ID 'Sleep' is the name of a registered node"),
    ("unexpected-element", document("<AlwaysSuccess/>", "<Behaviortree/>"), 5,
     "unexpected element <Behaviortree>"),
    ("old-format", document("<AlwaysSuccess/>").replace('"4"', '"3"'), 1,
     'BTCPP_format="3" is not supported'),
    ("bad-status", document('<Precondition if="true" else="MAYBE"><AlwaysSuccess/></Precondition>'),
     3, "'MAYBE' is not a NodeStatus"),
]  # fmt: skip


@pytest.mark.parametrize(("text", "line", "says"), [c[1:] for c in CORPUS],
                         ids=[c[0] for c in CORPUS])  # fmt: skip
def test_validate_and_run_reject_the_file_with_the_same_message(tmp_path, text, line, says):
    path = tmp_path / "broken.xml"
    path.write_text(text, encoding="utf-8")
    problems = factory().check_file(path)
    assert problems, "validate found nothing"
    with pytest.raises(TreeLoadError) as info:
        factory().create_tree_from_file(path, clock=ManualClock())
    assert info.value.describe() == problems[0].describe()
    assert problems[0].describe().startswith(f"{path}:{line}: ")
    assert says in problems[0].message


def test_every_problem_of_a_file_is_reported_in_order(tmp_path):
    path = tmp_path / "many.xml"
    path.write_text(
        document(
            textwrap.dedent("""\
                <Sequence>
                  <Sleep/>
                  <Tune alpha="2" mode="slow"/>
                  <Unknown/>
                  <Repeat num_cycles="x"><Inverter><Sleep msec="1"/><Sleep msec="1"/></Inverter>
                  </Repeat>
                </Sequence>""")
        ),
        encoding="utf-8",
    )
    problems = factory().check_file(path)
    assert [(p.line, p.message.split(";")[0]) for p in problems] == [
        (4, "node 'Sleep' (Sleep): input port 'msec' (int) has no default and is not set"),
        (5, "node 'Tune' (Tune): port 'alpha' must be in (0, 1], got 2.0"),
        (5, "node 'Tune' (Tune): port 'mode' must be one of fast, safe, got slow"),
        (6, "node 'Unknown' is not registered"),
        (7, "node 'Repeat': port 'num_cycles' expects int, cannot convert 'x': 'x' is not an "
            "integer"),
        (7, "Decorator node 'Inverter' must have exactly 1 child, found 2"),
    ]  # fmt: skip
    with pytest.raises(TreeLoadError) as info:
        factory().create_tree_from_file(path)
    assert info.value.describe() == problems[0].describe()


def test_the_tree_given_by_id_is_checked_as_run_would(tmp_path):
    path = tmp_path / "two.xml"
    path.write_text(document("<AlwaysSuccess/>", SUB, root=""), encoding="utf-8")
    assert factory().check_file(path, "Sub") == []
    problems = factory().check_file(path, "Subb")
    assert problems[0].describe() == (
        f"{path}: BehaviorTree 'Subb' is not registered (known: Main, Sub); did you mean 'Sub'?"
    )
    with pytest.raises(TreeLoadError) as info:
        factory().create_tree_from_file(path, tree_id="Subb")
    assert info.value.describe() == problems[0].describe()
    assert factory().create_tree_from_file(path, tree_id="Sub").tick_once() is SUCCESS


def test_a_valid_file_has_no_problem_and_check_file_leaves_the_factory_alone(tmp_path):
    path = tmp_path / "good.xml"
    path.write_text(document('<Tune alpha="1" count="10" mode="safe"/>'), encoding="utf-8")
    f = factory()
    f.register_behavior_tree_from_text(document("<AlwaysFailure/>"))
    assert f.check_file(path) == []
    assert f.create_tree().tick_once() is NodeStatus.FAILURE  # still the earlier tree


def test_a_constrained_port_checks_blackboard_values_when_read(tmp_path):
    tree = factory().create_tree_from_text(document('<Tune alpha="{a}"/>'), clock=ManualClock())
    tree.root_blackboard["a"] = 0.5
    assert tree.tick_once() is SUCCESS
    tree.root_blackboard["a"] = 3.0
    with pytest.raises(Exception, match=r"'alpha' reads blackboard entry 'a': must be in \(0, 1\]"):
        tree.tick_once()


@pytest.mark.parametrize(
    ("spec", "inside", "outside"),
    [("(0, 1]", [1e-9, 1.0], [0.0, 1.0001]), ("[0, inf)", [0.0, 1e300], [-1e-9]),
     ("(-inf, 0)", [-5.0], [0.0]), ((1, 10), [1, 10], [0, 11]), ((None, 3), [-1e9, 3], [3.5])],
)  # fmt: skip
def test_port_ranges(spec, inside, outside):
    port = InputPort("x", float, range=spec)
    assert all(port.violation(v) is None for v in inside)
    assert all(port.violation(v) is not None for v in outside)
    assert port.violation(float("nan")) is not None


@pytest.mark.parametrize("spec", ["0, 1", "(1, 0)", "[a, b]", (1, 2, 3), "(0, 1"])
def test_a_malformed_range_is_refused_at_declaration(spec):
    with pytest.raises(ValueError, match="range"):
        InputPort("x", float, range=spec)


def test_a_default_outside_its_range_is_a_registration_error():
    class Bad(SyncActionNode):
        @classmethod
        def provided_ports(cls):
            return [InputPort("alpha", float, 2.0, range="(0, 1]")]

    with pytest.raises(Exception, match=r"default of port 'alpha' must be in \(0, 1\], got 2"):
        BehaviorTreeFactory().register_node_type(Bad)
