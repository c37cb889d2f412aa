"""The one exception root of `clothbt.config`."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import ClothbtError


@dataclass(frozen=True)
class ConfigProblem:
    """One thing wrong in a file: where (`field`, e.g. ``cloth.size[0]``) and what."""

    field: str
    message: str

    def __str__(self) -> str:
        return f"{self.field}: {self.message}" if self.field else self.message


class ConfigError(ClothbtError):
    """A robot or scene file could not be loaded.

    ``str()`` is the message a CLI prints (one line, a second one when there are more
    problems), e.g. ``scenes/x.yaml: cloth.size[0]: must be in (0, 20] (got -0.1)``.
    `problems` holds every problem found, in file order.
    """

    def __init__(self, file: str, problems: list[ConfigProblem]):
        self.file = file
        self.problems = list(problems)
        super().__init__(self._format())

    def _format(self) -> str:
        first = f"{self.file}: {_cut(str(self.problems[0]))}" if self.problems else (
            f"{self.file}: invalid"
        )  # fmt: skip
        rest = self.problems[1:]
        if not rest:
            return first
        shown = "; ".join(_cut(str(p)) for p in rest[:3])
        more = f" (+{len(rest) - 3} more)" if len(rest) > 3 else ""
        return f"{first}\n  also: {shown}{more}"


MAX_PROBLEM_CHARS = 300  # a message stays readable whatever the file holds


def _cut(text: str) -> str:
    return text if len(text) <= MAX_PROBLEM_CHARS else text[: MAX_PROBLEM_CHARS - 3] + "..."
