"""What a worker process does around one run: its output into the run's log (a crash
leaves its trace there: faulthandler writes the Python stack on SIGSEGV/SIGABRT), and a
wall-clock limit that stops the run with an error instead of letting it hang the sweep."""

from __future__ import annotations

import contextlib
import faulthandler
import os
import signal
import sys
import threading
from collections.abc import Iterator
from pathlib import Path
from types import FrameType


@contextlib.contextmanager
def captured_output(log_path: Path, crash_traces: bool = True) -> Iterator[None]:
    """Point this process's stdout and stderr (the file descriptors: C libraries' output
    too, such as Ray's while it starts and stops) at `log_path` (appended), and restore
    them after; with `crash_traces`, a crash writes the Python stack there too."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    with open(log_path, "ab", buffering=0) as log:
        os.dup2(log.fileno(), 1)
        os.dup2(log.fileno(), 2)
        if crash_traces:
            faulthandler.enable(file=log, all_threads=True)
        try:
            yield
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            if crash_traces:
                faulthandler.disable()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])


class RunTimedOut(BaseException):
    """Raised where the run is when it has taken longer than the sweep's --timeout (a
    BaseException, like KeyboardInterrupt, so that a node's `except Exception` does not
    swallow it)."""


class Deadline:
    """After `seconds` of wall time, and again every `REPEAT_S` until the run is over
    (SIGALRM, in the main thread where the run ticks): while clothbt.runner ticks the tree it
    owns SIGINT and turns it into an orderly stop (tree halted, summary.json written), so
    then the deadline sends SIGINT; before (Python's own SIGINT handler) it raises
    RunTimedOut. `expired` tells afterwards. Without a main thread or a limit it does
    nothing (the driver's own deadline then stops the task).

    Ray blocks SIGINT in its worker processes; it is unblocked for the run, so that the
    deadline (and a Ctrl-C in the terminal) stops the run in order.
    """

    REPEAT_S = 2.0  # s: an exception that start-up code swallowed is raised again

    def __init__(self, seconds: float | None):
        self.seconds = seconds
        self.expired = False
        self._armed = False
        self.message = f"the run took longer than --timeout {seconds or 0:g} s (wall time)"

    def __enter__(self) -> Deadline:
        if self.seconds and threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGALRM, self._fire)
            self._mask = signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGINT])
            signal.setitimer(signal.ITIMER_REAL, self.seconds, self.REPEAT_S)
            self._armed = True
        return self

    def _fire(self, signum: int, frame: FrameType | None) -> None:
        self.expired = True
        handler = signal.getsignal(signal.SIGINT)
        if callable(handler) and handler is not signal.default_int_handler:
            signal.raise_signal(signal.SIGINT)  # the runner's orderly stop
            return
        raise RunTimedOut(self.message)

    def __exit__(self, *exc: object) -> None:
        if self._armed:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self._previous)
            signal.pthread_sigmask(signal.SIG_SETMASK, self._mask)
