"""Property tests: the parser only ever raises ScriptSyntaxError, evaluation only ScriptError,
and integer arithmetic agrees with Python's (as floats once it leaves int64)."""

from __future__ import annotations

import math
import operator

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from clothbt.bt._blackboard import Blackboard
from clothbt.bt._errors import ScriptError, ScriptSyntaxError
from clothbt.bt.scripting import ScriptEnvironment, parse_script

FAST = settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow])
INT64_MAX = 2**63 - 1

ENUMS = {"RED": 1, "BLUE": 3}
KEYS = ("a", "b", "c", "s", "@r")

TOKENS = (
    *("a", "b", "@r", "RED", "_x", "true", "false"),
    *("0", "7", "0x1F", "2.5", "1e-3", "65", "'txt'", '"3"', "''", "'"),
    *(":=", "=", "+=", "-=", "*=", "/=", "+", "-", "*", "/", "..", "."),
    *("&", "|", "^", "~", "&&", "||", "!", "==", "!=", "<", "<=", ">", ">="),
    *("?", ":", ";", "(", ")", "@", "#", "\n"),
)


def _parses_or_syntax_error(source: str) -> None:
    try:
        code = parse_script(source)
    except ScriptSyntaxError as exc:
        assert exc.source == source
        assert exc.position is None or 0 <= exc.position <= len(source)
        return
    assert code.source == source


@FAST
@given(st.text(max_size=80))
def test_any_text_parses_or_raises_a_syntax_error(source):
    _parses_or_syntax_error(source)


@FAST
@given(
    st.lists(st.sampled_from(TOKENS), max_size=30),
    st.lists(st.sampled_from(("", " ")), min_size=30, max_size=30),
)
@pytest.mark.slow
def test_token_soup_parses_or_raises_a_syntax_error(tokens, gaps):
    _parses_or_syntax_error("".join(t + g for t, g in zip(tokens, gaps, strict=False)))


# -- well-formed expressions -------------------------------------------------------------
_leaf = st.one_of(
    st.integers(-(2**62), 2**62).map(str),
    st.floats(allow_nan=False, allow_infinity=False, width=32).map(lambda f: repr(abs(f))),
    st.sampled_from(("'txt'", "'3'", "''", "'RED'", "true", "false", "RED", "0", "0x10")),
    st.sampled_from(KEYS),
)

_BINARY = ("+", "-", "*", "/", "..", "&", "|", "^", "&&", "||", "==", "!=", "<", "<=", ">", ">=")


def _grow(children: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    return st.one_of(
        st.tuples(children, st.sampled_from(_BINARY), children).map(
            lambda t: f"{t[0]} {t[1]} {t[2]}"
        ),
        st.tuples(st.sampled_from(("-", "~", "!")), children).map(lambda t: f"{t[0]}({t[1]})"),
        st.tuples(children, children, children).map(lambda t: f"({t[0]}) ? {t[1]} : ({t[2]})"),
        children.map(lambda e: f"({e})"),
    )


_expression = st.recursive(_leaf, _grow, max_leaves=12)

_statement = st.one_of(
    _expression,
    st.tuples(
        st.sampled_from(KEYS), st.sampled_from((":=", "=", "+=", "-=", "*=", "/=")), _expression
    ).map(lambda t: f"{t[0]} {t[1]} {t[2]}"),
)

_value = st.one_of(
    st.integers(-(2**70), 2**70),
    st.floats(),
    st.booleans(),
    st.text(max_size=5),
    st.sampled_from(("3", "RED", "true", "1e400")),
    st.just([1, 2]),
    st.none(),
)


@FAST
@given(
    st.lists(_statement, min_size=1, max_size=4),
    st.fixed_dictionaries(
        {"a": _value, "b": _value, "c": _value, "r": _value}, optional={"s": _value}
    ),
    st.booleans(),
)
@pytest.mark.slow
def test_well_formed_scripts_only_raise_script_errors(statements, values, use_child):
    source = "; ".join(statements)
    code = parse_script(source)  # depth stays far below the nesting bound
    root = Blackboard()
    for key, value in values.items():
        root[key] = value
    blackboard = root
    if use_child:
        blackboard = Blackboard(parent=root)
        blackboard.enable_autoremapping()
    try:
        code.evaluate(ScriptEnvironment(blackboard, ENUMS))
    except ScriptError as exc:
        assert str(exc).startswith(f"Error in script '{source}': ")
        # Raised on purpose, not a Python error caught by `evaluate`'s safety net.
        assert exc.__cause__ is None


# -- integer arithmetic matches a reference model -----------------------------------------
_PY_OPS = {"+": operator.add, "-": operator.sub, "*": operator.mul}
_PY_CMP = {
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
    "==": operator.eq,
    "!=": operator.ne,
}


def _fit(value):
    """The documented model: an int leaving int64 continues as a float."""
    if type(value) is int and abs(value + (value < 0)) > INT64_MAX:
        return float(value)
    return value


def _int_grow(children):
    return st.one_of(
        st.tuples(st.sampled_from(("+", "-", "*")), children, children),
        st.tuples(st.just("neg"), children),
    )


_int_tree = st.recursive(st.integers(-(2**40), 2**40), _int_grow, max_leaves=14)


def _render(tree) -> str:
    if isinstance(tree, int):
        return f"({tree})" if tree < 0 else str(tree)
    if tree[0] == "neg":
        return f"-({_render(tree[1])})"
    return f"({_render(tree[1])} {tree[0]} {_render(tree[2])})"


def _reference(tree):
    if isinstance(tree, int):
        return tree
    if tree[0] == "neg":
        return _fit(-_reference(tree[1]))
    return _fit(_PY_OPS[tree[0]](_reference(tree[1]), _reference(tree[2])))


@FAST
@given(_int_tree)
def test_integer_arithmetic_matches_the_int64_model(tree):
    source = _render(tree)
    expected = _reference(tree)
    value = parse_script(source).evaluate(ScriptEnvironment(Blackboard()))
    assert type(value) is type(expected)
    assert value == expected or (math.isnan(value) and math.isnan(expected))


@FAST
@given(
    st.lists(st.integers(-50, 50), min_size=2, max_size=5),
    st.lists(st.sampled_from(tuple(_PY_CMP)), min_size=4, max_size=4),
)
def test_comparison_chains_mean_pairwise_and(numbers, ops):
    parts = [str(numbers[0])]
    for op, n in zip(ops, numbers[1:], strict=False):
        parts += [op, f"({n})"]
    pairs = zip(ops, numbers, numbers[1:], strict=False)
    expected = all(_PY_CMP[op](a, b) for op, a, b in pairs)
    value = parse_script(" ".join(parts)).evaluate(ScriptEnvironment(Blackboard()))
    assert value is expected
