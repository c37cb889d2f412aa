"""A whole sweep: check the inputs, plan, skip what is done, run the rest on Ray, record
each result as it comes, and write the summary and plots (also after Ctrl-C)."""

from __future__ import annotations

import contextlib
import json
import secrets
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from ._folders import MARKER
from ._plan import BadScene, RunSpec, SweepSetupError, plan_from_scene_files, resolve_input
from ._results import ResultsFile, finished_runs
from ._stop_signals import StopSignals

DEFAULT_ROBOT = Path("robots/a1_gluon.yaml")
DEFAULT_TIMEOUT_S = 1800.0


@dataclass
class SweepOptions:
    tree: Path
    out_dir: Path
    scenes: list[str] = field(default_factory=list)  # files and globs
    random: int | None = None  # N generated scenes instead of files
    difficulty: str = "normal"
    seed: int = 0
    robots: list[Path] = field(default_factory=lambda: [DEFAULT_ROBOT])
    features: str = "camera"
    workers: int | None = None  # local Ray: CPUs (default: the machine's); cluster: at most
    address: str | None = None  # None: local Ray; "auto" or "ray://host:port": a cluster
    timeout_s: float | None = DEFAULT_TIMEOUT_S  # wall seconds per run
    plugin_dirs: list[Path] = field(default_factory=list)
    tree_id: str | None = None


@dataclass
class SweepOutcome:
    planned: int
    finished: int  # runs with a record (before and during this sweep)
    skipped: int  # finished before this command started (resumed)
    interrupted: bool
    bad_scenes: list[BadScene]
    summary: dict[str, Any]
    stopped_by: str = "SIGINT"  # when interrupted: SIGINT (Ctrl-C) or SIGTERM

    @property
    def exit_code(self) -> int:
        if self.interrupted:
            return 143 if self.stopped_by == "SIGTERM" else 130
        return 1 if self.bad_scenes else 0


def check_tree(tree: Path, plugin_dirs: list[Path], tree_id: str | None, stream: TextIO) -> None:
    """Build the tree once here (no robot): a typo stops the sweep before Ray starts."""
    from ..bt import BehaviorTreeError, ManualClock
    from ..runner import RunSetupError, task_factory

    if not tree.is_file():
        raise SweepSetupError(f"{tree}: file not found")
    try:
        factory = task_factory(plugin_dirs, lambda note: print(f"warning: {note}", file=stream))
        factory.register_behavior_tree_from_file(tree)
        factory.create_tree(tree_id, clock=ManualClock())
    except RunSetupError as exc:
        raise SweepSetupError(exc.message) from None
    except BehaviorTreeError as exc:
        line = getattr(exc, "line", None)
        where = f"{getattr(exc, 'file', None) or tree}" + (f":{line}" if line else "")
        raise SweepSetupError(f"{where}: {getattr(exc, 'message', None) or exc}") from None


def check_robots(robots: list[Path]) -> list[Path]:
    from ..config import ConfigError, load_robot

    resolved = [resolve_input(r) for r in robots]
    for path in resolved:
        try:
            load_robot(path)
        except ConfigError as exc:
            raise SweepSetupError(f"--robot {exc}") from None
    return resolved


def plan(options: SweepOptions) -> tuple[list[RunSpec], list[BadScene]]:
    tree = options.tree.resolve()
    robots = check_robots(options.robots or [DEFAULT_ROBOT])
    if options.random is not None:
        if options.scenes:
            raise SweepSetupError("give --scenes or --random, not both")
        from ._random_scenes import plan_random_scenes

        return plan_random_scenes(
            options.random,
            options.difficulty,
            robots,
            out_dir=options.out_dir,
            tree_file=tree,
            features=options.features,
            sweep_seed=options.seed,
        )
    if not options.scenes:
        raise SweepSetupError("nothing to run: give --scenes FILE_OR_GLOB or --random N")
    return plan_from_scene_files(
        options.scenes, robots, tree_file=tree, features=options.features, sweep_seed=options.seed
    )


