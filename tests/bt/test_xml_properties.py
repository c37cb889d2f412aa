"""Property-based tests of the XML loader: hostile or random input only ever raises the
engine's own errors, never a Python exception, a hang or an expansion bomb."""

from __future__ import annotations

import contextlib

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from clothbt.bt import BehaviorTreeError, BehaviorTreeFactory, ManualClock, TreeLoadError

FACTORY = BehaviorTreeFactory()

TAGS = [
    "Sequence", "Fallback", "ReactiveSequence", "Parallel", "IfThenElse", "Switch2",
    "Inverter", "Repeat", "RetryUntilSuccessful", "Timeout", "SubTree", "AlwaysSuccess",
    "AlwaysFailure", "Script", "SetBlackboard", "LoopInt", "Precondition", "Unknown", "Action",
]  # fmt: skip
ATTRIBUTES = [
    "name", "ID", "num_cycles", "num_attempts", "msec", "code", "value", "output_key",
    "queue", "if", "else", "success_count", "_skipIf", "_while", "_post", "bogus",
]  # fmt: skip
VALUES = ["1", "-1", "abc", "{x}", "{=}", "x := 1", "x +", "true", "1;2;3", "SUCCESS", "", "@y"]


@st.composite
def elements(draw, depth=0):
    tag = draw(st.sampled_from(TAGS))
    attrs = draw(st.dictionaries(st.sampled_from(ATTRIBUTES), st.sampled_from(VALUES), max_size=3))
    attr_text = "".join(f' {k}="{v}"' for k, v in attrs.items())
    children = draw(st.lists(elements(depth + 1), max_size=3)) if depth < 3 else []
    return f"<{tag}{attr_text}>{''.join(children)}</{tag}>"


@st.composite
def documents(draw):
    trees = draw(st.lists(st.tuples(st.sampled_from(["Main", "A", "B"]), elements()),
                          min_size=1, max_size=3))  # fmt: skip
    body = "".join(f'<BehaviorTree ID="{i}">{e}</BehaviorTree>' for i, e in trees)
    main = draw(st.sampled_from(["", ' main_tree_to_execute="Main"', ' main_tree_to_execute="X"']))
    return f'<root BTCPP_format="4"{main}>{body}</root>'


def load(text: str) -> None:
    FACTORY.clear_registered_behavior_trees()
    tree = FACTORY.create_tree_from_text(text, clock=ManualClock())
    for _ in range(3):
        tree.tick_exactly_once()
    tree.halt_tree()


@pytest.mark.slow
@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(documents())
def test_random_trees_load_and_tick_or_raise_engine_errors(text):
    with contextlib.suppress(BehaviorTreeError):
        load(text)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=300))
def test_random_text_raises_only_load_errors(text):
    with contextlib.suppress(TreeLoadError):
        load(text)


@settings(max_examples=150, deadline=None)
@given(st.text(alphabet='<>/="&;! ?[]abcDOCTYPEENTITYroot4', max_size=200))
def test_markup_soup_raises_only_load_errors(text):
    with contextlib.suppress(TreeLoadError):
        load(text)


def expect_load_error(text: str, fragment: str) -> None:
    try:
        load(text)
    except TreeLoadError as exc:
        assert fragment in str(exc), str(exc)
    else:
        raise AssertionError("expected a TreeLoadError")


def test_billion_laughs_is_rejected():
    bomb = (
        '<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol">'
        '<!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">]>'
        '<root BTCPP_format="4"><BehaviorTree ID="M"><Script code="&lol2;"/></BehaviorTree></root>'
    )
    expect_load_error(bomb, "DOCTYPE")


def test_external_entity_is_rejected():
    xxe = (
        '<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]>'
        '<root BTCPP_format="4"><BehaviorTree ID="M"><Script code="&x;"/></BehaviorTree></root>'
    )
    expect_load_error(xxe, "not allowed")


def test_undeclared_entity_is_malformed_xml():
    expect_load_error('<root BTCPP_format="4">&foo;</root>', "undefined entity")


def test_deep_nesting_is_bounded():
    deep = "<Inverter>" * 500 + "<AlwaysSuccess/>" + "</Inverter>" * 500
    expect_load_error(f'<root BTCPP_format="4"><BehaviorTree ID="M">{deep}</BehaviorTree></root>',
                      "nested deeper")  # fmt: skip
