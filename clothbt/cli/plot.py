"""`clothbt plot`: redraw the plots of a run folder."""

from __future__ import annotations

from pathlib import Path

import typer

from ._common import app, fail


@app.command()
def plot(run_dir: Path = typer.Argument(..., help="A run folder written by clothbt run.")) -> None:
    """Redraw the plots of a run folder (feature error against time, top-down view)."""
    from ..runner import plot_run

    if not (run_dir / "summary.json").is_file() and not (run_dir / "time_series.csv").is_file():
        raise fail(f"{run_dir}: not a run folder (no summary.json or time_series.csv)")
    for path in plot_run(run_dir):
        typer.echo(f"wrote {path}")
