"""Ports: declarations, defaults, blackboard pointers and literal conversion (BT.CPP 4).

BT.CPP sources: include/behaviortree_cpp/basic_types.h (convertFromString), tree_node.h
(getInput, getRemappedKey: "{=}" means the port's own name), xml_parsing.cpp (an attribute
that is not a port is an error; literals of typed ports are converted at load time),
tests/gtest_ports.cpp.
"""

from __future__ import annotations

import enum

import pytest

from clothbt.bt import (
    BehaviorTreeError,
    BidirectionalPort,
    InputPort,
    NodeStatus,
    OutputPort,
    SyncActionNode,
    TreeLoadError,
)

SUCCESS = NodeStatus.SUCCESS
FAILURE = NodeStatus.FAILURE


class Color(enum.Enum):
    RED = 0
    GREEN = 1
    BLUE = 2


_TYPES = {
    "int": int,
    "float": float,
    "bool": bool,
    "str": str,
    "ints": list[int],
    "floats": list[float],
    "strs": list[str],
    "status": NodeStatus,
    "color": Color,
    "any": None,
    "mapping": dict,
}


class Probe(SyncActionNode):
    """Reads every declared port it is given and stores the values on the class."""

    last: dict = {}

    @classmethod
    def provided_ports(cls):
        return [InputPort(name, type_, optional=True) for name, type_ in _TYPES.items()]

    def tick(self) -> NodeStatus:
        Probe.last = {
            name: self.get_input(name) for name in _TYPES if self.get_input(name, None) is not None
        }
        return SUCCESS


@pytest.fixture
def probe(factory, xml_of, clock):
    """probe(attrs, bb=None) -> the values Probe read with those XML attributes."""
    factory.register_node_type(Probe)

    def run(attrs: str, bb: dict | None = None) -> dict:
        tree = factory.create_tree_from_text(xml_of(f"<Probe {attrs}/>"), clock=clock)
        for key, value in (bb or {}).items():
            tree.root_blackboard[key] = value
        Probe.last = {}
        assert tree.tick_once() is SUCCESS
        return Probe.last

    return run


# ------------------------------------------------------------------ literal conversion
@pytest.mark.parametrize(
    ("attrs", "expected"),
    [
        ('int="42"', {"int": 42}),
        ('int="-7"', {"int": -7}),
        ('float="3.25"', {"float": 3.25}),
        ('float="-1e-3"', {"float": -0.001}),
        ('float="2"', {"float": 2.0}),
        ('str="hello world"', {"str": "hello world"}),
        ('ints="1;2;3"', {"ints": [1, 2, 3]}),
        ('floats="0.5;1.5"', {"floats": [0.5, 1.5]}),
        ('strs="hello;world;with spaces"', {"strs": ["hello", "world", "with spaces"]}),
        ('status="RUNNING"', {"status": NodeStatus.RUNNING}),
        ('status="SKIPPED"', {"status": NodeStatus.SKIPPED}),
        ('color="BLUE"', {"color": Color.BLUE}),
        ('any="untouched 42"', {"any": "untouched 42"}),
        ('mapping=\'json:{"a": 1, "b": [true, null]}\'', {"mapping": {"a": 1, "b": [True, None]}}),
    ],
)
def test_literals_are_converted_to_the_port_type(probe, attrs, expected):
    assert probe(attrs) == expected


@pytest.mark.parametrize("text", ["true", "True", "TRUE", "1"])
def test_bool_true_spellings(probe, text):
    assert probe(f'bool="{text}"') == {"bool": True}


@pytest.mark.parametrize("text", ["false", "False", "FALSE", "0"])
def test_bool_false_spellings(probe, text):
    assert probe(f'bool="{text}"') == {"bool": False}


@pytest.mark.parametrize(
    "attrs",
    ['int="abc"', 'int="x1"', 'float="fast"', 'bool="yes"', 'ints="1;x"', 'status="DONE"',
     'color="PURPLE"'],
)  # fmt: skip
def test_unconvertible_literal_is_a_load_error_with_the_line(factory, xml_of, attrs):
    factory.register_node_type(Probe)
    xml = xml_of(f"<Sequence>\n<Probe {attrs}/>\n</Sequence>")
    with pytest.raises(TreeLoadError) as info:
        factory.create_tree_from_text(xml)
    probe_line = xml.splitlines().index(f"<Probe {attrs}/>") + 1
    assert info.value.line == probe_line
    assert f"Error at line {probe_line}" in str(info.value)


# -------------------------------------------------------------- blackboard pointers
def test_pointer_reads_the_blackboard_value(probe):
    assert probe('int="{n}" strs="{names}"', {"n": 5, "names": ["a", "b"]}) == {
        "int": 5,
        "strs": ["a", "b"],
    }


def test_string_in_the_blackboard_is_converted_for_a_typed_port(probe):
    assert probe('int="{n}" ints="{q}" bool="{flag}"', {"n": "42", "q": "4;5", "flag": "true"}) == {
        "int": 42,
        "ints": [4, 5],
        "bool": True,
    }


