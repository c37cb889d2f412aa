"""The robot and scene files that ship with clothbt (the repository's robots/, scenes/)."""

from __future__ import annotations

from pathlib import Path

from ..runner._inputs import PROJECT_ROOT


def shipped_files(folder: str) -> list[Path]:
    """The .yaml files of `robots` or `scenes`, sorted by name."""
    return sorted((PROJECT_ROOT / folder).glob("*.yaml"))


def shown(path: Path) -> str:
    """The path as a user types it from the repository (relative when inside it)."""
    try:
        return str(path.relative_to(PROJECT_ROOT))
    except ValueError:
        return str(path)
