"""Conversion of XML attribute strings to typed port values, as BehaviorTree.CPP spells them.

`make_converter(T)` builds once, per port, a function `str -> T` that raises `ValueError`
with a message saying what was expected. Supported: str, int, float, bool, NodeStatus,
`enum.Enum` subclasses, `list[T]` and `tuple[T, ...]` written `a;b;c`, classes with a
`from_string` classmethod, pydantic models, anything registered with
`register_string_converter`, and for every type a ``json:`` prefix that parses JSON.
"""

from __future__ import annotations

import enum
import json
import re
import typing
from collections.abc import Callable, Mapping
from typing import Any

from ._limits import MAX_JSON_NESTING
from ._status import NodeStatus

Converter = Callable[[str], Any]

_INT_RE = re.compile(r"[+-]?\d+\Z")
_HEX_RE = re.compile(r"[+-]?0[xX][0-9a-fA-F]+\Z")
_TRUE = frozenset({"1", "true", "True", "TRUE"})
_FALSE = frozenset({"0", "false", "False", "FALSE"})

_custom: dict[Any, Converter] = {}


def register_string_converter(type_: Any, converter: Converter) -> None:
    """Teach every port of `type_` to read its value from an XML string."""
    _custom[type_] = converter


def parse_int(text: str) -> int:
    s = text.strip()
    if _INT_RE.match(s):
        return int(s)
    if _HEX_RE.match(s):
        return int(s, 16)
    raise ValueError(f"'{text}' is not an integer")


def parse_float(text: str) -> float:
    try:
        return float(text.strip())
    except ValueError:
        raise ValueError(f"'{text}' is not a number") from None


def parse_bool(text: str) -> bool:
    s = text.strip()
    if s in _TRUE:
        return True
    if s in _FALSE:
        return False
    raise ValueError(f"'{text}' is not a bool (use true/false, True/False, TRUE/FALSE, 1/0)")


def parse_status(text: str) -> NodeStatus:
    try:
        return NodeStatus[text.strip()]
    except KeyError:
        names = ", ".join(s.name for s in NodeStatus)
        raise ValueError(f"'{text}' is not a NodeStatus ({names})") from None


def _enum_converter(enum_type: type[enum.Enum]) -> Converter:
    def convert(text: str) -> enum.Enum:
        s = text.strip()
        if s in enum_type.__members__:
            return enum_type[s]
        try:
            return enum_type(parse_int(s))
        except ValueError:
            pass
        names = ", ".join(enum_type.__members__)
        raise ValueError(f"'{text}' is not a {enum_type.__name__} ({names})")

    return convert


def _sequence_converter(item: Converter, kind: type) -> Converter:
    def convert(text: str) -> Any:
        if text.strip() == "":
            return kind()
        return kind(item(part) for part in text.split(";"))

    return convert


def json_nesting(text: str) -> int:
    """How deeply brackets nest in JSON text (outside strings)."""
    depth = deepest = 0
    in_string = escaped = False
    for char in text:
        if in_string:
            if escaped:
                escaped = False
            elif char == "\\":
                escaped = True
            elif char == '"':
                in_string = False
        elif char == '"':
            in_string = True
        elif char in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif char in "]}":
            depth -= 1
    return deepest


def _json_wrapper(type_: Any, inner: Converter | None) -> Converter:
    def convert(text: str) -> Any:
        if text.startswith("json:"):
            nesting = json_nesting(text)
            if nesting > MAX_JSON_NESTING:
                raise ValueError(
                    f"the json literal nests {nesting} levels deep, more than the limit of "
                    f"{MAX_JSON_NESTING}"
                )
            try:
                value = json.loads(text[5:])
            except json.JSONDecodeError as exc:
                raise ValueError(f"invalid json literal: {exc}") from None
            if hasattr(type_, "model_validate"):
                return type_.model_validate(value)
            return value
        if inner is None:
            return text
        return inner(text)

    return convert


def _base_converter(type_: Any) -> Converter | None:
    """None means "keep the string" (untyped or str ports)."""
    if type_ in _custom:
        return _custom[type_]
    if type_ is None or type_ is Any or type_ is str or type_ is object:
        return None
    if type_ is bool:
        return parse_bool
    if type_ is int:
        return parse_int
    if type_ is float:
        return parse_float
    if type_ is NodeStatus:
        return parse_status
    origin = typing.get_origin(type_)
    if origin in (list, tuple):
        args = typing.get_args(type_)
        item_type = args[0] if args else str
        item = _base_converter(item_type) or str
        return _sequence_converter(item, origin)
    if isinstance(type_, type) and issubclass(type_, enum.Enum):
        return _enum_converter(type_)
    from_string = getattr(type_, "from_string", None)
    if callable(from_string):
        return from_string
    if hasattr(type_, "model_validate_json"):
        return type_.model_validate_json
    return None


_INT_LITERAL = re.compile(r"-?[0-9]+\Z")
_FLOAT_LITERAL = re.compile(r"-?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z")
_INT64 = range(-(2**63), 2**63)


def subtree_literal_number(text: str) -> int | float | None:
    """The number BT.CPP 4.10 keeps for a SubTree's literal port value, or None (text).

    The whole text must be a number, without '+' or spaces: an integer that fits in 64
    bits is an int; anything else written as a decimal number (a '.', an exponent, or an
    integer too large for 64 bits) a float (double).
    """
    if len(text) > 400 or not _FLOAT_LITERAL.match(text):
        return None
    if _INT_LITERAL.match(text) and len(text) <= 20:
        value = int(text)
        if value in _INT64:
            return value
    number = float(text)
    return number if number - number == 0.0 else None  # inf stays text


def make_converter(type_: Any) -> Converter:
    return _json_wrapper(type_, _base_converter(type_))


def converts_strings(type_: Any) -> bool:
    """True when a string value must be converted to get a value of `type_`."""
    return _base_converter(type_) is not None


def type_name(type_: Any) -> str:
    """Name of a port type as written in a TreeNodesModel."""
    if type_ is None or type_ is Any:
        return "AnyTypeAllowed"
    if typing.get_origin(type_) is not None:
        return repr(type_).replace("typing.", "")
    return getattr(type_, "__name__", repr(type_))


_NAMED_TYPES: Mapping[str, Any] = {
    "int": int, "unsigned": int, "unsigned int": int, "long": int, "int64_t": int,
    "uint64_t": int, "int32_t": int, "uint32_t": int, "size_t": int,
    "float": float, "double": float,
    "bool": bool,
    "str": str, "string": str, "std::string": str,
    "NodeStatus": NodeStatus, "BT::NodeStatus": NodeStatus,
    "AnyTypeAllowed": None, "BT::AnyTypeAllowed": None, "": None,
}  # fmt: skip


def type_from_name(name: str) -> Any:
    """The Python type of a port type written in a TreeNodesModel (C++ or Python spelling)."""
    return _NAMED_TYPES.get(name.strip(), None)


def is_instance_of(value: Any, type_: Any) -> bool:
    """Loose isinstance used for blackboard type checks (ints are floats, generics by origin)."""
    if type_ is None or type_ is Any:
        return True
    if type_ is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if type_ is int:
        return isinstance(value, int) and not isinstance(value, bool)
    origin = typing.get_origin(type_)
    if origin is not None:
        return isinstance(value, origin)
    if isinstance(type_, type):
        return isinstance(value, type_)
    return True
