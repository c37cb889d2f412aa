"""The Ray the sweep runs on: a local one started for the sweep and shut down after, an
existing cluster (`--address auto`, `--address ray://host:port`), or one already running in
this process (tests, notebooks). Ray is imported here only, when a sweep starts."""

from __future__ import annotations

import contextlib
import logging
import os
import shutil
import socket
import tempfile
from pathlib import Path
from typing import Any

from ._isolation import captured_output
from ._plan import SweepSetupError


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
WARM_UP_S = 60.0  # s: the longest the sweep waits for its workers to import the run's modules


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
        self._warm_up()
        return self

    def _warm_up(self) -> None:
        """Start `capacity` worker processes and import in each what a run loads on first
        use (about 1 s with the process's start): paid once here, with Ray's own start,
        rather than by the first run of each worker. Best effort: a worker that fails here
        fails its runs too, and says why there."""
        from ..runner import preload

        task = self.ray.remote(num_cpus=1, max_retries=0)(preload)
        refs = [task.remote() for _ in range(self.capacity)]
        _, late = self.ray.wait(refs, num_returns=len(refs), timeout=WARM_UP_S)
        for ref in late:
            self.ray.cancel(ref, force=True)

    def _quiet(self) -> contextlib.AbstractContextManager[None]:
        """Ray's C++ parts print to the process's stderr while starting and stopping: into
        the sweep's ray.log instead of the user's terminal."""
        return captured_output(self.log_path, crash_traces=False)

    def _start_local(self, ray: Any) -> None:
        workers = self.workers or os.cpu_count() or 1
        # short path: Ray's sockets live in it, and unix socket paths are limited to 107 bytes
        self._temp_dir = tempfile.mkdtemp(prefix="clothbt-ray-", dir="/tmp")
        with self._quiet():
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
                with self._quiet():
                    ray.init(address=self.address, logging_level=logging.ERROR,
                             log_to_driver=False)  # fmt: skip
                break
            except Exception as exc:  # ConnectionError, or ray://'s own errors
                # a failed ray:// connect leaves this process in client mode, where no
                # later ray.init (a retry, the next sweep of a notebook) can work
                with contextlib.suppress(Exception), self._quiet():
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
            with self._quiet():
                self.ray.shutdown()
        if self._temp_dir is not None:
            shutil.rmtree(self._temp_dir, ignore_errors=True)
