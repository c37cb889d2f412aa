"""The runs of a sweep as Ray tasks: one CPU each, in worker processes (one PyBullet world
per process at a time), at most `capacity` at once, retried once when the worker process
dies, stopped past the time limit, and a record for every run whatever happened to it."""

from __future__ import annotations

import json
import time
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ._folders import LOG_NAME, attempts_in, file_log, log_tail, unpack_folder
from ._plan import RunSpec
from ._ray_session import RaySession
from ._record import error_record
from ._stop_signals import StopSignals
from ._worker import SweepJob, run_one, write_error_summary

MAX_RETRIES = 1  # Ray re-runs a task once when its worker process dies (system failure)
GRACE_S = 60.0  # the driver's own limit is the run's limit plus this, per attempt
STOP_GRACE_S = 30.0  # s a run in flight has to stop in order when the sweep is stopped

OnRecord = Callable[[dict[str, Any]], None]


@dataclass
class _Flight:
    spec: RunSpec
    submitted: float

    def overdue(self, now: float, timeout_s: float | None) -> bool:
        """The worker enforces --timeout itself; this catches a run stuck where Python
        cannot interrupt it (a C call that never returns)."""
        if not timeout_s:
            return False
        return now - self.submitted > (timeout_s + GRACE_S) * (MAX_RETRIES + 1)


def execute_on_ray(
    specs: Iterable[RunSpec],
    job: SweepJob,
    session: RaySession,
    on_record: OnRecord,
    on_start: Callable[[RunSpec], None] | None = None,
    stop: StopSignals | None = None,
) -> None:
    """Run every spec; call `on_record` (in this thread) as each one ends. Ctrl-C (a
    KeyboardInterrupt, or `stop.requested` turning true: Ray can swallow the exception)
    stops the runs in flight in order and propagates KeyboardInterrupt."""
    ray = session.ray
    task = ray.remote(num_cpus=1, max_retries=MAX_RETRIES, retry_exceptions=False)(run_one)
    pending = deque(specs)
    in_flight: dict[Any, _Flight] = {}
    try:
        while pending or in_flight:
            while pending and len(in_flight) < session.capacity:
                spec = pending.popleft()
                in_flight[task.remote(spec, job)] = _Flight(spec, time.time())
                if on_start is not None:
                    on_start(spec)
            ready, _ = ray.wait(list(in_flight), num_returns=1, timeout=0.5)
            if stop is not None and stop.requested:
                raise KeyboardInterrupt(stop.received)
            for ref in ready:
                flight = in_flight.pop(ref)
                on_record(_collect(ray, ref, flight, job))
            now = time.time()
            for ref, flight in list(in_flight.items()):
                if flight.overdue(now, job.timeout_s):
                    ray.cancel(ref, force=True)
                    del in_flight[ref]
                    reason = (
                        f"no result {now - flight.submitted:.0f} s after it started: "
                        "stopped (--timeout)"
                    )
                    on_record(_failed(flight, job, "timeout", reason))
    except KeyboardInterrupt:
        _stop_in_order(ray, in_flight, job, on_record)
        raise


def _stop_in_order(
    ray: Any, in_flight: dict[Any, _Flight], job: SweepJob, on_record: OnRecord
) -> None:
    """Ctrl-C or SIGTERM: each run in flight is asked to stop (ray.cancel raises
    KeyboardInterrupt in its task: the runner halts the tree and writes its folder, status
    INTERRUPTED, which is not a result: the next sweep runs it again). A run that finished
    meanwhile keeps its result. After STOP_GRACE_S the rest are killed, and their folders
    get a summary that says so."""
    from ray import exceptions as rex

    for ref in in_flight:
        ray.cancel(ref, force=False)
    deadline = time.time() + STOP_GRACE_S
    while in_flight and time.time() < deadline:
        ready, _ = ray.wait(list(in_flight), num_returns=1, timeout=0.5)
        for ref in ready:
            flight = in_flight.pop(ref)
            try:
                on_record(_collect(ray, ref, flight, job, raise_cancelled=True))
            except rex.TaskCancelledError:
                # stopped in its tree, the run wrote its folder (INTERRUPTED: not a result);
                # cancelled before its tree started, it may have left a folder without one
                folder = Path(job.out_dir) / "runs" / flight.spec.run_id
                if folder.is_dir() and not (folder / "summary.json").is_file():
                    _failed(flight, job, "error", "stopped with the sweep (Ctrl-C or "
                            "SIGTERM) before its tree started")  # fmt: skip
    for ref, flight in in_flight.items():
        ray.cancel(ref, force=True)
        _failed(flight, job, "error", f"killed {STOP_GRACE_S:g} s after the sweep was "
                "stopped (Ctrl-C or SIGTERM) because it did not stop in order")  # fmt: skip


def _collect(
    ray: Any, ref: Any, flight: _Flight, job: SweepJob, raise_cancelled: bool = False
) -> dict[str, Any]:
    from ray import exceptions as rex

    try:
        record = ray.get(ref)
    except rex.TaskCancelledError:
        if raise_cancelled:
            raise
        return _failed(flight, job, "error", "the task was cancelled")
    except rex.OutOfMemoryError:
        reason = "killed by Ray's memory monitor: the machine ran out of memory"
        return _failed(flight, job, "crash", reason)
    except (rex.WorkerCrashedError, rex.NodeDiedError, rex.LocalRayletDiedError):
        reason = (
            "the worker process died, also when Ray ran the run again (a crash in native "
            "code, os._exit, a signal or the kernel's OOM killer); see its log"
        )
        return _failed(flight, job, "crash", reason)
    except rex.RayTaskError as exc:  # a bug in the sweep's own worker code
        cause = str(exc).strip().splitlines()[-1] if str(exc).strip() else repr(exc)
        return _failed(flight, job, "error", f"the worker raised: {cause}")
    except rex.RayError as exc:  # lost objects, runtime environment failures...
        return _failed(flight, job, "crash", f"{type(exc).__name__}: {exc}".splitlines()[0])
    archive = record.pop("folder_archive", None)
    if archive is not None:
        unpack_folder(archive, Path(job.out_dir) / "runs" / flight.spec.run_id)
    record["timing"]["submitted"] = flight.submitted
    return record


def _failed(flight: _Flight, job: SweepJob, kind: str, reason: str) -> dict[str, Any]:
    """The record of a run that returned nothing; its folder gets summary.json and keeps
    the log the worker wrote before it died (when this machine can see it)."""
    spec = flight.spec
    record = error_record(spec, job.features, kind, reason)
    folder = Path(job.out_dir) / "runs" / spec.run_id
    log = Path(job.out_dir) / "logs" / f"{spec.run_id}.log"
    record["attempts"] = attempts_in(log)
    file_log(folder, log)
    if (folder / LOG_NAME).is_file():
        record["log_tail"] = log_tail(folder)
    else:
        record["log"] = None  # the run started on a node that cannot see DIR
    left = folder / "summary.json"  # a run's own watchdog may have written it before exiting
    if left.is_file():
        record["failure_reason"] += f"; the run's summary says: {_summary_error(left)}"
    else:
        write_error_summary(folder, record)
    record["timing"] = {"submitted": flight.submitted, "finished": time.time()}
    return record


def _summary_error(path: Path) -> str:
    try:
        summary = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return "(unreadable)"
    return f"{summary.get('status')}: {summary.get('error')}"