def test_pointer_with_spaces_around_is_still_a_pointer(probe):
    # BT.CPP isBlackboardPointer strips leading and trailing spaces
    assert probe('int=" {n} "', {"n": 3}) == {"int": 3}


def test_equal_sign_pointer_uses_the_port_name_as_key(probe):
    assert probe('int="{=}" str="{=}"', {"int": 9, "str": "same"}) == {"int": 9, "str": "same"}


def test_pointer_to_missing_entry_raises_when_read(factory, xml_of, clock):
    class NeedsValue(SyncActionNode):
        @classmethod
        def provided_ports(cls):
            return [InputPort("value", int)]

        def tick(self):
            self.get_input("value")
            return SUCCESS

    factory.register_node_type(NeedsValue)
    tree = factory.create_tree_from_text(xml_of('<NeedsValue value="{nothing}"/>'), clock=clock)
    with pytest.raises(BehaviorTreeError, match="nothing"):
        tree.tick_once()


class Passer(SyncActionNode):
    """out := in; `io` is read, doubled and written back."""

    @classmethod
    def provided_ports(cls):
        return [
            InputPort("in", int, default=1),
            OutputPort("out", int),
            BidirectionalPort("io", int, optional=True),
        ]

    def tick(self) -> NodeStatus:
        self.set_output("out", self.get_input("in"))
        if self.get_input("io", None) is not None:
            self.set_output("io", 2 * self.get_input("io"))
        return SUCCESS


@pytest.fixture
def passer(factory):
    factory.register_node_type(Passer)


def test_output_then_input_through_the_blackboard(passer, make_tree):
    tree = make_tree('<Sequence><Passer in="7" out="{x}"/><Passer in="{x}" out="{y}"/></Sequence>')
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["y"] == 7


def test_bidirectional_port_reads_and_writes_the_same_entry(passer, make_tree):
    tree = make_tree('<Repeat num_cycles="3"><Passer io="{acc}"/></Repeat>')
    tree.root_blackboard["acc"] = 1
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["acc"] == 8


def test_at_prefix_points_at_the_root_blackboard(passer, make_tree):
    tree = make_tree('<Passer in="{@src}" out="{@dst}"/>')
    tree.root_blackboard["src"] = 11
    assert tree.tick_once() is SUCCESS
    assert tree.root_blackboard["dst"] == 11


def test_unconnected_output_port_is_not_an_error(passer, make_tree):
    assert make_tree('<Passer in="3"/>').tick_once() is SUCCESS


# ---------------------------------------------------------------------------- defaults
class Defaults(SyncActionNode):
    seen: dict = {}

    @classmethod
    def provided_ports(cls):
        return [
            InputPort("answer", int, default=42, description="the answer"),
            InputPort("greeting", str, default="hello"),
            InputPort("ratio", float, default="0.25"),
            InputPort("from_bb", int, default="{point}"),
            InputPort("same_name", int, default="{=}"),
            InputPort("required", int, optional=True),
        ]

    def tick(self) -> NodeStatus:
        Defaults.seen = {
            "answer": self.get_input("answer"),
            "greeting": self.get_input("greeting"),
            "ratio": self.get_input("ratio"),
            "from_bb": self.get_input("from_bb"),
            "same_name": self.get_input("same_name"),
            "fallback": self.get_input("required", -1),
        }
        return SUCCESS


def test_defaults_apply_when_the_attribute_is_absent(factory, xml_of, clock):
    # BT.CPP gtest_ports.cpp PortTest.DefaultInput / DefaultInputPoint2D
    factory.register_node_type(Defaults)
    tree = factory.create_tree_from_text(xml_of("<Defaults/>"), clock=clock)
    tree.root_blackboard["point"] = 3
    tree.root_blackboard["same_name"] = 4
    assert tree.tick_once() is SUCCESS
    assert Defaults.seen == {
        "answer": 42,
        "greeting": "hello",
        "ratio": 0.25,
        "from_bb": 3,
        "same_name": 4,
        "fallback": -1,
    }


def test_xml_value_overrides_the_default(factory, xml_of, clock):
    factory.register_node_type(Defaults)
    tree = factory.create_tree_from_text(
        xml_of('<Defaults answer="7" from_bb="8" same_name="9" required="1"/>'), clock=clock
    )
    assert tree.tick_once() is SUCCESS
    assert (Defaults.seen["answer"], Defaults.seen["from_bb"], Defaults.seen["same_name"]) == (
        7,
        8,
        9,
    )
    assert Defaults.seen["fallback"] == 1


class Strict(SyncActionNode):
    @classmethod
    def provided_ports(cls):
        return [InputPort("needed", int), InputPort("maybe", int, optional=True)]

    def tick(self):
        self.get_input("maybe")
        return SUCCESS


def test_a_required_port_left_unset_is_a_load_error(factory, xml_of):
    # BT.CPP gtest_ports.cpp PortTest.MissingPort throws at the first tick; clothbt rejects
    # the tree when it loads (what `clothbt validate` promises: no surprise at run time).
    factory.register_node_type(Strict)
    with pytest.raises(TreeLoadError) as info:
        factory.create_tree_from_text(xml_of('<Sequence>\n<Strict name="strict"/>\n</Sequence>'))
    assert info.value.line == 4
    assert info.value.message == (
        "node 'strict' (Strict): input port 'needed' (int) has no default and is not set; "
        'write needed="..." (a value or a {key})'
    )


