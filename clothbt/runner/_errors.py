"""The one exception `run()` raises for a user's mistake."""

from __future__ import annotations

from pathlib import Path

from ..errors import ClothbtError

MAX_MESSAGE_CHARS = 2000  # a hostile input must not make the message itself hostile


def capped(text: str, limit: int = MAX_MESSAGE_CHARS) -> str:
    """`text` cut to `limit` characters, saying how much was left out."""
    if len(text) <= limit:
        return text
    return f"{text[:limit]}... ({len(text) - limit} more characters)"


class RunSetupError(ClothbtError):
    """A mistake in what the run was asked to do, found before the first tick.

    The message names the file, the field or line, and the fix (the CLI prints it and exits
    with 2). `folder` is the run folder when it had been created; its summary.json then says
    status "ERROR" with the same message.
    """

    def __init__(self, message: str, folder: Path | None = None):
        self.message = capped(message)
        self.folder = folder
        super().__init__(self.message)
