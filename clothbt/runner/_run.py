"""`run()`: the one way a tree runs, for every backend (the CLI, the sweep and the tests
call it). One error boundary: a user's mistake is a `RunSetupError`; anything else that
goes wrong ends in a run folder with summary.json saying what happened."""

from __future__ import annotations

import contextlib
import os
import sys
import time
import traceback
from pathlib import Path
from typing import Any

import yaml

from ..bt import BehaviorTreeFactory, Tree
from ._backend import Backend, NoRobot
from ._errors import RunSetupError, capped
from ._inputs import RobotAndScene, load_robot_and_scene, load_tree, task_factory
from ._progress import ProgressSink, SilentProgress, TickProgress
from ._request import RunRequest, check_request
from ._run_folder import RunFolder, json_safe
from ._stops import RunStopped, StopSignals
from ._tick_loop import STATUS_MEANINGS, LoopResult, RunOutcome, tick_loop
from ._tick_watchdog import TickWatchdog


def run(request: RunRequest, *, progress: ProgressSink | None = None) -> RunOutcome:
    """Run `request.tree_file` (tree `request.tree_id`, else its main tree) on the chosen
    backend and write the run folder; returns how it ended.

    Raises `RunSetupError` for a mistake found before the first tick (a bad option, a file
    that does not load, a folder that cannot be written, a robot file that does not match
    its URDF, --gui without a display); when the run folder had been created, its
    summary.json then says status "ERROR". Whatever happens after that (a node raising, a
    node that never returns, Ctrl-C, SIGTERM, the hardware watchdog) is in the returned
    outcome and in summary.json. `progress` hears the start-up steps and every tick
    (None: silent).
    """
    sink = _Stages(progress if progress is not None else SilentProgress())
    check_request(request)
    sink.stage("loading the nodes and the tree")
    factory = task_factory(request.plugin_dirs, sink.warning)
    tree_id = load_tree(factory, Path(request.tree_file), request.tree_id)
    files = None
    if request.backend != "none":
        sink.stage("reading the robot and scene files")
        files = load_robot_and_scene(Path(request.robot_file), Path(request.scene_file))
    if request.gui:
        _check_display()
    folder = RunFolder(Path(request.tree_file).stem, path=request.out_dir)
    return _Run(request, sink, factory, tree_id, files, folder).execute()


def _check_display() -> None:
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        raise RunSetupError(
            "--gui needs a display and DISPLAY is not set: run on a desktop session, over "
            "ssh -X, or under xvfb-run; or drop --gui (--video records the overhead camera)"
        )


class _Stages:
    """The progress sink, remembering the start-up step under way (for the summary)."""

    def __init__(self, sink: ProgressSink):
        self.sink = sink
        self.current = "starting"
        self.silent = isinstance(sink, SilentProgress)

    def stage(self, message: str) -> None:
        self.current = message
        self.sink.stage(message)

    def warning(self, message: str) -> None:
        self.sink.warning(capped(message, 500))

    def update(self, state: TickProgress) -> None:
        self.sink.update(state)

    def close(self) -> None:
        self.sink.close()


