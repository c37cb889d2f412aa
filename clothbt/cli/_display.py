"""The terminal display of `clothbt run` (a `clothbt.runner.ProgressSink`, with rich).

On a terminal: a spinner per start-up step, then one live line (simulated time against
the time limit as a bar, ETA, the running node, the feature error), in colour. Elsewhere
(CI logs, pipes): plain lines, no colour, one every `log_every_s` of run time.
"""

from __future__ import annotations

import math
import time

from rich.console import Console
from rich.live import Live
from rich.markup import escape
from rich.progress_bar import ProgressBar
from rich.status import Status
from rich.table import Table
from rich.text import Text

from ..runner import TickProgress


def _clock(seconds: float) -> str:
    seconds = max(0, round(seconds))
    hours, rest = divmod(seconds, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"


def eta_s(state: TickProgress) -> float | None:
    """s of wall time until the time limit at the pace so far (None: not known yet)."""
    if state.max_time_s is None or state.time_s <= 0.0 or state.wall_time_s < 1.0:
        return None
    return max(state.max_time_s - state.time_s, 0.0) * state.wall_time_s / state.time_s


class RichProgress:
    def __init__(self, console: Console | None = None, *, verbose: bool = False,
                 log_every_s: float = 10.0):  # fmt: skip
        self.console = console if console is not None else Console(stderr=True, highlight=False)
        self.terminal = self.console.is_terminal
        self.verbose = verbose
        self._log_every = 1.0 if verbose else log_every_s
        self._stage: str | None = None
        self._stage_started = 0.0
        self._status: Status | None = None
        self._live: Live | None = None
        self._last_draw = 0.0
        self._last_log = -math.inf

    # -- start-up ------------------------------------------------------------------------
    def stage(self, message: str) -> None:
        self._end_stage()
        self._stage, self._stage_started = message, time.monotonic()
        if self.terminal:
            self._status = self.console.status(escape(message) + " ...", spinner="dots")
            self._status.start()
        else:
            self.console.print(f"{escape(message)} ...")

    def _end_stage(self) -> None:
        if self._stage is None:
            return
        took = time.monotonic() - self._stage_started
        if self._status is not None:
            self._status.stop()
            self._status = None
            self.console.print(f"[green]✓[/green] {escape(self._stage)} [dim]{took:.1f} s[/dim]")
        elif self.verbose:
            self.console.print(f"  ({took:.1f} s)")
        self._stage = None

    def warning(self, message: str) -> None:
        self._end_stage()
        self.console.print(f"[yellow]warning:[/yellow] {escape(message)}")

    # -- ticking -------------------------------------------------------------------------
    def update(self, state: TickProgress) -> None:
        self._end_stage()
        if self.terminal:
            now = time.monotonic()
            if now - self._last_draw < 0.125:
                return
            self._last_draw = now
            if self._live is None:
                self._live = Live(console=self.console, refresh_per_second=8, transient=False)
                self._live.start()
            self._live.update(self._line(state))
        elif state.time_s - self._last_log >= self._log_every:
            self._last_log = state.time_s
            self.console.print(self._plain(state), markup=False)

    def _line(self, state: TickProgress) -> Table:
        grid = Table.grid(padding=(0, 1))
        row: list = [Text(f"t {state.time_s:7.2f}", style="bold")]
        if state.max_time_s:
            row.append(Text(f"/ {state.max_time_s:g} s"))
            row.append(ProgressBar(total=state.max_time_s, completed=state.time_s, width=24))
            eta = eta_s(state)
            row.append(Text(f"ETA {_clock(eta)}" if eta is not None else "ETA -", style="cyan"))
        else:
            row.append(Text("s"))
        row.append(Text(state.node or "-", style="magenta"))
        error = "-" if state.error_m is None else f"{state.error_m:.3f} m"
        row.append(Text(f"error {error}", style="yellow"))
        for _ in row:
            grid.add_column(no_wrap=True)
        grid.add_row(*row)
        return grid

    @staticmethod
    def _plain(state: TickProgress) -> str:
        limit = f"/{state.max_time_s:g}" if state.max_time_s else ""
        eta = eta_s(state)
        error = "-" if state.error_m is None else f"{state.error_m:.3f} m"
        line = f"t={state.time_s:.2f}{limit} s  node={state.node or '-'}  error={error}"
        return line + (f"  ETA {_clock(eta)}" if eta is not None else "")

    def close(self) -> None:
        self._end_stage()
        if self._live is not None:
            self._live.stop()
            self._live = None
