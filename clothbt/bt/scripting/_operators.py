"""What the operators do to values: the general (slow) path of every operator.

The compiled closures handle plain ``int``/``float`` operands inline and call these
functions for everything else (bools, numeric enums, numpy scalars, strings, errors).
Every function raises `ScriptRuntimeError` with a message naming the operator and the
offending values; the caller adds the script's text.
"""

from __future__ import annotations

import enum
import numbers
import operator
import re
from collections.abc import Callable, Mapping
from typing import Any

from .._errors import ScriptRuntimeError
from .._limits import MAX_SCRIPT_STRING
from ._lexer import INT64_MAX, INT64_MIN

# Exact types whose Python arithmetic and comparisons already mean what BT.CPP's do;
# the compiled closures handle them inline and send everything else to this module.
FAST_TYPES = (int, float, bool)

# BT.CPP compares doubles with `abs(a - b) <= numeric_limits<float>::epsilon()`.
EQUALITY_EPSILON = 1.1920928955078125e-07

Number = int | float

_NUMBER_TEXT_RE = re.compile(r"\s*[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\s*\Z")
_HEX_TEXT_RE = re.compile(r"\s*[+-]?0[xX][0-9a-fA-F]+\s*\Z")


# -- value classification ----------------------------------------------------------------
def describe(value: object) -> str:
    """``int 3``, ``str 'abc'``: how a value is named in error messages."""
    text = repr(value)
    if len(text) > 40:
        text = text[:37] + "..."
    return f"{type(value).__name__} {text}"


def as_number(value: object) -> Number | None:
    """The number a value stands for (bools are 0/1, numeric enums their value), else None."""
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return float(value)
    if isinstance(value, enum.Enum):
        inner = value.value
        if isinstance(inner, (int, float)) and not isinstance(inner, bool):
            return inner
        return None
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        return float(value)
    return None


def as_text(value: object) -> str | None:
    """The string a value shows as in ``..`` (numbers in Python notation), else None."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, enum.Enum) and isinstance(value.value, str):
        return value.value
    number = as_number(value)
    if number is None:
        return None
    return str(number) if isinstance(number, int) else repr(number)


def fit_int64(value: Number) -> Number:
    """Integers leaving the int64 range become floats, as BT.CPP's doubles would."""
    if type(value) is int and not INT64_MIN <= value <= INT64_MAX:
        return float(value)
    return value


def string_to_number(text: str, enums: Mapping[str, int]) -> Number | None:
    """BT.CPP's `StringToDouble`: 'true'/'false', an enum name or a numeric literal."""
    if text == "true":
        return 1
    if text == "false":
        return 0
    if text in enums:
        return enums[text]
    if _NUMBER_TEXT_RE.match(text):
        stripped = text.strip()
        if any(c in stripped for c in ".eE") or len(stripped) > 19:
            return float(stripped)  # also sidesteps int()'s 4300-digit limit
        return int(stripped)
    if _HEX_TEXT_RE.match(text):
        return int(text.strip(), 16)
    return None


def truth(value: object, op: str) -> bool:
    """Truth of an operand of ``&&``, ``||``, ``!``: numbers and bools only (as BT.CPP)."""
    if type(value) is bool:
        return value
    number = as_number(value)
    if number is None:
        raise ScriptRuntimeError(
            f"operator '{op}' needs numbers or booleans, got {describe(value)}"
        )
    return number != 0


def condition_truth(value: object) -> bool:
    """Truth of a ternary condition: non-zero numbers and non-empty strings (as BT.CPP)."""
    if type(value) is bool:
        return value
    if isinstance(value, str):
        return len(value) > 0
    number = as_number(value)
    if number is None:
        raise ScriptRuntimeError(
            f"the condition of '? :' must be a number, a boolean or a string, got {describe(value)}"
        )
    return number != 0


# -- operators ---------------------------------------------------------------------------
ARITHMETIC: dict[str, Callable[[Number, Number], Number]] = {
    "+": operator.add,
    "-": operator.sub,
    "*": operator.mul,
    "/": operator.truediv,
}


def arithmetic(op: str, left: object, right: object) -> object:
    """``+ - * /`` on numbers; ``+`` also joins two strings."""
    if op == "+" and isinstance(left, str) and isinstance(right, str):
        return joined(left, right)
    a = as_number(left)
    b = as_number(right)
    if a is None or b is None:
        need = "two numbers or two strings" if op == "+" else "two numbers"
        hint = " (use '..' to join a string and a number)" if op == "+" else ""
        raise ScriptRuntimeError(
            f"operator '{op}' needs {need}, got {describe(left)} and {describe(right)}{hint}"
        )
    if op == "/" and b == 0:
        raise ScriptRuntimeError(f"division by zero in {describe(left)} / {describe(right)}")
    return fit_int64(ARITHMETIC[op](a, b))


