"""Compile a syntax tree into nested Python closures, once, at load time.

Each closure takes the `ScriptEnvironment` and returns a value. Shapes that scripts use
every tick (``x + 1``, ``x < 3``) get closures that read the key and compute on plain
``int``/``float``/``bool`` inline; anything unusual falls back to `_operators`.
Operators on literals only (``-1``, ``2 * 3``) are folded to constants first.
"""

from __future__ import annotations

import operator
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from .._blackboard import _MISSING  # an entry's value before its first write
from .._limits import MAX_SCRIPT_STRING
from . import _operators as ops
from ._access import reader, unreadable
from ._assign import compile_assignment
from ._ast import Assign, Binary, Compare, Literal, Name, Node, Ternary, Unary
from ._fold import folded
from ._lexer import INT64_MAX, INT64_MIN
from ._operators import FAST_TYPES

if TYPE_CHECKING:
    from ._script import ScriptEnvironment

Evaluator = Callable[["ScriptEnvironment"], Any]

_EPS = ops.EQUALITY_EPSILON


def compile_statements(statements: list[Node]) -> Evaluator:
    compiled = [compile_node(s) for s in statements]
    if len(compiled) == 1:
        return compiled[0]
    head = tuple(compiled[:-1])
    last = compiled[-1]

    def run_all(env: ScriptEnvironment) -> Any:
        for statement in head:
            statement(env)
        return last(env)

    return run_all


def compile_node(node: Node) -> Evaluator:
    node = folded(node)
    if isinstance(node, Literal):
        return _constant(node.value)
    if isinstance(node, Name):
        return reader(node.key)
    if isinstance(node, Unary):
        return _unary(node)
    if isinstance(node, Binary):
        if node.op == "&&" or node.op == "||":
            return _logical(node)
        if node.op in ops.ARITHMETIC:
            return _arithmetic(node)
        return _generic_binary(node)
    if isinstance(node, Compare):
        return _comparison(node)
    if isinstance(node, Ternary):
        return _ternary(node)
    if isinstance(node, Assign):
        return compile_assignment(node, compile_node)
    raise TypeError(f"unknown script node {node!r}")


def _constant(value: object) -> Evaluator:
    def constant(env: ScriptEnvironment) -> Any:
        return value

    return constant


# -- operators ---------------------------------------------------------------------------
def _arithmetic(node: Binary) -> Evaluator:
    op = node.op
    fn = ops.ARITHMETIC[op]
    slow = ops.arithmetic
    right_node = folded(node.right)
    left_node = folded(node.left)

    if isinstance(right_node, Literal) and type(right_node.value) in FAST_TYPES:
        c: Any = right_node.value
        if op == "/" and c == 0:
            pass  # general closure below reports the division by zero
        elif isinstance(left_node, Name):
            key = left_node.key

            def key_op_constant(env: ScriptEnvironment) -> Any:
                enums = env.enums
                if key in enums:
                    a = enums[key]
                else:
                    entry = env.storage.get(key) or env.blackboard.get_entry(key)
                    if entry is None or entry.value is _MISSING:
                        raise unreadable(key, entry)
                    a = entry.value
                if type(a) in FAST_TYPES:
                    r = fn(a, c)
                    if INT64_MIN <= r <= INT64_MAX:
                        return r
                    return float(r)
                return slow(op, a, c)

            return key_op_constant
        else:
            left = compile_node(left_node)

            def expr_op_constant(env: ScriptEnvironment) -> Any:
                a = left(env)
                if type(a) in FAST_TYPES:
                    r = fn(a, c)
                    if INT64_MIN <= r <= INT64_MAX:
                        return r
                    return float(r)
                return slow(op, a, c)

            return expr_op_constant

    left = compile_node(left_node)
    right = compile_node(right_node)

    def expr_op_expr(env: ScriptEnvironment) -> Any:
        a = left(env)
        b = right(env)
        if type(a) in FAST_TYPES and type(b) in FAST_TYPES and (b or op != "/"):
            r = fn(a, b)
            if INT64_MIN <= r <= INT64_MAX:
                return r
            return float(r)
        return slow(op, a, b)

    return expr_op_expr


