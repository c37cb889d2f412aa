"""`clothbt plot`: redraw the plots of a run folder."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from ._common import app, fail


@app.command()
def plot(run_dir: Path = typer.Argument(..., help="A run folder written by clothbt run.")) -> None:
    """Redraw the plots of a run folder (feature error against time, top-down view)."""
    from ..runner import plot_run

    summary_file = run_dir / "summary.json"
    series = run_dir / "time_series.csv"
    if not summary_file.is_file() and not series.is_file():
        raise fail(f"{run_dir}: not a run folder (no summary.json or time_series.csv)")
    if not series.is_file():
        backend = _backend(summary_file)
        why = (
            "a run without a robot (--backend none) records no robot data"
            if backend == "none"
            else "the run recorded no robot data (did it end at start-up?)"
        )
        raise fail(f"{run_dir}: nothing to plot: {why}; plots need time_series.csv, "
                   "written by --backend sim and hardware", code=1)  # fmt: skip
    written = plot_run(run_dir)
    if not written:
        raise fail(f"{run_dir}: nothing to plot: time_series.csv holds no ticks", code=1)
    for path in written:
        typer.echo(f"wrote {path}")


def _backend(summary_file: Path) -> str | None:
    try:
        return json.loads(summary_file.read_text(encoding="utf-8")).get("backend")
    except (OSError, ValueError, AttributeError):
        return None
