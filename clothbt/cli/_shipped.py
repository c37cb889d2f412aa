"""The robot and scene files that ship with clothbt (the repository's robots/, scenes/)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TypeVar

import typer

PROJECT_ROOT = Path(__file__).resolve().parents[2]  # the repository (robots/, scenes/)
Loaded = TypeVar("Loaded")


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


def list_shipped(
    folder: str,
    header: tuple[str, ...],
    load: Callable[[Path], Loaded],
    describe: Callable[[Loaded], tuple[str, ...]],
) -> None:
    """Print a table of the shipped files of `folder`: the path, then `describe(loaded)`
    (the other columns); a file that does not load says why in the last column."""
    from ..config import ConfigError

    files = shipped_files(folder)
    if not files:
        typer.echo(f"no {folder} found (they ship in the repository's {folder}/ folder)")
        return
    rows = []
    for path in files:
        try:
            loaded = load(path)
        except ConfigError as exc:
            rows.append((shown(path), *["-"] * (len(header) - 2), f"does not load: {exc}"))
            continue
        rows.append((shown(path), *describe(loaded)))
    print_table(header, rows)