class _Run:
    def __init__(
        self, request: RunRequest, sink: _Stages, factory: BehaviorTreeFactory, tree_id: str,
        files: RobotAndScene | None, folder: RunFolder,
    ):  # fmt: skip
        self.request = request
        self.sink = sink
        self.factory = factory
        self.tree_id = tree_id
        self.files = files
        self.folder = folder
        self.started = time.perf_counter()
        scene = files.scene if files is not None else None
        self.seed = request.seed if request.seed is not None or scene is None else scene.seed
        self.max_time_s = request.max_time_s
        if self.max_time_s is None and scene is not None:
            self.max_time_s = float(scene.max_time)
        self.base = self._base_summary()
        self.groot = None  # the Groot2 publisher of --groot

    def _base_summary(self) -> dict[str, Any]:
        request, files = self.request, self.files
        summary: dict[str, Any] = {
            "status": "ERROR", "status_meaning": STATUS_MEANINGS["ERROR"], "success": False,
            "ticks": 0, "wall_time_s": 0.0, "error": None,
            "tree_file": str(request.tree_file), "tree_id": self.tree_id,
            "backend": request.backend, "seed": self.seed, "max_time_s": self.max_time_s,
        }  # fmt: skip
        if files is not None:
            summary["robot"] = files.robot.name
            summary["robot_file"] = files.robot.source_file
            summary["scene"] = files.scene.source_file
        if request.backend == "sim":
            summary["features"] = request.features
        if request.backend == "none":
            summary["clock"] = request.clock
        return summary

    # -- the run -------------------------------------------------------------------------
    def execute(self) -> RunOutcome:
        backend: Backend | None = None
        with StopSignals() as stops:
            self.stops = stops
            try:
                with stops.deferred():
                    self._write_inputs()
                backend = self._open_backend()
                tree = self.factory.create_tree(
                    self.tree_id, clock=backend.clock, services=backend.services
                )
                backend.start_recording(self.folder)
                self.groot = self._serve_groot(tree)
            except RunStopped as caught:
                stop = stops.resolve(caught)
                self._close_quietly(backend)
                message = f"{stop.message} during start-up ({self.sink.current})"
                return self._early_end("INTERRUPTED", message, stop.signal_name)
            except KeyboardInterrupt:  # no handler installed (not the main thread)
                self._close_quietly(backend)
                return self._early_end("INTERRUPTED", "interrupted during start-up "
                                       f"({self.sink.current})", "SIGINT")  # fmt: skip
            except BaseException as exc:  # SystemExit included: never a silent end
                self._close_quietly(backend)
                setup_error = _as_setup_error(exc, self.sink.current)
                if setup_error is None:
                    self._write_traceback()
                    message = f"start-up failed ({self.sink.current}): {type(exc).__name__}: {exc}"
                    return self._early_end("ERROR", message)
                self._early_end("ERROR", setup_error.message)
                setup_error.folder = self.folder.path
                raise setup_error from None
            try:
                result = self._tick(tree, backend)
                with stops.deferred():
                    summary = self._summary(result, tree, backend)
            finally:
                with stops.deferred():
                    self._close_quietly(self.groot)
                    self._close_quietly(backend)
            with stops.deferred():
                self.folder.write_json("summary.json", summary)
                self.sink.close()
            outcome = RunOutcome(
                status=result.status, ticks=result.ticks, wall_time_s=result.wall_time_s,
                folder=self.folder.path, error=result.error, summary=summary,
                signal_name=result.signal_name,
            )  # fmt: skip
            if self.request.backend != "none":
                self._plot(outcome)
        return outcome

    def _write_inputs(self) -> None:
        tree_file = Path(self.request.tree_file)
        self.folder.file("tree.xml").write_bytes(tree_file.read_bytes())
        if self.files is None:
            return
        scene = self.files.scene.model_copy(update={"seed": self.seed,
                                                    "max_time": self.max_time_s})  # fmt: skip
        for name, config in (("robot.yaml", self.files.robot), ("scene.yaml", scene)):
            data = config.model_dump(mode="json")
            text = yaml.safe_dump(data, sort_keys=False)
            self.folder.file(name).write_text(text, encoding="utf-8")

    def _open_backend(self) -> Backend:
        request = self.request
        period = 1.0 / request.rate_hz if request.rate_hz else None
        if request.backend == "none":
            return NoRobot(request.clock, request.rate_hz, request.max_time_s)
        assert self.files is not None
        robot, scene = self.files.robot, self.files.scene
        if request.backend == "sim":
            from ._sim_session import SimSession

            return SimSession(
                robot, scene, features=request.features, seed=self.seed, gui=request.gui,
                noise_std=request.noise_m, dropout=request.dropout, period_s=period,
                max_time_s=self.max_time_s, video=request.video, stage=self.sink.stage,
            )  # fmt: skip
        from ._hardware import HardwareSession

        assert self.seed is not None
        return HardwareSession(robot, scene, seed=self.seed, period_s=period,
                               max_time_s=self.max_time_s, stage=self.sink.stage)  # fmt: skip

    def _serve_groot(self, tree: Tree):
        """The Groot2 publisher of `--groot PORT`, or None (it imports ZeroMQ: only then)."""
        request = self.request
        if request.groot_port is None:
            return None
        from ..groot2 import Groot2Publisher, PublisherError

        port, bind = request.groot_port, request.groot_bind
        self.sink.stage(f"serving Groot2 on {bind}:{port} (PUB {port + 1})")
        try:
            return Groot2Publisher(tree, port, bind)
        except PublisherError as exc:
            raise RunSetupError(f"--groot {port}: {exc}") from None

    def _paused(self, tree: Tree, watchdog: TickWatchdog):
        """While a Groot2 breakpoint holds a tick, the tick watchdog does not count."""
        paths = {node.uid: node.path for node in tree.nodes}

        def paused(uid: int | None) -> None:
            if uid is None:
                watchdog.watch()  # the rest of the tick gets the whole --tick-timeout
                return
            watchdog.done()
            self.sink.warning(f"paused by a Groot2 breakpoint at {paths.get(uid, uid)}; "
                              "continue from Groot2")  # fmt: skip

        return paused

    def _tick(self, tree: Tree, backend: Backend) -> LoopResult:
        request = self.request
        hardware = request.backend == "hardware"
        timeout = request.tick_timeout_s if hardware else request.effective_tick_timeout_s
        watchdog = TickWatchdog(self.stops, timeout, on_hard_exit=self._hard_exit)
        if hardware:

            def tripped(reason: str) -> None:
                watchdog.trip("WATCHDOG", f"the safety watchdog stopped the robot: {reason}")

            backend.on_trip(tripped)  # type: ignore[attr-defined]
        if self.groot is not None:
            self.groot.on_pause = self._paused(tree, watchdog)
        self.sink.stage(f"running {self.tree_id} ({request.backend})")
        progress = None if self.sink.silent else self._progress_hook(backend)
        with watchdog:
            return tick_loop(
                tree, self.folder, stops=self.stops, watchdog=watchdog,
                period_s=backend.period_s, max_ticks=request.max_ticks,
                on_tick=backend.on_tick, progress=progress,
            )  # fmt: skip

    def _progress_hook(self, backend: Backend):
        from ._sim_session import running_leaf

        def update(tree: Tree, ticks: int, wall: float) -> None:
            self.sink.update(TickProgress(
                ticks=ticks, time_s=backend.run_time_s(), wall_time_s=wall,
                node=running_leaf(tree), error_m=backend.feature_error_m(),
                max_time_s=backend.max_time_s,
            ))  # fmt: skip

        return update

    # -- the summary ---------------------------------------------------------------------
    def _summary(self, result: LoopResult, tree: Tree, backend: Backend) -> dict[str, Any]:
        summary = dict(self.base)
        summary.update({
            "status": result.status, "status_meaning": STATUS_MEANINGS.get(result.status, ""),
            "success": result.status == "SUCCESS", "ticks": result.ticks,
            "wall_time_s": round(result.wall_time_s, 6), "error": result.error,
        })  # fmt: skip
        if result.signal_name:
            summary["signal"] = result.signal_name
        if result.stuck_node:
            summary["stuck_node"] = result.stuck_node
        try:
            summary.update(backend.summarize(result.status))
        except Exception as exc:  # never lose the summary to a failing report
            summary["summary_error"] = f"{type(exc).__name__}: {exc}"
        summary["blackboard"] = {k: json_safe(v) for k, v in tree.root_blackboard.items()}
        summary["node_statistics"] = result.node_statistics
        return summary

    def _early_end(self, status: str, message: str, signal_name: str | None = None) -> RunOutcome:
        """The run ended before its first tick: summary.json says why."""
        summary = dict(self.base)
        wall = time.perf_counter() - self.started
        summary.update({"status": status, "status_meaning": STATUS_MEANINGS[status],
                        "error": capped(message), "wall_time_s": round(wall, 6),
                        "stage": self.sink.current})  # fmt: skip
        if signal_name:
            summary["signal"] = signal_name
        with self.stops.deferred():
            self.folder.write_json("summary.json", summary)
            self.sink.close()
        return RunOutcome(status=status, ticks=0, wall_time_s=wall, folder=self.folder.path,
                          error=summary["error"], summary=summary,
                          signal_name=signal_name)  # fmt: skip

    def _hard_exit(self, stop: RunStopped) -> None:
        """The watchdog ends the process: the summary it leaves (from its own thread)."""
        summary = dict(self.base)
        summary.update({"status": stop.status, "status_meaning": STATUS_MEANINGS[stop.status],
                        "error": stop.message, "stuck_node": stop.node, "hard_exit": True,
                        "wall_time_s": round(time.perf_counter() - self.started, 6)})  # fmt: skip
        self.folder.write_json("summary.json", summary)
        with contextlib.suppress(Exception):
            sys.stderr.write(f"\nerror: {stop.message}\nrun folder: {self.folder.path}\n")
            sys.stderr.flush()

    def _plot(self, outcome: RunOutcome) -> None:
        from ._plots import plot_run

        self.stops.rearm()  # a run stopped by a signal still gets its plots, unless asked again
        try:
            self.sink.stage("drawing the plots")
            plot_run(self.folder.path)
        except (RunStopped, KeyboardInterrupt) as caught:
            stop = self.stops.resolve(caught) if isinstance(caught, RunStopped) else None
            with self.stops.deferred():
                outcome.summary["plots"] = ("interrupted while drawing; redraw them with "
                                            f"clothbt plot {self.folder.path}")  # fmt: skip
                self.folder.write_json("summary.json", outcome.summary)
            outcome.signal_name = (stop.signal_name if stop else None) or "SIGINT"
        except Exception as exc:  # a plot that fails does not fail the run
            with self.stops.deferred():
                outcome.summary["plots"] = f"failed: {type(exc).__name__}: {exc}"
                self.folder.write_json("summary.json", outcome.summary)
        finally:
            self.sink.close()

    def _write_traceback(self) -> None:
        with contextlib.suppress(OSError):
            self.folder.file("traceback.txt").write_text(traceback.format_exc(), encoding="utf-8")

    @staticmethod
    def _close_quietly(closable: Any) -> None:
        if closable is not None:
            with contextlib.suppress(Exception):
                closable.close()


def _as_setup_error(exc: BaseException, stage: str) -> RunSetupError | None:
    """The user-facing error behind an exception raised while starting a run, if it is
    one: a bad file found late (a URDF that does not match the robot file), a simulation
    that cannot start, a hardware section that does not fit."""
    if isinstance(exc, RunSetupError):
        return exc
    from ..config import ConfigError

    if isinstance(exc, ConfigError):
        return RunSetupError(str(exc))
    if isinstance(exc, MemoryError):
        return RunSetupError(f"out of memory while {stage}: reduce cloth.resolution or "
                             "camera.resolution in the scene file")  # fmt: skip
    module = type(exc).__module__
    if module.startswith("clothbt.adapters.hardware"):
        from ..adapters.hardware import HardwareConfigError

        if isinstance(exc, HardwareConfigError):
            return RunSetupError(str(exc))
    if module.startswith("clothbt.adapters.sim"):
        from ..adapters.sim import SimulationError

        if isinstance(exc, SimulationError):
            return RunSetupError(f"the simulation could not start ({stage}): {exc}")
    return None