def run_sweep(
    options: SweepOptions, stream: TextIO | None = None, resume_hint: str = ""
) -> SweepOutcome:
    """Run the sweep; raises SweepSetupError for mistakes found before any run."""
    from ._plots import plot_sweep
    from ._progress import SweepProgress
    from ._summary import summarize, write_summary

    stream = stream if stream is not None else sys.stdout
    options.out_dir.mkdir(parents=True, exist_ok=True)
    plugin_dirs = [p.resolve() for p in options.plugin_dirs]
    check_tree(options.tree, plugin_dirs, options.tree_id, stream)
    runs, bad_scenes = plan(options)
    for bad in bad_scenes:
        stream.write(f"error: {bad.message}\n  (this scene is skipped; the others run)\n")
    if not runs:
        raise SweepSetupError("no scene could be loaded: nothing to run")
    results = ResultsFile(options.out_dir / "results.jsonl")
    results.repair()
    done = finished_runs(runs, results.read(), results.path)
    skipped = len(done)
    pending = [spec for spec in runs if spec.run_id not in done]
    _write_sweep_file(options, runs, bad_scenes)
    if skipped:
        stream.write(f"resuming: {skipped} of {len(runs)} runs already in {results.path}\n")
    stopped_by = None
    if pending:
        successes = sum(1 for r in done.values() if r["success"])
        progress = SweepProgress(stream, len(runs), skipped, successes)
        stopped_by = _execute(options, pending, plugin_dirs, results, done, stream, progress)
    records = [done[spec.run_id] for spec in runs if spec.run_id in done]
    summary = summarize(
        records,
        planned=len(runs),
        bad_scenes=bad_scenes,
        tree=str(options.tree),
        features=options.features,
        seed=options.seed,
    )
    try:
        plots = plot_sweep(options.out_dir, records)
    except Exception as exc:  # never lose the summary to a failing plot
        stream.write(f"warning: the plots failed ({type(exc).__name__}: {exc})\n")
        plots = []
    write_summary(options.out_dir, summary, plots)
    outcome = SweepOutcome(len(runs), len(records), skipped, stopped_by is not None,
                           bad_scenes, summary, stopped_by or "SIGINT")  # fmt: skip
    _report(outcome, options, stream, resume_hint)
    return outcome


def _execute(
    options: SweepOptions,
    pending: list[RunSpec],
    plugin_dirs: list[Path],
    results: ResultsFile,
    done: dict[str, dict[str, Any]],
    stream: TextIO,
    progress: Any,
) -> str | None:
    """Run `pending` on Ray; the signal that stopped it (SIGINT: Ctrl-C; SIGTERM), if any."""
    from ._ray_executor import execute_on_ray
    from ._ray_session import RaySession
    from ._worker import SweepJob

    out_dir = options.out_dir.resolve()
    token = secrets.token_hex(8)
    (out_dir / MARKER).write_text(token + "\n", encoding="utf-8")
    job = SweepJob(
        tree_file=str(options.tree.resolve()),
        features=options.features,
        out_dir=str(out_dir),
        token=token,
        timeout_s=options.timeout_s,
        tree_id=options.tree_id,
        plugin_dirs=tuple(str(p) for p in plugin_dirs),
    )

    def on_record(record: dict[str, Any]) -> None:
        if record.get("status") == "INTERRUPTED":  # Ctrl-C reached the worker: not done
            return
        results.append(record)
        done[record["run_id"]] = record
        progress.finished(record)

    ray_log = out_dir / "ray.log"
    stop = StopSignals()
    try:
        # Ray prints worker deaths and warnings on this process's stdout/stderr: into ray.log
        with (
            open(ray_log, "a", encoding="utf-8") as log,
            contextlib.redirect_stdout(log),
            contextlib.redirect_stderr(log),
            RaySession(options.address, options.workers, ray_log) as session,
        ):
            stream.write(
                f"{len(pending)} runs on {session.description}, {session.capacity} "
                f"at a time; results in {results.path}\n"
            )
            stream.flush()
            with progress, stop:
                execute_on_ray(pending, job, session, on_record, stop=stop)
    except KeyboardInterrupt:
        return stop.received or "SIGINT"  # SIGINT: also raised before the handler was in
    return None


def _write_sweep_file(options: SweepOptions, runs: list[RunSpec], bad: list[BadScene]) -> None:
    data = {
        "tree": str(options.tree),
        "scenes": options.scenes,
        "random": options.random,
        "difficulty": options.difficulty,
        "seed": options.seed,
        "robots": [str(r) for r in options.robots],
        "features": options.features,
        "timeout_s": options.timeout_s,
        "runs": [r.run_id for r in runs],
        "bad_scenes": [b.file for b in bad],
    }
    path = options.out_dir / "sweep.json"
    path.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")


def _report(outcome: SweepOutcome, options: SweepOptions, stream: TextIO, hint: str) -> None:
    rate = outcome.summary["success"]
    out = options.out_dir
    if rate["runs"]:
        low, high = rate["wilson95"]
        stream.write(
            f"success {rate['successes']}/{rate['runs']} ({100 * low:.0f}-"
            f"{100 * high:.0f} % at 95 %), {outcome.summary['errors']} errors\n"
        )
    stream.write(f"wrote {out / 'results.jsonl'}, {out / 'summary.json'}, {out / 'summary.md'}\n")
    if outcome.interrupted:
        stream.write(
            f"interrupted: {outcome.finished} of {outcome.planned} runs are done and kept in "
            f"{out / 'results.jsonl'}; to resume, run the same command again:\n  {hint}\n"
        )
    stream.flush()
