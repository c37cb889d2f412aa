"""The per-tick watchdog: a node that never returns stops the run, named by its path.

A thread watches how long the current tick has taken (wall time). Past `timeout_s` it
asks the ticking thread to stop (`StopSignals.request`, which interrupts a blocking
sleep too) and names the node that is running, read from that thread's stack. A node that
does not give control back within `grace_s` (stuck in C code, or swallowing the stop)
leaves no orderly way out: the watchdog writes the summary itself (`on_hard_exit`) and
ends the process with exit code 1.

The hardware backend's safety watchdog reports its trips through `trip()`: the same stop,
with its own status.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Callable
from types import FrameType, TracebackType

from ..bt import TreeNode
from ._stops import RunStopped, StopSignals

HARD_EXIT_CODE = 1


def node_in_stack(frame: FrameType | None) -> str | None:
    """Path of the innermost tree node whose method is running in this stack."""
    while frame is not None:
        candidate = frame.f_locals.get("self")
        if isinstance(candidate, TreeNode):
            return candidate.path
        frame = frame.f_back
    return None


def node_in_traceback(tb: TracebackType | None) -> str | None:
    """Path of the innermost tree node among the frames an exception went through."""
    found = None
    while tb is not None:
        candidate = tb.tb_frame.f_locals.get("self")
        if isinstance(candidate, TreeNode):
            found = candidate.path
        tb = tb.tb_next
    return found


class TickWatchdog:
    """`with TickWatchdog(...) as w:` around the tick loop; `w.watch()` / `w.done()`
    around each tick (and around halting after a stop)."""

    def __init__(
        self, stops: StopSignals, timeout_s: float | None, *,
        on_hard_exit: Callable[[RunStopped], None], grace_s: float = 5.0,
        option: str = "--tick-timeout",
    ):  # fmt: skip
        self.stops = stops
        self.timeout_s = timeout_s
        self.grace_s = grace_s
        self.option = option
        self._on_hard_exit = on_hard_exit
        self._thread_id = threading.get_ident()
        self._started: float | None = None  # monotonic time the current tick began
        self._tripped = threading.Event()
        self._halt = threading.Event()
        self._thread: threading.Thread | None = None

    # -- the ticking thread ------------------------------------------------------------
    def watch(self) -> None:
        self._started = time.monotonic()

    def done(self) -> None:
        self._started = None

    @property
    def in_tick(self) -> bool:
        return self._started is not None

    # -- other threads -----------------------------------------------------------------
    def trip(self, status: str, message: str) -> None:
        """Stop the run (from any thread): at once if a tick is running, else at the
        runner's next safe point."""
        if self._tripped.is_set():
            return
        node = node_in_stack(sys._current_frames().get(self._thread_id)) if self.in_tick else None
        if node and node not in message:
            message = f"{message} (running: {node})"
        self._tripped.set()
        self.stops.request(RunStopped(status, message, node=node), interrupt=self.in_tick)

    def __enter__(self) -> TickWatchdog:
        self._thread = threading.Thread(target=self._loop, name="clothbt-tick-watchdog",
                                        daemon=True)  # fmt: skip
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._halt.set()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join()

    def _loop(self) -> None:
        poll = 0.1 if self.timeout_s is None else min(0.1, self.timeout_s / 4)
        while not self._halt.wait(poll):
            if self._tripped.is_set():
                self._insist()
                return
            started = self._started
            if self.timeout_s is None or started is None:
                continue
            if time.monotonic() - started > self.timeout_s:
                node = node_in_stack(sys._current_frames().get(self._thread_id)) or "the tree"
                self.trip("TICK_TIMEOUT", f"tick watchdog: {node} did not return within "
                          f"{self.timeout_s:g} s ({self.option}); the run was stopped")  # fmt: skip

    def _insist(self) -> None:
        """After a trip: interrupt again until the ticking thread is out of the node, or
        end the process after `grace_s`."""
        deadline = time.monotonic() + self.grace_s
        while self.in_tick and not self._halt.is_set():
            if time.monotonic() > deadline:
                stop = self.stops.requested or RunStopped("TICK_TIMEOUT", "stuck tick")
                stop.message += (f"; the node did not give control back within {self.grace_s:g} s"
                                 " of being stopped, so the process was ended")  # fmt: skip
                try:
                    self._on_hard_exit(stop)
                finally:
                    os._exit(HARD_EXIT_CODE)
            if self._halt.wait(0.5):
                return
            if self.in_tick and self.stops.requested is not None:
                self.stops.request(self.stops.requested, interrupt=True)
