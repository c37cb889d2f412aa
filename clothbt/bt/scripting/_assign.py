"""Compiling ``:=``, ``=`` and ``+= -= *= /=``: where scripts write the blackboard.

``x := x + 1`` and ``x += 1`` compile to one closure that looks the entry up once,
reads it, computes and writes it back.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from .._blackboard import _MISSING  # an entry's value before its first write
from .._errors import BlackboardError, ScriptRuntimeError
from . import _operators as ops
from ._access import unreadable
from ._ast import Assign, Binary, Literal, Name, Node
from ._fold import folded
from ._lexer import INT64_MAX, INT64_MIN
from ._operators import FAST_TYPES

if TYPE_CHECKING:
    from ._script import ScriptEnvironment

Evaluator = Callable[["ScriptEnvironment"], Any]
Compiler = Callable[[Node], Evaluator]


def _store(env: ScriptEnvironment, key: str, entry: Any, value: object) -> Any:
    if entry.type is None:
        # What `Blackboard.set` does for an untyped entry, without looking it up again.
        entry.value = value
        entry.sequence_id += 1
        return value
    value = _coerced(entry.type, key, value)
    try:
        env.blackboard.set(key, value)
    except BlackboardError as exc:
        raise ScriptRuntimeError(f"cannot assign {ops.describe(value)}: {exc}") from None
    return entry.value


def _coerced(type_: Any, key: str, value: object) -> object:
    """Numeric conversions BT.CPP's `Any::copyInto` does for typed entries."""
    if type_ is int and isinstance(value, float):
        if value.is_integer() and INT64_MIN <= value <= INT64_MAX:
            return int(value)
        raise ScriptRuntimeError(
            f"blackboard entry '{key}' has type int; cannot store float {value!r} "
            "(not a whole number within int64)"
        )
    if type_ is bool and type(value) in FAST_TYPES and value in (0, 1):
        return bool(value)
    if (type_ is int or type_ is float) and type(value) is bool:
        return type_(value)
    return value


def compile_assignment(node: Assign, compile_node: Compiler) -> Evaluator:
    key = node.key
    op = node.op
    self_update = _self_update(node)
    if self_update is not None:
        return _update(key, op, *self_update, compile_node)
    rhs = compile_node(node.value)
    if op == ":=":

        def assign_create(env: ScriptEnvironment) -> Any:
            value = rhs(env)
            if key in env.enums:
                raise _enum_target(key, op)
            entry = env.storage.get(key) or env.blackboard.get_entry(key)
            if entry is None:
                entry = env.blackboard.create_entry(key)
            if entry.type is None:
                entry.value = value
                entry.sequence_id += 1
                return value
            return _store(env, key, entry, value)

        return assign_create

    if op == "=":

        def assign_existing(env: ScriptEnvironment) -> Any:
            value = rhs(env)
            if key in env.enums:
                raise _enum_target(key, op)
            entry = env.storage.get(key) or env.blackboard.get_entry(key)
            if entry is None:
                raise _missing_target(key, op)
            if entry.type is None:
                entry.value = value
                entry.sequence_id += 1
                return value
            return _store(env, key, entry, value)

        return assign_existing

    return _update(key, op, op[0], node.value, compile_node)


def _self_update(node: Assign) -> tuple[str, Node] | None:
    """``x := x + e`` / ``x = x * e``: the operator and ``e``, else None."""
    value = folded(node.value)
    if (
        node.op in (":=", "=")
        and isinstance(value, Binary)
        and value.op in ops.ARITHMETIC
        and isinstance(value.left, Name)
        and value.left.key == node.key
    ):
        return value.op, value.right
    return None


def _update(
    key: str, op: str, symbol: str, operand_node: Node, compile_node: Compiler
) -> Evaluator:
    """``x op= e``, also used for ``x := x op e``: one entry lookup reads and writes."""
    fn = ops.ARITHMETIC[symbol]
    compound = op not in (":=", "=")
    operand_node = folded(operand_node)

    def unusable(entry: Any) -> ScriptRuntimeError:
        if not compound:
            return unreadable(key, entry)
        if entry is None:
            return _missing_target(key, op)
        return ScriptRuntimeError(f"blackboard entry '{key}' has no value yet; '{op}' needs one")

    def current_of(env: ScriptEnvironment) -> tuple[Any, Any]:
        if key in env.enums:
            raise _enum_target(key, op)
        entry = env.storage.get(key) or env.blackboard.get_entry(key)
        if entry is None or entry.value is _MISSING:
            raise unusable(entry)
        return entry, entry.value

    def combined(current: object, value: object) -> Any:
        if compound and symbol != "+" and (isinstance(current, str) or isinstance(value, str)):
            raise ScriptRuntimeError(
                f"operator '{op}' is not defined for strings, got {ops.describe(current)} "
                f"and {ops.describe(value)}"
            )
        return ops.arithmetic(symbol, current, value)

    if isinstance(operand_node, Literal) and type(operand_node.value) in FAST_TYPES:
        c: Any = operand_node.value
        if not (symbol == "/" and c == 0):
            plus = symbol == "+"

            def update_by_constant(env: ScriptEnvironment) -> Any:
                if key in env.enums:
                    raise _enum_target(key, op)
                entry = env.storage.get(key) or env.blackboard.get_entry(key)
                if entry is None:
                    raise unusable(entry)
                current = entry.value
                if type(current) in FAST_TYPES:
                    r = current + c if plus else fn(current, c)
                    if not INT64_MIN <= r <= INT64_MAX:
                        r = float(r)
                elif current is _MISSING:
                    raise unusable(entry)
                else:
                    r = combined(current, c)
                if entry.type is None:
                    entry.value = r
                    entry.sequence_id += 1
                    return r
                return _store(env, key, entry, r)

            return update_by_constant

    operand = compile_node(operand_node)

    def update(env: ScriptEnvironment) -> Any:
        value = operand(env)
        entry, current = current_of(env)
        if type(current) in FAST_TYPES and type(value) in FAST_TYPES and (value or symbol != "/"):
            r = fn(current, value)
            if not INT64_MIN <= r <= INT64_MAX:
                r = float(r)
        else:
            r = combined(current, value)
        return _store(env, key, entry, r)

    return update


def _enum_target(key: str, op: str) -> ScriptRuntimeError:
    return ScriptRuntimeError(
        f"'{key}' is a registered enum, not a blackboard key: it cannot be the target of '{op}'"
    )


def _missing_target(key: str, op: str) -> ScriptRuntimeError:
    return ScriptRuntimeError(
        f"the blackboard entry '{key}' doesn't exist yet; to create it use the operator "
        f"':=' instead of '{op}'"
    )
