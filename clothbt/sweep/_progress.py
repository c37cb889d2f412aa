"""The sweep's display: a rich progress bar on a terminal (done/total, successes so far,
errors, elapsed, ETA) with one line per finished run above it; the same lines, with the
counts and ETA in each, where the output is not a terminal (CI logs, pipes)."""

from __future__ import annotations

import time
from typing import Any, TextIO

from rich.console import Console
from rich.markup import escape
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

STYLE = {"SUCCESS": "green", "FAILURE": "yellow", "TIMEOUT": "yellow", "ERROR": "red"}


class SweepProgress:
    def __init__(self, stream: TextIO, total: int, done: int = 0, successes: int = 0):
        self.console = Console(file=stream, highlight=False, soft_wrap=True)
        self.total = total
        self.done = done
        self.successes = successes
        self.errors = 0
        self._done_at_start = done
        self._started = time.monotonic()
        self._bar: Progress | None = None

    def __enter__(self) -> SweepProgress:
        if self.console.is_terminal:
            self._bar = Progress(
                TextColumn("[bold]sweep"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("[green]{task.fields[ok]} ok[/] [red]{task.fields[err]} errors[/]"),
                TimeElapsedColumn(),
                TextColumn("ETA"),
                TimeRemainingColumn(),
                console=self.console,
                redirect_stdout=False,
                redirect_stderr=False,
            )
            self._bar.start()
            self._task = self._bar.add_task(
                "sweep", total=self.total, completed=self.done, ok=self.successes, err=0
            )
        return self

    def __exit__(self, *exc: object) -> None:
        if self._bar is not None:
            self._bar.stop()

    def print(self, text: str) -> None:
        self.console.print(text)

    def eta_s(self) -> float | None:
        finished_here = self.done - self._done_at_start
        if finished_here <= 0:
            return None
        rate = (time.monotonic() - self._started) / finished_here
        return rate * (self.total - self.done)

    def finished(self, record: dict[str, Any]) -> None:
        self.done += 1
        self.successes += bool(record.get("success"))
        self.errors += record.get("status") == "ERROR"
        status = str(record.get("status"))
        detail = ""
        if record.get("final_error_m") is not None:
            detail += f"  final error {record['final_error_m']:.4f} m"
        if record.get("wall_time_s") is not None:
            detail += f"  {record['wall_time_s']:.1f} s"
        if record.get("error_kind"):
            detail += f"  {record['error_kind']}: {record.get('failure_reason')}"
        line = (
            f"[{STYLE.get(status, 'yellow')}]{status:<8}[/] {escape(record['run_id'])}"
            f"{escape(detail)}"
        )
        if self._bar is not None:
            self.console.print(line)
            self._bar.update(self._task, completed=self.done, ok=self.successes, err=self.errors)
            return
        eta = self.eta_s()
        counts = f"[{self.done}/{self.total}, {self.successes} ok"
        counts += f", ETA {eta:.0f} s]" if eta is not None and self.done < self.total else "]"
        self.console.print(f"{counts} {line}")
