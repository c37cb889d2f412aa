"""SIGTERM to the sweep (`kill`, a batch scheduler, `docker stop`) stops it as Ctrl-C does:
the runs in flight are asked to stop in order, every finished result is kept, and the
same command resumes. Without this, Ray's own handler ended the process at once and left
the folders of the runs in flight without their summary."""

from __future__ import annotations

import signal
import threading
from types import FrameType


class SigtermAsInterrupt:
    """While entered (in the main thread), SIGTERM raises KeyboardInterrupt; `received`
    tells afterwards whether it came. Installed after Ray started: ray.init installs a
    handler of its own in the driver."""

    def __init__(self) -> None:
        self.received = False
        self._previous: object = None
        self._armed = False

    def __enter__(self) -> SigtermAsInterrupt:
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGTERM, self._on_sigterm)
            self._armed = True
        return self

    def _on_sigterm(self, signum: int, frame: FrameType | None) -> None:
        if self.received:
            return  # already stopping: let the orderly stop finish
        self.received = True
        raise KeyboardInterrupt("SIGTERM")

    def __exit__(self, *exc: object) -> None:
        if self._armed:
            signal.signal(signal.SIGTERM, self._previous)  # type: ignore[arg-type]
            self._armed = False
