"""The robot and scene files that ship with clothbt (the repository's robots/, scenes/)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import typer

PROJECT_ROOT = Path(__file__).resolve().parents[2]  # the repository (robots/, scenes/)


def shipped_files(folder: str) -> list[Path]:
    """The .yaml files of `robots` or `scenes`, sorted by name."""
    return sorted((PROJECT_ROOT / folder).glob("*.yaml"))


def shown(path: Path) -> str:
    """The path as a user types it from the repository (relative when inside it)."""
    try:
        return str(path.relative_to(PROJECT_ROOT))
    except ValueError:
        return str(path)


def print_table(header: tuple[str, ...], rows: Sequence[tuple[str, ...]]) -> None:
    """Columns padded to their widest cell; the last one runs on."""
    widths = [max(len(row[i]) for row in [header, *rows]) for i in range(len(header) - 1)]
    for row in [header, *rows]:
        cells = [cell.ljust(width) for cell, width in zip(row, widths, strict=False)]
        typer.echo("  ".join([*cells, row[-1]]))