def _generic_binary(node: Binary) -> Evaluator:
    op = node.op
    left = compile_node(node.left)
    right = compile_node(node.right)
    if op == "..":
        concat = ops.concat

        def join(env: ScriptEnvironment) -> Any:
            a = left(env)
            b = right(env)
            if type(a) is str and type(b) is str and len(a) + len(b) <= MAX_SCRIPT_STRING:
                return a + b
            return concat(a, b)  # converts numbers, refuses strings over the limit

        return join

    bitwise = ops.bitwise

    def bits(env: ScriptEnvironment) -> Any:
        return bitwise(op, left(env), right(env))

    return bits


def _logical(node: Binary) -> Evaluator:
    op = node.op
    left = compile_node(node.left)
    right = compile_node(node.right)
    truth = ops.truth
    if op == "&&":

        def logical_and(env: ScriptEnvironment) -> Any:
            a = left(env)
            if not (a if type(a) is bool else truth(a, op)):
                return False
            b = right(env)
            return b if type(b) is bool else truth(b, op)

        return logical_and

    def logical_or(env: ScriptEnvironment) -> Any:
        a = left(env)
        if a if type(a) is bool else truth(a, op):
            return True
        b = right(env)
        return b if type(b) is bool else truth(b, op)

    return logical_or


def _unary(node: Unary) -> Evaluator:
    operand = compile_node(node.operand)
    if node.op == "!":
        truth = ops.truth

        def logical_not(env: ScriptEnvironment) -> Any:
            v = operand(env)
            return not (v if type(v) is bool else truth(v, "!"))

        return logical_not

    fn = ops.UNARY[node.op]

    def unary(env: ScriptEnvironment) -> Any:
        return fn(operand(env))

    return unary


def _ternary(node: Ternary) -> Evaluator:
    condition = compile_node(node.condition)
    then = compile_node(node.then)
    otherwise = compile_node(node.otherwise)
    truth = ops.condition_truth

    def ternary(env: ScriptEnvironment) -> Any:
        c = condition(env)
        if c if type(c) is bool else truth(c):
            return then(env)
        return otherwise(env)

    return ternary


_ORDER_FAST: dict[str, Callable[[Any, Any], bool]] = {
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
}


def _comparison(node: Compare) -> Evaluator:
    if len(node.ops) == 1:
        return _single_comparison(node.ops[0], node.operands[0], node.operands[1])
    operands = tuple(compile_node(n) for n in node.operands)
    chain = tuple(zip(node.ops, operands[1:], strict=True))
    first = operands[0]
    compare = ops.compare

    def chained(env: ScriptEnvironment) -> Any:
        a = first(env)
        for op, right in chain:
            b = right(env)
            if not compare(op, a, b, env.enums):
                return False
            a = b
        return True

    return chained


def _single_comparison(op: str, left_node: Node, right_node: Node) -> Evaluator:
    left = compile_node(left_node)
    right = compile_node(right_node)
    compare = ops.compare
    if op == "==" or op == "!=":
        expect = op == "=="

        def equality(env: ScriptEnvironment) -> Any:
            a = left(env)
            b = right(env)
            if type(a) in FAST_TYPES and type(b) in FAST_TYPES:
                if a == b:
                    return expect
                if (type(a) is float or type(b) is float) and abs(a - b) <= _EPS:
                    return expect
                return not expect
            return compare(op, a, b, env.enums)

        return equality

    fn = _ORDER_FAST[op]

    def ordering(env: ScriptEnvironment) -> Any:
        a = left(env)
        b = right(env)
        if type(a) in FAST_TYPES and type(b) in FAST_TYPES:
            return fn(a, b)
        return compare(op, a, b, env.enums)

    return ordering