def concat(left: object, right: object) -> str:
    a = as_text(left)
    b = as_text(right)
    if a is None or b is None:
        raise ScriptRuntimeError(
            f"operator '..' needs strings or numbers, got {describe(left)} and {describe(right)}"
        )
    return joined(a, b)


def joined(a: str, b: str) -> str:
    """a + b, refused past MAX_SCRIPT_STRING characters (a script doubling a string in a
    loop would otherwise fill the memory, and then every log that records it)."""
    if len(a) + len(b) > MAX_SCRIPT_STRING:
        raise ScriptRuntimeError(
            f"a string of {len(a) + len(b):,} characters is longer than the limit of "
            f"{MAX_SCRIPT_STRING:,} a script may build; keep large data out of the blackboard"
        )
    return a + b


def to_int64(value: object, op: str) -> int:
    number = as_number(value)
    if number is None:
        raise ScriptRuntimeError(f"operator '{op}' needs integers, got {describe(value)}")
    if isinstance(number, float):
        if not number.is_integer():
            raise ScriptRuntimeError(
                f"operator '{op}' needs integers, got {describe(value)} (not a whole number)"
            )
        number = int(number)
    if not INT64_MIN <= number <= INT64_MAX:
        raise ScriptRuntimeError(
            f"operator '{op}' needs 64-bit integers, {describe(value)} is out of range"
        )
    return number


BITWISE: dict[str, Callable[[int, int], int]] = {
    "&": operator.and_,
    "|": operator.or_,
    "^": operator.xor,
}


def bitwise(op: str, left: object, right: object) -> int:
    return BITWISE[op](to_int64(left, op), to_int64(right, op))


def negate(value: object) -> Number:
    number = as_number(value)
    if number is None:
        raise ScriptRuntimeError(f"unary '-' needs a number, got {describe(value)}")
    return fit_int64(-number)


def complement(value: object) -> int:
    return ~to_int64(value, "~")


def logical_not(value: object) -> bool:
    return not truth(value, "!")


def binary(op: str, left: object, right: object) -> object:
    """Any non-comparison binary operator, both operands evaluated (used for folding)."""
    if op in ARITHMETIC:
        return arithmetic(op, left, right)
    if op == "..":
        return concat(left, right)
    if op in BITWISE:
        return bitwise(op, left, right)
    if op == "&&":
        return truth(left, op) and truth(right, op)
    return truth(left, op) or truth(right, op)


UNARY: dict[str, Callable[[object], object]] = {"-": negate, "~": complement, "!": logical_not}


# -- comparisons -------------------------------------------------------------------------
def equal(a: object, b: object) -> bool:
    """Equality of two comparable operands; floats within BT.CPP's epsilon are equal."""
    if a == b:
        return True
    if type(a) is float or type(b) is float:
        return abs(a - b) <= EQUALITY_EPSILON  # type: ignore[operator]
    return False


def not_equal(a: object, b: object) -> bool:
    return not equal(a, b)


ORDERING: dict[str, Callable[[Any, Any], Any]] = {
    "==": equal,
    "!=": not_equal,
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
}


def comparable(op: str, left: object, right: object, enums: Mapping[str, int]) -> tuple:
    """The operands as two numbers or two strings; a string meeting a number is converted."""
    if isinstance(left, str) and isinstance(right, str):
        return left, right
    a = as_number(left)
    b = as_number(right)
    if a is not None and b is not None:
        return a, b
    if a is not None and isinstance(right, str):
        b = string_to_number(right, enums)
        if b is not None:
            return a, b
        raise ScriptRuntimeError(
            f"operator '{op}' cannot compare {describe(left)} with {describe(right)}: "
            "the string is not a number, true/false or a registered enum"
        )
    if b is not None and isinstance(left, str):
        a = string_to_number(left, enums)
        if a is not None:
            return a, b
        raise ScriptRuntimeError(
            f"operator '{op}' cannot compare {describe(left)} with {describe(right)}: "
            "the string is not a number, true/false or a registered enum"
        )
    raise ScriptRuntimeError(
        f"operator '{op}' cannot compare {describe(left)} with {describe(right)}: "
        "only numbers and strings can be compared"
    )


def compare(op: str, left: object, right: object, enums: Mapping[str, int]) -> bool:
    a, b = comparable(op, left, right, enums)
    return ORDERING[op](a, b)
