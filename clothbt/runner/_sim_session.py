"""A simulated run: the PyBullet world, its feature sensor, the TaskContext, the records."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..bt import NodeStatus, Tree

if TYPE_CHECKING:
    from ._video import OverheadVideo
from ..task import TaskContext
from ._task_record import TaskRecord
from ._task_setup import build_task_context


class SimSession:
    """Everything one simulated run needs, built from the robot and scene files (the
    `Backend` of `--backend sim`).

    `features`: "camera" (rendered images, ArUco detection) or "ground_truth" (positions from
    the cloth mesh, with optional `noise_std` (m) and `dropout` (probability per feature and
    frame)). The tree ticks every `period_s` of simulated time (default: 1 / camera rate);
    the run stops with TIMEOUT after `max_time_s` (default: the scene's max_time).
    `stage(message)` is told each start-up step.
    """

    name = "sim"

    def __init__(
        self, robot, scene, *, features: str = "camera", seed: int | None = None,
        gui: bool = False, noise_std: float = 0.0, dropout: float = 0.0,
        cache_dir: str | Path | None = None, period_s: float | None = None,
        max_time_s: float | None = None, video: bool = False,
        stage: Callable[[str], None] | None = None,
    ):  # fmt: skip
        from ..adapters.sim import GroundTruthFeatureSensor, NoisyTableHeight, SimWorld
        from ..adapters.sim.camera_cloth import SimCameraClothSensor

        stage = stage if stage is not None else _no_stage
        self.robot = robot
        self.scene = scene
        self.seed = scene.seed if seed is None else int(seed)
        self.features_kind = features
        self.video = video
        self.max_time_s = float(scene.max_time if max_time_s is None else max_time_s)
        cloth = scene.cloth
        nx, ny = cloth.resolution
        stage(f"building the simulated world: table, {nx} x {ny} cloth, robot {robot.name}"
              + (f", {len(cloth.initial)} initial deformation(s)" if cloth.initial else "")
              + f", {cloth.settle_time:g} s of settling")  # fmt: skip
        self.world = SimWorld(robot, scene, gui=gui, seed=self.seed, cache_dir=cache_dir)
        self.period_s = period_s if period_s is not None else 1.0 / float(scene.camera.rate_hz)
        try:
            if features == "camera":
                stage("camera: printing the markers on the cloth")
                self.sensor = self._camera_sensor()
            elif features == "ground_truth":
                self.sensor = GroundTruthFeatureSensor(
                    self.world, noise_std=noise_std, dropout=dropout, seed=self.seed
                )
            else:
                raise ValueError(f"--features must be camera or ground_truth, not {features!r}")
            world = self.world
            rng = np.random.default_rng(self.seed)  # the task's; the simulated perception's
            table_height = NoisyTableHeight(
                float(scene.table.height), scene.simulation.table_height_noise, rng
            )
            self.cloth = SimCameraClothSensor.from_world(world, seed=self.seed)
            stage("measuring the arm's reach on the table (inverse kinematics)")
            self.task = build_task_context(
                robot, scene, base=world.base, arm=world.arm, gripper=world.gripper,
                features=self.sensor, cloth=self.cloth, clock=world.clock,
                control_period=self.period_s, seed=self.seed, rng=rng,
                table_height_sensor=table_height,
            )  # fmt: skip
        except BaseException:
            self.world.close()
            raise
        self._initial = self.world.ground_truth()
        self._time_to_tolerance: float | None = None
        self._record: TaskRecord | None = None
        self.last_truth = self._initial
        self._video: OverheadVideo | None = None

    def _camera_sensor(self):
        from ..adapters.sim.camera import build_scene_camera_sensor

        return build_scene_camera_sensor(self.world, self.scene, seed=self.seed)

    @property
    def clock(self):
        return self.world.clock

    @property
    def services(self) -> TaskContext:
        return self.task

    def run_time_s(self) -> float:
        return self.world.clock.now()

    def feature_error_m(self) -> float | None:
        return float(self.last_truth.stacked_error)

    # -- recording -------------------------------------------------------------------------
    def start_recording(self, folder, video: bool | None = None) -> None:
        video = self.video if video is None else video
        self._folder = folder
        self._record = TaskRecord(self.task, folder.file("time_series.csv"), ground_truth=True)
        if video:
            from ._video import OverheadVideo

            self._video = OverheadVideo(folder.file("overhead.mp4"), self)

    def on_tick(self, tree: Tree, ticks: int) -> tuple[str, str] | None:
        """Record one row; stop the run when the time limit has passed."""
        world = self.world
        truth = self.last_truth = world.ground_truth()
        if self._time_to_tolerance is None and truth.feature_errors.max() <= self.scene.tolerance:
            self._time_to_tolerance = truth.time
        node = running_leaf(tree)
        measured: dict[int, np.ndarray] = {}
        if self._record is not None:
            _, measured, _ = self._record.record(world.clock.now(), node, truth.stacked_error)
        if self._video is not None:
            self._video.capture(node, measured, truth)
        if world.clock.now() >= self.max_time_s:
            return "TIMEOUT", (
                f"max_time reached: {self.max_time_s:g} s of simulated time "
                "(--max-time, else the scene's max_time)"
            )
        return None

    def summarize(self, status: str) -> dict[str, Any]:
        truth = self.world.ground_truth()
        pairs = zip(truth.feature_ids, truth.feature_errors, strict=True)
        errors = {int(f): round(float(e), 5) for f, e in pairs}
        summary = {
            "sim_time_s": round(self.world.clock.now(), 4),
            "initial_feature_error_m": round(float(self._initial.stacked_error), 5),
            "final_feature_error_m": round(float(truth.stacked_error), 5),
            "per_feature_error_m": errors,
            "max_feature_error_m": round(float(truth.feature_errors.max()), 5),
            "tolerance_m": self.scene.tolerance,
            "time_to_tolerance_s": self._time_to_tolerance,
            "coverage": round(float(truth.coverage), 4),
            "initial_coverage": round(float(self._initial.coverage), 4),
            "features": self.features_kind,
        }
        if self._record is not None:
            summary.update(self._record.summary())
            self._write_geometry(truth)
        return summary

    def _write_geometry(self, truth) -> None:
        table = self.task.table
        geometry = {
            "table_corners": table.corners_in_world().tolist(),
            "cloth_start": cloth_outline(self.world, self._initial.vertices),
            "cloth_end": cloth_outline(self.world, truth.vertices),
            "targets": {str(k): v.tolist() for k, v in self.task.targets.items()},
            "standing_positions": [list(p) for p in self.task.log.standing_positions],
        }
        self._folder.file("geometry.json").write_text(json.dumps(geometry), encoding="utf-8")

    def close(self) -> None:
        if self._record is not None:
            self._record.close()
        if self._video is not None:
            self._video.close()
        self.cloth.close()
        self.world.close()


def _no_stage(message: str) -> None:
    pass


def running_leaf(tree: Tree) -> str:
    """Name of the deepest RUNNING node (what the robot is doing now)."""
    name = ""
    for node in tree.nodes:
        if node.status is NodeStatus.RUNNING:
            name = node.name
    return name


def cloth_outline(world, vertices: np.ndarray) -> list[list[float]]:
    """xy of the cloth's boundary vertices, in order around the grid."""
    nx, ny = world.cloth_grid.nx, world.cloth_grid.ny
    grid = vertices[:, :2].reshape(ny, nx, 2)
    ring = [*grid[0, :], *grid[1:, -1], *grid[-1, -2::-1], *grid[-2:0:-1, 0]]
    return [[round(float(x), 4), round(float(y), 4)] for x, y in ring]
