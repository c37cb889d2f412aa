"""Ctrl-C (SIGINT) and SIGTERM (`kill`, a batch scheduler, `docker stop`) stop the sweep
in order: the runs in flight are asked to stop, every finished result is kept, and the
same command resumes.

The signal is kept as a flag as well as raised as KeyboardInterrupt, because Ray can
swallow the exception: its core worker checks for signals while the driver waits in
`ray.wait`, catches the KeyboardInterrupt that Python's handler raised there, and a wait
that then ends by its timeout reports nothing. A sweep on a loaded machine ignored Ctrl-C
that way and ran to its end. The executor polls `requested` after every wait. Without a
SIGTERM handler of ours, Ray's own ended the process at once and left the folders of the
runs in flight without their summary."""

from __future__ import annotations

import signal
import threading
from types import FrameType


class StopSignals:
    """While entered (in the main thread), SIGINT and SIGTERM raise KeyboardInterrupt once
    and set `received` to the signal's name; a repeat while the sweep stops is ignored, so
    that the orderly stop (bounded by its grace period) is not cut short. Enter it after
    Ray started: ray.init installs a SIGTERM handler of its own in the driver."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        self.received: str | None = None  # "SIGINT" or "SIGTERM" once one came
        self._previous: dict[int, object] = {}

    @property
    def requested(self) -> bool:
        return self.received is not None

    def __enter__(self) -> StopSignals:
        if threading.current_thread() is threading.main_thread():
            for number in self.SIGNALS:
                self._previous[number] = signal.signal(number, self._on_signal)
        return self

    def _on_signal(self, signum: int, frame: FrameType | None) -> None:
        if self.received is not None:
            return  # already stopping: let the orderly stop finish
        self.received = signal.Signals(signum).name
        raise KeyboardInterrupt(self.received)

    def __exit__(self, *exc: object) -> None:
        for number, previous in self._previous.items():
            signal.signal(number, previous)  # type: ignore[arg-type]
        self._previous.clear()