def test_an_optional_port_left_unset_raises_port_error_when_read(factory, xml_of, clock):
    # BT.CPP gtest_ports.cpp PortTest.MissingPort: the tick throws
    factory.register_node_type(Strict)
    tree = factory.create_tree_from_text(xml_of('<Strict needed="1"/>'), clock=clock)
    with pytest.raises(BehaviorTreeError, match="'maybe' is not set and has no default"):
        tree.tick_once()


# -------------------------------------------------------------- undeclared attributes
def test_attribute_that_is_not_a_port_is_a_load_error(passer, factory, xml_of):
    # BT.CPP gtest_ports.cpp PortTest.WrongPort
    xml = xml_of('<Sequence>\n<Passer da_port="66"/>\n</Sequence>')
    with pytest.raises(TreeLoadError, match="da_port") as info:
        factory.create_tree_from_text(xml)
    assert info.value.line == 4


def test_underscore_attributes_that_are_not_ports_are_allowed(passer, factory, xml_of, clock):
    # BT.CPP gtest_ports.cpp PortsTest.NonPorts: `_not_da_port` goes to other_attributes
    tree = factory.create_tree_from_text(
        xml_of('<Passer in="1" _not_da_port="whateva" _description="docs"/>'), clock=clock
    )
    assert tree.tick_once() is SUCCESS


def test_port_called_name_is_rejected_at_registration(factory):
    # BT.CPP gtest_ports.cpp PortTest.IllegalPorts
    class IllegalPorts(SyncActionNode):
        @classmethod
        def provided_ports(cls):
            return [InputPort("name", str)]

        def tick(self):
            return SUCCESS

    with pytest.raises(BehaviorTreeError):
        factory.register_node_type(IllegalPorts)


def test_typed_ports_of_different_types_on_one_key_are_a_load_error(factory, xml_of):
    class WritesInt(SyncActionNode):
        @classmethod
        def provided_ports(cls):
            return [OutputPort("out", int)]

        def tick(self):
            return SUCCESS

    class ReadsColor(SyncActionNode):
        @classmethod
        def provided_ports(cls):
            return [InputPort("value", Color)]

        def tick(self):
            return SUCCESS

    factory.register_node_type(WritesInt)
    factory.register_node_type(ReadsColor)
    with pytest.raises(BehaviorTreeError, match="shared"):
        factory.create_tree_from_text(
            xml_of('<Sequence><WritesInt out="{shared}"/><ReadsColor value="{shared}"/></Sequence>')
        )


def test_built_in_ports_convert_literals_at_load(factory, xml_of):
    with pytest.raises(TreeLoadError, match="num_cycles"):
        factory.create_tree_from_text(xml_of('<Repeat num_cycles="abc"><AlwaysSuccess/></Repeat>'))


def test_entry_first_declared_as_string_accepts_a_typed_port_later(factory, xml_of, clock):
    # BT.CPP xml_parsing.cpp: "special case related to convertFromString": no type
    # mismatch error when the entry was first created by a std::string port.
    class SaysText(SyncActionNode):
        @classmethod
        def provided_ports(cls):
            return [OutputPort("text", str)]

        def tick(self):
            self.set_output("text", "12")
            return SUCCESS

    class NeedsNumber(SyncActionNode):
        @classmethod
        def provided_ports(cls):
            return [InputPort("number", int)]

        def tick(self):
            return SUCCESS if self.get_input("number") == 12 else FAILURE

    factory.register_node_type(SaysText)
    factory.register_node_type(NeedsNumber)
    tree = factory.create_tree_from_text(
        xml_of('<Sequence><SaysText text="{k}"/><NeedsNumber number="{k}"/></Sequence>'),
        clock=clock,
    )
    assert tree.tick_once() is SUCCESS


def test_an_entry_typed_int_by_one_port_and_float_by_another_is_a_load_error(factory, xml_of):
    # BT.CPP xml_parsing.cpp: "The creation of the tree failed because the port [k] was
    # initially created with type [int] and, later type [double] was used somewhere else."
    factory.register_simple_action("GivesInt", lambda n: SUCCESS, ports=[OutputPort("out", int)])
    factory.register_simple_action("TakesFloat", lambda n: SUCCESS, ports=[InputPort("x", float)])
    with pytest.raises(TreeLoadError) as info:
        factory.create_tree_from_text(
            xml_of('<Sequence>\n<GivesInt out="{k}"/>\n<TakesFloat x="{k}"/>\n</Sequence>')
        )
    assert info.value.line == 5
    assert str(info.value).endswith(
        "Error at line 5: node 'TakesFloat' (TakesFloat): blackboard entry 'k' was typed int by "
        "port 'out' of node 'GivesInt' (line 4), and port 'x' of node 'TakesFloat' (line 5) of "
        "type float points at it (BT.CPP rejects an entry used with two types); use one type "
        "for the entry: declare both ports float, or write a number meant as float with a "
        "decimal point (0.0, not 0)"
    )
