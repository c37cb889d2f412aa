"""The Ray the sweep runs on: a local one started for the sweep and shut down after, an
existing cluster (`--address auto`, `--address ray://host:port`), or one already running in
this process (tests, notebooks). Ray is imported here only, when a sweep starts."""

from __future__ import annotations

import contextlib
import logging
import os
import shutil
import socket
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from ._plan import SweepSetupError


@contextlib.contextmanager
def _fds_to(log_path: Path) -> Iterator[None]:
    """Ray's C++ parts print to the process's stderr while starting and stopping; keep that
    in the sweep's ray.log instead of the user's terminal."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    with open(log_path, "ab", buffering=0) as log:
        os.dup2(log.fileno(), 1)
        os.dup2(log.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])


def _probe(address: str) -> None:
    """Fail in seconds where Ray would wait minutes for a cluster that is not there."""
    target = address.removeprefix("ray://")
    if target == "auto":
        target = os.environ.get("RAY_ADDRESS", "auto").removeprefix("ray://")
        if target == "auto":
            return  # Ray finds the cluster started on this machine, or says there is none
    host, _, port = target.rpartition(":")
    if not host or not port.isdigit():
        raise SweepSetupError(f"--address {address}: expected auto, HOST:PORT or ray://HOST:PORT")
    try:
        socket.create_connection((host, int(port)), timeout=5.0).close()
    except OSError as exc:
        raise SweepSetupError(
            f"--address {address}: nothing answers at {host}:{port} ({exc.strerror or exc}); "
            "start the cluster with `ray start --head` (see the README), or leave --address "
            "out to run on a local Ray"
        ) from None


# ray:// sometimes fails once while the cluster's client server starts its per-client
# server (a zombie process seen on a loaded machine); a second connect then works
CONNECT_ATTEMPTS = 2


class RaySession:
    """`with RaySession(address, workers, log_path) as session:` ... `session.capacity` is
    how many runs go at once: the cluster's CPUs (at most `workers` if given)."""

    def __init__(self, address: str | None, workers: int | None, log_path: Path):
        self.address = address
        self.workers = workers
        self.log_path = log_path
        self._owned = False
        self._temp_dir: str | None = None
        self.capacity = 1
        self.description = ""

    def __enter__(self) -> RaySession:
        os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # no usage report, no notice
        import ray

        self.ray = ray
        if ray.is_initialized():
            self.description = "the Ray session of this process"
        elif self.address:
            self._connect(ray)
        else:
            self._start_local(ray)
        cpus = int(ray.cluster_resources().get("CPU", 0))
        if cpus < 1:
            raise SweepSetupError(f"the Ray cluster at {self.address} has no CPU to run on")
        self.capacity = min(cpus, self.workers) if self.workers else cpus
        self.cluster_cpus = cpus
        return self

    def _start_local(self, ray: Any) -> None:
        workers = self.workers or os.cpu_count() or 1
        # short path: Ray's sockets live in it, and unix socket paths are limited to 107 bytes
        self._temp_dir = tempfile.mkdtemp(prefix="clothbt-ray-", dir="/tmp")
        with _fds_to(self.log_path):
            ray.init(
                num_cpus=workers,
                include_dashboard=False,
                logging_level=logging.ERROR,
                log_to_driver=False,
                _temp_dir=self._temp_dir,
                object_store_memory=100 * 1024 * 1024,  # runs send back small records
            )
        self._owned = True
        self.description = f"a local Ray with {workers} CPU{'s' if workers > 1 else ''}"

    def _connect(self, ray: Any) -> None:
        _probe(self.address or "auto")
        for attempt in range(CONNECT_ATTEMPTS):
            try:
                with _fds_to(self.log_path):
                    ray.init(address=self.address, logging_level=logging.ERROR,
                             log_to_driver=False)  # fmt: skip
                break
            except Exception as exc:  # ConnectionError, or ray://'s own errors
                # a failed ray:// connect leaves this process in client mode, where no
                # later ray.init (a retry, the next sweep of a notebook) can work
                with contextlib.suppress(Exception), _fds_to(self.log_path):
                    ray.shutdown()
                if attempt + 1 == CONNECT_ATTEMPTS:
                    raise self._cannot_connect(exc) from None
        self._owned = True  # disconnects only: the cluster keeps running
        self.description = f"the Ray cluster at {self.address}"

    def _cannot_connect(self, exc: Exception) -> SweepSetupError:
        return SweepSetupError(
            f"--address {self.address}: cannot connect to a Ray cluster ({exc}); start "
            "one with `ray start --head` (see the README) or leave --address out to run "
            "locally"
        )

    def __exit__(self, *exc: object) -> None:
        if self._owned:
            with _fds_to(self.log_path):
                self.ray.shutdown()
        if self._temp_dir is not None:
            shutil.rmtree(self._temp_dir, ignore_errors=True)
