"""Exception hierarchy of the behavior-tree engine: one root, `BehaviorTreeError`."""

from __future__ import annotations

from ..errors import ClothbtError
from ._limits import capped


class BehaviorTreeError(ClothbtError):
    """Root of every error raised by `clothbt.bt`. Its text is capped in length
    (MAX_MESSAGE characters): a hostile file cannot make an error message huge."""

    def __str__(self) -> str:
        return capped(super().__str__())


class TreeLoadError(BehaviorTreeError):
    """A tree file or text could not be loaded.

    `file` and `line` locate the problem when known; `message` says what is wrong.
    The string form reads like BehaviorTree.CPP's: ``trees/x.xml: Error at line 12: ...``.
    """

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None):
        self.message = capped(message)
        self.file = file
        self.line = line
        super().__init__(self._format())

    def _format(self) -> str:
        where = f"{self.file}: " if self.file else ""
        at = f"Error at line {self.line}: " if self.line is not None else ""
        return f"{where}{at}{self.message}"

    def describe(self) -> str:
        """``file:line: message``: how `clothbt validate` and `clothbt run` print it."""
        where = self.file or "<text>"
        return f"{where}:{self.line}: {self.message}" if self.line else f"{where}: {self.message}"

    def located(self, *, file: str | None = None, line: int | None = None) -> TreeLoadError:
        """Fill in a location the raiser did not know."""
        if self.file is None and file is not None:
            self.file = file
        if self.line is None and line is not None:
            self.line = line
        self.args = (self._format(),)
        return self


class RegistrationError(BehaviorTreeError):
    """A node type could not be registered (duplicate ID, bad manifest)."""


class PortError(BehaviorTreeError):
    """A port was read or written in a way its declaration does not allow."""


class BlackboardError(BehaviorTreeError):
    """A blackboard entry is missing or was given a value of the wrong type."""


class ScriptError(BehaviorTreeError):
    """Base of scripting errors."""


class ScriptSyntaxError(ScriptError):
    """A script could not be parsed. `position` is the 0-based character offset."""

    def __init__(self, message: str, source: str = "", position: int | None = None):
        self.message = message
        self.source = source
        self.position = position
        detail = message
        if source:
            detail += f" in script '{source}'"
            if position is not None:
                detail += f" at column {position + 1}"
        super().__init__(detail)


class ScriptRuntimeError(ScriptError):
    """A parsed script failed while it was evaluated (unknown variable, bad operand types)."""


class LogicError(BehaviorTreeError):
    """A node broke the engine's contract (returned IDLE, wrong child count at tick...)."""


class NodeTickError(BehaviorTreeError):
    """An exception escaped a node's tick; `path` is the node's path in the tree."""

    def __init__(self, path: str, cause: BaseException):
        self.path = path
        self.cause = cause
        super().__init__(f"node '{path}': {type(cause).__name__}: {cause}")
