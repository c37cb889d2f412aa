"""Ticking a tree to completion with loggers attached, whatever happens."""

from __future__ import annotations

import contextlib
import sys
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..bt import BehaviorTreeError, NodeStatus, Tree
from ..bt.loggers import BtlogFileLogger, JsonlFileLogger, SqliteLogger, TreeObserver
from ._run_folder import RunFolder
from ._stops import SIGNAL_EXIT_CODES, RunStopped, StopSignals
from ._tick_watchdog import TickWatchdog, node_in_traceback

# on_tick(tree, ticks) -> None to go on, or (STATUS, message) to stop the run
TickHook = Callable[[Tree, int], "tuple[str, str] | None"]

# What each final status means (summary.json's `status_meaning`; the README's table).
STATUS_MEANINGS = {
    "SUCCESS": "the root returned SUCCESS",
    "FAILURE": "the root returned FAILURE",
    "TIMEOUT": "the time limit (--max-time, else the scene's max_time) passed on the run's "
    "clock with the root still RUNNING",
    "MAX_TICKS": "--max-ticks root ticks were done with the root still RUNNING",
    "INTERRUPTED": "Ctrl-C (SIGINT) or SIGTERM stopped the run; the tree was halted",
    "TICK_TIMEOUT": "a node did not return from its tick within --tick-timeout seconds",
    "WATCHDOG": "the hardware safety watchdog stopped the robot",
    "ERROR": "a node raised, the simulation failed, or the run could not start",
}


@dataclass(kw_only=True)
class RunOutcome:
    status: str  # a key of STATUS_MEANINGS
    ticks: int
    wall_time_s: float
    folder: Path
    error: str | None = None
    summary: dict[str, Any] = field(default_factory=dict)
    signal_name: str | None = None  # "SIGINT" / "SIGTERM" when a signal stopped the run

    @property
    def exit_code(self) -> int:
        """0 on SUCCESS, 130 / 143 when stopped by SIGINT / SIGTERM, else 1."""
        if self.signal_name is not None:
            return SIGNAL_EXIT_CODES.get(self.signal_name, 130)
        if self.status == "SUCCESS":
            return 0
        if self.status == "INTERRUPTED":
            return 130
        return 1


@dataclass
class LoopResult:
    status: str
    ticks: int
    wall_time_s: float
    error: str | None
    node_statistics: dict[str, dict[str, int]]
    signal_name: str | None = None
    stuck_node: str | None = None


def _wake_up_requested(tree: Tree) -> bool:
    # A node asked to be ticked again at once (Tree.tick_once re-ticks for it). The runner
    # re-ticks itself so that every root tick counts towards --max-ticks.
    return bool(getattr(tree._context, "wake_up", False))


def tick_loop(
    tree: Tree, folder: RunFolder, *, stops: StopSignals, watchdog: TickWatchdog,
    period_s: float, max_ticks: int | None = None, on_tick: TickHook | None = None,
    progress: Callable[[Tree, int, float], None] | None = None,
) -> LoopResult:  # fmt: skip
    """Tick `tree` every `period_s` seconds of its clock until the root completes, a hook
    or a limit stops it, a node raises, or a stop (signal, watchdog) arrives.

    The transitions go to `transitions.jsonl`, `transitions.db` (SQLite) and
    `transitions.btlog` (Groot2's replay, timed by the tree's clock) as they happen and are
    committed before this returns, whatever happened; the tree is halted first, so every
    RUNNING node is stopped.
    """
    tree.set_notification_guard(stops.deferred)  # each transition reaches every logger
    jsonl = JsonlFileLogger(tree, folder.file("transitions.jsonl"))
    sqlite = SqliteLogger(tree, folder.file("transitions.db"))
    btlog = BtlogFileLogger(tree, folder.file("transitions.btlog"))
    stats = TreeObserver(tree)
    clock = tree.clock
    ticks = 0
    status = "IDLE"
    error: str | None = None
    signal_name: str | None = None
    stuck: str | None = None
    started = time.perf_counter()
    try:
        while True:
            stops.raise_if_requested()
            watchdog.watch()
            root = tree.tick_exactly_once()
            ticks += 1
            while root is NodeStatus.RUNNING and _wake_up_requested(tree):
                if max_ticks is not None and ticks >= max_ticks:
                    break
                root = tree.tick_exactly_once()
                ticks += 1
            watchdog.done()
            status = root.name
            with stops.deferred():
                stop = on_tick(tree, ticks) if on_tick is not None else None
                if progress is not None:
                    progress(tree, ticks, time.perf_counter() - started)
            stops.raise_if_requested()
            if root is not NodeStatus.RUNNING:
                break
            if stop is not None:
                status, error = stop
                _halt(tree, stops, watchdog)
                break
            if max_ticks is not None and ticks >= max_ticks:
                status = "MAX_TICKS"
                error = f"stopped after --max-ticks {max_ticks} with the root still RUNNING"
                _halt(tree, stops, watchdog)
                break
            clock.sleep(period_s)
    except RunStopped as caught:
        stopped = stops.resolve(caught)
        status, error = stopped.status, f"{stopped.message}; the tree was halted"
        signal_name, stuck = stopped.signal_name, stopped.node
        _halt(tree, stops, watchdog)
    except KeyboardInterrupt:  # raised by a node itself, or no handler installed
        status, error = "INTERRUPTED", "interrupted (KeyboardInterrupt); the tree was halted"
        signal_name = "SIGINT"
        _halt(tree, stops, watchdog)
    except SystemExit as exc:
        node = node_in_traceback(exc.__traceback__) or "a node"
        status = "ERROR"
        error = (f"{node} raised SystemExit({exc.code!r}): a node must not end the process; "
                 "return FAILURE or raise an exception instead")  # fmt: skip
        _write_traceback(folder)
        _halt(tree, stops, watchdog)
    except BehaviorTreeError as exc:
        status, error = "ERROR", str(exc)
        _write_traceback(folder)
        _halt(tree, stops, watchdog)
    except Exception as exc:  # a bug or a simulation failure: keep the traceback
        where = node_in_traceback(exc.__traceback__)
        status = "ERROR"
        error = f"{type(exc).__name__}: {exc}" + (f" (in {where})" if where else "")
        _write_traceback(folder)
        _halt(tree, stops, watchdog)
    finally:
        watchdog.done()
        wall = time.perf_counter() - started
        with stops.deferred():
            stats.close()
            for logger in (jsonl, sqlite, btlog):
                with contextlib.suppress(Exception):
                    logger.close()
            tree.set_notification_guard(None)
    statistics = {
        path: {"ticks": s.tick_count, "success": s.success_count, "failure": s.failure_count,
               "skipped": s.skip_count}
        for path, s in stats.statistics.items()
    }  # fmt: skip
    return LoopResult(status, ticks, wall, error, statistics, signal_name, stuck)


def _halt(tree: Tree, stops: StopSignals, watchdog: TickWatchdog) -> None:
    """Halt every RUNNING node; the watchdog watches halting as it watches a tick."""
    watchdog.watch()
    with stops.deferred(), contextlib.suppress(Exception):
        tree.halt_tree()  # the run is already stopping: keep the first error
    watchdog.done()


def _write_traceback(folder: RunFolder) -> None:
    with contextlib.suppress(OSError):
        folder.file("traceback.txt").write_text(
            "".join(traceback.format_exception(*sys.exc_info())), encoding="utf-8"
        )
