"""`parse_script` → `Script`: parsed and compiled once, evaluated every tick."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from .._blackboard import Blackboard
from .._convert import parse_bool
from .._errors import ScriptRuntimeError
from ._ast import names_in
from ._compile import compile_statements
from ._operators import as_number, describe
from ._parser import parse_statements

# What a compiled script may raise while it runs (Script.failure turns them into messages).
FAILURES = (ScriptRuntimeError, ArithmeticError, TypeError, ValueError)


class ScriptEnvironment:
    """Where a script runs: the blackboard of its node and the registered scripting enums.

    Build it once per tree (or per subtree blackboard) and reuse it: the enum table is
    copied here so evaluation does not depend on the caller's mapping afterwards.
    """

    __slots__ = ("blackboard", "enums", "storage")

    def __init__(self, blackboard: Blackboard, enums: Mapping[str, int] | None = None):
        self.blackboard = blackboard
        self.enums: dict[str, int] = dict(enums) if enums else {}
        # The blackboard's own entries (the dict is never replaced): a script reads a key
        # there first, and asks the blackboard (remapping, the root's @keys) only if absent.
        self.storage = blackboard._storage

    def __repr__(self) -> str:
        return f"ScriptEnvironment({self.blackboard!r}, enums={self.enums!r})"


class Script:
    """A compiled script. `evaluate` returns the value of the last statement;
    `evaluate_condition` reads it as a boolean (preconditions, ScriptCondition)."""

    __slots__ = ("_run", "source", "variables")

    def __init__(self, source: str):
        statements = parse_statements(source)
        self.source = source
        self.variables: frozenset[str] = frozenset().union(*(names_in(s) for s in statements))
        self._run = compile_statements(statements)

    def evaluate(self, env: ScriptEnvironment) -> Any:
        """Run the script; failures raise `ScriptRuntimeError` naming the script."""
        try:
            return self._run(env)
        except FAILURES as exc:
            raise self.failure(exc) from (None if isinstance(exc, ScriptRuntimeError) else exc)

    @property
    def runner(self) -> Callable[[ScriptEnvironment], Any]:
        """The compiled script itself, for callers that catch FAILURES and report them
        with `failure()` (one call less per evaluation than `evaluate`)."""
        return self._run

    def failure(self, exc: Exception) -> ScriptRuntimeError:
        """The error `evaluate` raises for `exc` (one of FAILURES)."""
        if isinstance(exc, ScriptRuntimeError):
            return ScriptRuntimeError(f"Error in script '{self.source}': {exc}")
        # Values of foreign types (huge ints, odd numeric classes) can still fail in
        # Python's own operators; report them like every other script error.
        return ScriptRuntimeError(f"Error in script '{self.source}': {type(exc).__name__}: {exc}")

    def evaluate_condition(self, env: ScriptEnvironment) -> bool:
        """Run the script and read its value as BT.CPP's ``Any::cast<bool>`` does.

        Numbers are true when non-zero; strings must spell a boolean (``true``/``false``,
        ``True``/``False``, ``TRUE``/``FALSE``, ``1``/``0``), so a key holding the text
        ``'false'`` is false, not Python-truthy. Anything else is a `ScriptRuntimeError`.
        """
        value = self.evaluate(env)
        if type(value) is bool:
            return value
        if isinstance(value, str):
            try:
                return parse_bool(value)
            except ValueError as exc:
                raise ScriptRuntimeError(
                    f"Error in script '{self.source}': its value is not a condition: {exc}"
                ) from None
        number = as_number(value)
        if number is None:
            raise ScriptRuntimeError(
                f"Error in script '{self.source}': its value is not a condition: "
                f"{describe(value)} is neither a number, a boolean nor a boolean string"
            )
        return number != 0

    def __repr__(self) -> str:
        return f"Script({self.source!r})"


def parse_script(source: str) -> Script:
    """Parse and compile `source`; raises `ScriptSyntaxError` if it is not a valid script."""
    return Script(source)
