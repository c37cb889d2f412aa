"""BehaviorTree.CPP 4 scripting language (``Script``, ``_skipIf``, ``Precondition``...).

Usage::

    code = parse_script("x := x + 1; msg := 'a' .. 'b'")   # once, at load time
    env = ScriptEnvironment(blackboard, enums={"RED": 0, "GREEN": 1})
    value = code.evaluate(env)                             # every tick

`parse_script` raises `ScriptSyntaxError`; `Script.evaluate` raises only
`ScriptRuntimeError`, its message starting ``Error in script '<source>': ``.
`Script.variables` lists every name the script reads or writes, as written (``@key``
keeps its ``@``); it includes enum names, which are only known at evaluation time, so
a validator should subtract the registered enums.

Language (BT.CPP 4.9's grammar and binding powers, see `_parser`):

- literals: ``42``, ``0x2A``, ``3.14``, ``1e-3``, ``'text'`` or ``"text"`` (no escapes),
  ``true``/``false``, registered enum names; ``key`` / ``@key`` (root blackboard).
- ``:=`` creates the entry; ``=`` requires it to exist; ``+= -= *= /=``.
- ``+ - * /``, unary ``-``, ``..`` (string concatenation), ``& | ^ ~`` (64-bit ints),
  ``&& || !``, ``== != < <= > >=`` with chaining, ``c ? a : b``, ``( )``,
  statements separated by ``;`` (empty statements allowed, an empty script is not).

Semantics and where they differ from BT.CPP (whose values are all `double`):

- Values stay Python values: integer literals and integer arithmetic give ``int``,
  reals and ``/`` give ``float``, comparisons and ``&& || !`` give ``bool``. An integer
  result outside int64 becomes a ``float`` (what BT.CPP's double would hold), so
  repeated ``x *= x`` cannot grow without bound. Bitwise operators need whole numbers
  within int64 (``5.0 & 1`` is fine, ``5.5 & 1`` is an error) and return ``int``.
- Booleans and enum members with numeric values count as numbers (``true + 1 == 2``).
- Strings and numbers: ``+`` needs two numbers or two strings (BT.CPP: "Operation not
  permitted"), so ``'3' + 1`` is an error; ``..`` joins strings and numbers
  (``'n=' .. 3`` is ``'n=3'``; floats are written as Python's ``repr``, booleans as
  ``true``/``false``; BT.CPP returns nothing for two numbers, here ``1 .. 2`` is '12').
  Comparing a string with a number converts the string as BT.CPP's `StringToDouble`:
  ``'true'``/``'false'``, a registered enum name, or a numeric literal, so
  ``'3' == 3`` and ``'RED' == RED`` are true; any other string is an error.
  Two strings compare lexicographically; other types cannot be compared.
- ``==`` on floats uses BT.CPP's tolerance, ``abs(a - b) <= 1.19e-7`` (float epsilon).
- Enum names shadow blackboard keys when read (as BT.CPP); assigning to one is an
  error here (BT.CPP silently writes a key that can never be read back).
- ``&&`` and ``||`` short-circuit (BT.CPP evaluates both sides); their operands must
  be numbers or booleans (strings are an error, as in BT.CPP). A ternary condition may
  also be a string: non-empty is true (as BT.CPP).
- Division by zero is a `ScriptRuntimeError` (BT.CPP yields inf).
- The right-hand side is evaluated before the target entry is looked up or created,
  so a failing ``x := ...`` leaves the blackboard unchanged.
- Assigning to an untyped entry stores any value (the blackboard's typing rule: types
  come from ports only), whereas BT.CPP refuses to change the type of a non-empty entry.
  Typed entries convert strings with the port's converter, accept integral floats into
  ``int`` entries and refuse fractions, as BT.CPP's ``Any::copyInto``.
- Stricter syntax than BT.CPP 4.9: statements must be separated by ``;`` (4.9 also
  accepts ``a:=1 b:=2``), a non-key assignment target (``3 = 1``) is a syntax error
  rather than a runtime error, integer literals must fit in int64, and nesting deeper
  than 64 levels is refused so evaluation never approaches Python's recursion limit.
"""

from __future__ import annotations

from ._parser import MAX_DEPTH
from ._script import FAILURES, Script, ScriptEnvironment, parse_script

__all__ = ["FAILURES", "MAX_DEPTH", "Script", "ScriptEnvironment", "parse_script"]
