"""One run inside a worker process (a Ray task, or the caller's process): the run folder,
the captured log, the time limit, the call to the run pipeline, the record."""

from __future__ import annotations

import json
import os
import socket
import sys
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..runner import RunRequest, RunSetupError, TickProgress, run
from ._folders import file_log, pack_folder, run_paths, start_attempt
from ._isolation import Deadline, captured_output
from ._plan import RunSpec
from ._record import error_record, outcome_record


@dataclass(frozen=True)
class SweepJob:
    """What every run of a sweep shares (absolute paths)."""

    tree_file: str
    features: str
    out_dir: str
    token: str  # DIR/.clothbt-sweep holds it: a worker that reads it sees DIR
    timeout_s: float | None = None
    tree_id: str | None = None
    plugin_dirs: tuple[str, ...] = ()


class FirstTick:
    """A ProgressSink that shows nothing and notes the wall time of the run's first tick."""

    def __init__(self) -> None:
        self.time: float | None = None

    def stage(self, message: str) -> None:
        pass

    def warning(self, message: str) -> None:
        print(f"warning: {message}", flush=True)  # into the run's worker.log

    def update(self, state: TickProgress) -> None:
        if self.time is None:
            self.time = time.time()

    def close(self) -> None:
        pass


def run_one(spec: RunSpec, job: SweepJob) -> dict[str, Any]:
    """Run `spec`; return its record. Never raises for a run's own failure: a bad file, an
    error in a node, a simulation failure or the time limit all end in a record."""
    started, cpu_started = time.time(), time.process_time()
    out_dir = Path(job.out_dir)
    folder, log, shared = run_paths(out_dir, job.token, spec.run_id)
    attempt = start_attempt(folder, log)
    first_tick = FirstTick()
    deadline = Deadline(job.timeout_s)
    with captured_output(log):
        print(f"run {spec.run_id} on {socket.gethostname()} pid {os.getpid()}", flush=True)
        try:
            with deadline:
                outcome = run(_request(spec, job, folder), progress=first_tick)
            record = outcome_record(spec, job.features, outcome.summary)
        except RunSetupError as exc:
            record = error_record(spec, job.features, "setup", exc.message)
        except BaseException as exc:  # the time limit outside the tick loop, or a bug here
            if not deadline.expired and not isinstance(exc, Exception):
                raise  # Ctrl-C or SystemExit before the run took over the signals
            traceback.print_exc()
            kind = "timeout" if deadline.expired else "error"
            record = error_record(spec, job.features, kind, f"{type(exc).__name__}: {exc}")
        if deadline.expired:
            record.update(
                status="ERROR", success=False, error_kind="timeout", failure_reason=deadline.message
            )
            mark_timeout(folder, deadline.message)
        if record["error_kind"] is not None and not (folder / "summary.json").is_file():
            write_error_summary(folder, record)
    file_log(folder, log)
    record["attempts"] = attempt
    record["timing"] = {
        "started": started,
        "first_tick": first_tick.time,
        "finished": time.time(),
        "cpu_s": round(time.process_time() - cpu_started, 3),  # this process's CPU time
        "host": socket.gethostname(),
        "pid": os.getpid(),
        "node": _ray_node_id(),
    }
    if not shared:
        record["folder_archive"] = pack_folder(folder)
    return record


def _ray_node_id() -> str | None:
    """The Ray node this runs on (None outside Ray); Ray is imported only if it already is."""
    ray = sys.modules.get("ray")
    if ray is None or not ray.is_initialized():
        return None
    return str(ray.get_runtime_context().get_node_id())


def _request(spec: RunSpec, job: SweepJob, folder: Path) -> RunRequest:
    scene_file = Path(spec.scene_file)
    if not scene_file.is_file() and spec.scene_text is not None:  # a node without DIR
        scene_file = folder / "scene_input.yaml"
        scene_file.write_text(spec.scene_text, encoding="utf-8")
    for path in (job.tree_file, spec.robot_file, scene_file):
        if not Path(path).is_file():
            raise RunSetupError(
                f"{path}: file not found on {socket.gethostname()}; every node of the "
                "cluster needs the sweep's tree, robot and scene files at the same paths"
            )
    return RunRequest(
        tree_file=Path(job.tree_file),
        tree_id=job.tree_id,
        backend="sim",
        robot_file=Path(spec.robot_file),
        scene_file=scene_file,
        features=job.features,
        seed=spec.seed,
        out_dir=folder,
        plugin_dirs=tuple(Path(p) for p in job.plugin_dirs),
    )


def mark_timeout(folder: Path, message: str) -> None:
    """The run stopped on the sweep's time limit: say so in its summary.json."""
    path = folder / "summary.json"
    if not path.is_file():
        return
    summary = json.loads(path.read_text(encoding="utf-8"))
    summary.update(error=message, error_kind="timeout", success=False)
    path.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")


def write_error_summary(folder: Path, record: dict[str, Any]) -> None:
    """A run folder always ends with summary.json, even when the run never started."""
    folder.mkdir(parents=True, exist_ok=True)
    summary = {
        "status": "ERROR",
        "success": False,
        "error": record["failure_reason"],
        "error_kind": record["error_kind"],
        "run_id": record["run_id"],
    }
    (folder / "summary.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
