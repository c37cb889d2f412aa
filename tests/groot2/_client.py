"""A Groot2 stand-in: real ZeroMQ sockets on 127.0.0.1, free ports chosen at test time."""

from __future__ import annotations

import random
import socket
import threading
import time

import zmq

from clothbt.groot2 import Groot2Publisher, PublisherError


def _free(port: int) -> bool:
    with socket.socket() as probe:
        try:
            probe.bind(("127.0.0.1", port))
        except OSError:
            return False
    return True


def start_publisher(tree, **options) -> Groot2Publisher:
    """A publisher on a free port pair (parallel test runs pick different ones)."""
    rng = random.Random()
    for _ in range(50):
        port = rng.randrange(20000, 60000)
        if not (_free(port) and _free(port + 1)):
            continue
        try:
            return Groot2Publisher(tree, port, **options)
        except PublisherError:
            continue
    raise RuntimeError("no free port pair for the Groot2 publisher")


class Client:
    """REQ on PORT and SUB on PORT+1, as Groot2 connects."""

    def __init__(self, publisher: Groot2Publisher, subscribe: bool = True, timeout_s=10.0):
        self.context = zmq.Context()
        self.req = self.context.socket(zmq.REQ)
        self.req.setsockopt(zmq.RCVTIMEO, int(timeout_s * 1000))
        self.req.setsockopt(zmq.LINGER, 0)
        self.req.connect(f"tcp://127.0.0.1:{publisher.port}")
        self.sub = None
        expected = 1
        if subscribe:
            self.sub = self.context.socket(zmq.SUB)
            self.sub.setsockopt(zmq.SUBSCRIBE, b"")
            self.sub.setsockopt(zmq.LINGER, 0)
            self.sub.connect(f"tcp://127.0.0.1:{publisher.port + 1}")
            expected = 2
        deadline = time.monotonic() + timeout_s
        while publisher.clients < expected and time.monotonic() < deadline:
            time.sleep(0.005)
        assert publisher.clients >= expected, "the publisher did not see the client connect"

    def ask(self, *frames: bytes) -> list[bytes]:
        self.req.send_multipart(list(frames))
        return self.req.recv_multipart()

    def published(self, timeout_s: float) -> list[bytes] | None:
        assert self.sub is not None
        if self.sub.poll(int(timeout_s * 1000)):
            return self.sub.recv_multipart()
        return None

    def close(self) -> None:
        self.req.close()
        if self.sub is not None:
            self.sub.close()
        self.context.term()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class Ticker:
    """Ticks a tree in its own thread (a breakpoint blocks the tick, not the test)."""

    def __init__(self, tree):
        self.tree = tree
        self.thread: threading.Thread | None = None
        self.result = None
        self.error: BaseException | None = None

    def start(self) -> None:
        assert self.thread is None, "a tick is already in progress"

        def run() -> None:
            try:
                self.result = self.tree.tick_exactly_once()
            except BaseException as exc:
                self.error = exc

        self.thread = threading.Thread(target=run, daemon=True)
        self.thread.start()

    @property
    def running(self) -> bool:
        return self.thread is not None

    def join(self, timeout_s: float = 10.0):
        assert self.thread is not None
        self.thread.join(timeout_s)
        assert not self.thread.is_alive(), "the tick did not finish"
        self.thread = None
        if self.error is not None:
            raise self.error
        return self.result
