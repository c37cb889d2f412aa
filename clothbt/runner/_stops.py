"""Orderly stops: Ctrl-C (SIGINT), SIGTERM and the watchdogs all become one exception,
`RunStopped`, raised in the thread that ticks the tree.

The exception derives from BaseException so that a node's `except Exception` does not
swallow it. While the runner writes its records (`deferred()`), a stop is only noted and
the runner raises it itself at the next safe point (`raise_if_requested()`), so a summary
or a log is never left half-written.
"""

from __future__ import annotations

import contextlib
import ctypes
import signal
import threading
from collections.abc import Iterator
from types import FrameType

# exit codes of a stopped run, as a shell reports a process ended by the signal
SIGNAL_EXIT_CODES = {"SIGINT": 130, "SIGTERM": 143}


class RunStopped(BaseException):
    """The run must stop now. `status` is the summary's status (INTERRUPTED, TICK_TIMEOUT,
    WATCHDOG), `message` says why, `signal_name` is set when a signal asked for it and
    `node` is the path of the node that was running (watchdogs)."""

    def __init__(
        self, status: str = "INTERRUPTED", message: str = "the run was stopped", *,
        signal_name: str | None = None, node: str | None = None,
    ):  # fmt: skip
        super().__init__(message)
        self.status = status
        self.message = message
        self.signal_name = signal_name
        self.node = node


class _AsyncStop(RunStopped):
    """Raised by `PyThreadState_SetAsyncExc` (which can only raise a class) in a ticking
    thread that is not the main thread; the runner reads the real stop from StopSignals."""


class StopSignals:
    """Turns SIGINT and SIGTERM into `RunStopped` for the duration of a run (a context
    manager; the previous handlers come back on exit). Signal handlers can only be
    installed in the main thread: elsewhere (a worker thread) signals are left alone and the
    watchdogs interrupt the ticking thread with an asynchronous exception."""

    def __init__(self) -> None:
        self.requested: RunStopped | None = None
        self._lock = threading.Lock()
        self._defer_depth = 0
        self._raised = False
        self._thread_id = threading.get_ident()
        self._in_main_thread = threading.current_thread() is threading.main_thread()
        self._previous: dict[int, object] = {}

    def __enter__(self) -> StopSignals:
        if self._in_main_thread:
            for signum in (signal.SIGINT, signal.SIGTERM):
                self._previous[signum] = signal.signal(signum, self._on_signal)
        return self

    def __exit__(self, *exc: object) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)  # type: ignore[arg-type]
        self._previous.clear()

    # -- the ticking thread --------------------------------------------------------------
    @contextlib.contextmanager
    def deferred(self) -> Iterator[None]:
        """A section that must not be cut: stops are noted, not raised."""
        self._defer_depth += 1
        try:
            yield
        finally:
            self._defer_depth -= 1

    def raise_if_requested(self) -> None:
        """Raise the stop that was asked for (the runner's safe points)."""
        if self.requested is not None:
            self._raised = True
            raise self.requested

    def rearm(self) -> None:
        """Forget the stop that was handled: the next signal stops what runs next."""
        with self._lock:
            self.requested = None
            self._raised = False

    def resolve(self, caught: RunStopped) -> RunStopped:
        """The stop behind an exception that was caught (see `_AsyncStop`)."""
        return self.requested if isinstance(caught, _AsyncStop) and self.requested else caught

    # -- other threads (watchdogs) -------------------------------------------------------
    def request(self, stop: RunStopped, *, interrupt: bool) -> None:
        """Ask the ticking thread to stop; with `interrupt`, cut what it is doing now
        (a blocking sleep too, in the main thread). Safe to call again to insist."""
        with self._lock:
            if self.requested is None:
                self.requested = stop
            self._raised = False
        if not interrupt:
            return
        if self._in_main_thread and self._previous:
            signal.pthread_kill(self._thread_id, signal.SIGINT)  # handled by _on_signal
        else:
            ctypes.pythonapi.PyThreadState_SetAsyncExc(
                ctypes.c_ulong(self._thread_id), ctypes.py_object(_AsyncStop)
            )

    # -- the handler ---------------------------------------------------------------------
    def _on_signal(self, signum: int, frame: FrameType | None) -> None:
        name = signal.Signals(signum).name
        with self._lock:
            if self.requested is None:
                how = "Ctrl-C (SIGINT)" if name == "SIGINT" else name
                self.requested = RunStopped("INTERRUPTED", f"interrupted by {how}",
                                            signal_name=name)  # fmt: skip
            elif self._raised:
                return  # already stopping: finish the orderly stop
            stop = self.requested
            if self._defer_depth:
                return
            self._raised = True
        raise stop
