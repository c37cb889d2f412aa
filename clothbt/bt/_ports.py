"""Port declarations: what a node reads from and writes to the blackboard.

An input port may declare a constraint on its value, checked on every value the port
gets (literals when the tree loads, blackboard values when the node reads them):

    InputPort("alpha", float, 0.1, "Broyden update rate", range="(0, 1]")
    InputPort("mode", str, "fast", choices=("fast", "safe"))

`range` is an interval in the usual notation: `[` and `]` include the bound, `(` and `)`
exclude it, `inf` (or `-inf`) leaves a side open: "(0, 1]", "[0, inf)", "[1, 10]". A
tuple `(low, high)` is the closed interval, None for an open side. An input port with no
default is required: a tree that does not set it does not load, unless the port is
declared `optional=True` (the node then reads it with `get_input(name, fallback)`).
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass
from enum import Enum
from typing import Any

from ._convert import type_name


class PortDirection(Enum):
    INPUT = "input_port"
    OUTPUT = "output_port"
    INOUT = "inout_port"


class _NoDefault:
    __slots__ = ()

    def __repr__(self) -> str:
        return "NO_DEFAULT"


NO_DEFAULT: Any = _NoDefault()

_INTERVAL = re.compile(r"\s*([\[(])\s*([^,\s]+)\s*,\s*([^,\s\])]+)\s*([\])])\s*\Z")


@dataclass(frozen=True)
class Interval:
    """A range of numbers; `low`/`high` are -inf/inf for an open side."""

    low: float
    high: float
    low_closed: bool = True
    high_closed: bool = True

    @classmethod
    def parse(cls, spec: str | tuple[float | None, float | None]) -> Interval:
        if isinstance(spec, tuple):
            if len(spec) != 2:
                raise ValueError(f"range {spec!r}: give (low, high)")
            low, high = spec
            return cls._checked(-math.inf if low is None else float(low),
                                math.inf if high is None else float(high), True, True)  # fmt: skip
        match = _INTERVAL.match(spec) if isinstance(spec, str) else None
        if match is None:
            raise ValueError(f"range {spec!r}: write an interval such as '(0, 1]' or '[0, inf)'")
        left, low_text, high_text, right = match.groups()
        try:
            bounds = float(low_text), float(high_text)
        except ValueError:
            raise ValueError(f"range {spec!r}: the bounds must be numbers (or inf)") from None
        return cls._checked(*bounds, left == "[", right == "]")

    @classmethod
    def _checked(cls, low: float, high: float, low_closed: bool, high_closed: bool) -> Interval:
        if math.isnan(low) or math.isnan(high) or low > high:
            raise ValueError(f"range: low {low} must not be above high {high}")
        return cls(low, high, low_closed and low != -math.inf, high_closed and high != math.inf)

    def __contains__(self, value: object) -> bool:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return False
        low_ok = value >= self.low if self.low_closed else value > self.low
        high_ok = value <= self.high if self.high_closed else value < self.high
        return low_ok and high_ok

    def __str__(self) -> str:
        def bound(x: float) -> str:
            if math.isinf(x):
                return "inf" if x > 0 else "-inf"
            return f"{x:g}"

        left = "[" if self.low_closed else "("
        right = "]" if self.high_closed else ")"
        return f"{left}{bound(self.low)}, {bound(self.high)}{right}"


@dataclass(frozen=True)
class PortInfo:
    """One declared port. `type` None accepts anything (BT.CPP's AnyTypeAllowed).

    `default` is used when the XML does not set the port: a value of `type`, a string to
    convert, or a blackboard pointer such as ``"{key}"``. `script` marks ports whose value
    is a script parsed at load time (Script's `code`, Precondition's `if`). `range` and
    `choices` constrain an input's value; `optional` lets an input without a default be
    left unset.
    """

    name: str
    direction: PortDirection
    type: Any = None
    default: Any = NO_DEFAULT
    description: str = ""
    script: bool = False
    range: Interval | None = None
    choices: tuple[Any, ...] | None = None
    optional: bool = False

    @property
    def has_default(self) -> bool:
        return self.default is not NO_DEFAULT

    @property
    def required(self) -> bool:
        """An input the XML must set: no default, not optional."""
        return (
            self.direction is not PortDirection.OUTPUT
            and not self.has_default
            and not self.optional
        )

    @property
    def type_name(self) -> str:
        return type_name(self.type)

    @property
    def constraint(self) -> str:
        """The constraint in words ("in (0, 1]", "one of fast, safe"), or ""."""
        if self.range is not None:
            return f"in {self.range}"
        if self.choices is not None:
            return "one of " + ", ".join(_as_text(c) for c in self.choices)
        return ""

    def violation(self, value: Any) -> str | None:
        """Why `value` breaks the port's constraint, or None when it is acceptable."""
        if self.range is not None and value not in self.range:
            return f"must be {self.constraint}, got {_as_text(value)}"
        if self.choices is not None and value not in self.choices:
            return f"must be {self.constraint}, got {_as_text(value)}"
        return None

    def default_as_text(self) -> str | None:
        if not self.has_default:
            return None
        return _as_text(self.default)


def _as_text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Enum):
        return value.name
    if isinstance(value, (list, tuple)):
        return ";".join(str(x) for x in value)
    return str(value)


def InputPort(
    name: str, type: Any = None, default: Any = NO_DEFAULT, description: str = "", *,
    script: bool = False, range: str | tuple | None = None, choices: Iterable[Any] | None = None,
    optional: bool = False,
) -> PortInfo:  # fmt: skip
    """An input port. `range` ("(0, 1]") or `choices` constrain its value (see the module
    docstring); `optional=True` lets a port without a default be left unset."""
    return PortInfo(
        name, PortDirection.INPUT, type, default, description, script,
        Interval.parse(range) if range is not None else None,
        tuple(choices) if choices is not None else None, optional,
    )  # fmt: skip


def OutputPort(
    name: str, type: Any = None, default: Any = NO_DEFAULT, description: str = ""
) -> PortInfo:
    return PortInfo(name, PortDirection.OUTPUT, type, default, description)


def BidirectionalPort(
    name: str, type: Any = None, default: Any = NO_DEFAULT, description: str = "", *,
    optional: bool = False,
) -> PortInfo:  # fmt: skip
    return PortInfo(name, PortDirection.INOUT, type, default, description, optional=optional)


def blackboard_pointer(text: str) -> str | None:
    """The key of ``{key}`` (``{=}`` gives ``"="``), or None when `text` is a literal."""
    s = text.strip()
    if len(s) >= 3 and s[0] == "{" and s[-1] == "}":
        return s[1:-1].strip()
    return None


def entry_key(config) -> str:
    """The blackboard key an `entry` port names, written ``key`` or ``{key}``."""
    binding = config.inputs.get("entry")
    raw = "" if binding is None else (binding.key or str(binding.value))
    return blackboard_pointer(raw) or raw
