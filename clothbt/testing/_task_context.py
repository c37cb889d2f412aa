"""A complete TaskContext of fakes: for unit tests of task nodes and plugin nodes.

The robot and sensors are the fakes of this package, on one ManualClock; the configuration
and the control layer's models are the real ones, built from a robot file (default: the
shipped `robots/a1_gluon.yaml`) and a scene (default: a small one made around the targets).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from clothbt.adapters import KnownTableHeight
from clothbt.bt import ManualClock
from clothbt.task import TaskContext, scene_targets

from ._fake_arm import FakeArm
from ._fake_base import FakeBase
from ._fake_cloth import FakeClothSensor
from ._fake_features import FakeFeatureSensor
from ._fake_gripper import FakeGripper

#: The robot file the fake context is built from by default (in a clothbt checkout).
SHIPPED_ROBOT = Path(__file__).resolve().parents[2] / "robots" / "a1_gluon.yaml"
FAKE_CONTROL_PERIOD = 1.0 / 30.0  # s, as the shipped scenes' camera rate
_TABLE_MARGIN = 0.15  # m of table around the default scene's targets

if TYPE_CHECKING:  # the configuration and control layers load on first use: the kit stays light
    from clothbt.config import RobotConfig, SceneConfig
    from clothbt.control import BaseKeepOut, DifferentialIk, MobileManipulatorKinematics, TableTop


@dataclass
class FakeTaskContext(TaskContext):
    """A TaskContext whose devices are the fakes (typed as such, for tests to drive them)."""

    base: FakeBase
    arm: FakeArm
    gripper: FakeGripper
    features: FakeFeatureSensor
    table_height_sensor: KnownTableHeight
    cloth: FakeClothSensor
    clock: ManualClock


def fake_task_context(
    targets: Mapping[int, Sequence[float]] | None = None,
    feature_xyz: Mapping[int, Sequence[float]] | None = None,
    *,
    robot: RobotConfig | str | Path | None = None,
    scene: SceneConfig | str | Path | None = None,
    clock: ManualClock | None = None,
    table_height: float = 0.28,
    base_pose: tuple[float, float, float] | None = None,
    seed: int = 0,
) -> FakeTaskContext:
    """A complete `clothbt.task.TaskContext`: fake devices on one ManualClock, the real
    configuration and control models (kinematics, IK, table, keep-out, reach).

    targets: feature id -> target xy (m, world). Without `scene`, a small scene is made
      around them: the table (top at `table_height`, m) covers them with a margin, the robot
      starts in front of its -y side facing it. With `scene` (a file or a SceneConfig) its
      targets apply, overridden by `targets`.
    feature_xyz: feature id -> where the feature is (m); default: on its target, on the
      table. Move or hide features later through `ctx.features` (a FakeFeatureSensor).
    robot: a robot file or RobotConfig; default the shipped `robots/a1_gluon.yaml`. The fake
      arm has its joints, speed limits and home (it starts at home).
    base_pose: (x m, y m, yaw rad) the fake base starts at; default the scene's start pose.
    The cloth sensor (a FakeClothSensor, `ctx.cloth`) sees the scene's cloth spread.
    Pass the context's clock to `create_tree(..., clock=ctx.clock, services=ctx)`.
    """
    from clothbt.config import SceneConfig, load_scene

    robot_config = _robot(robot)
    if scene is None:
        if not targets:
            raise ValueError("fake_task_context needs targets (feature id -> xy) or a scene")
        scene_config = _scene_around(targets, table_height, robot_config)
    else:
        scene_config = scene if isinstance(scene, SceneConfig) else load_scene(scene)
    goal = scene_targets(scene_config)
    goal.update({int(i): np.asarray(xy, dtype=float) for i, xy in (targets or {}).items()})
    height = float(scene_config.table.height)
    clock = clock if clock is not None else ManualClock()
    start = scene_config.start_pose_for(robot_config.name)
    pose = base_pose or (float(start.position[0]), float(start.position[1]), float(start.yaw))

    ids = sorted(goal)
    placed = feature_xyz or {}
    xyz = np.array([placed.get(i, (*goal[i], height)) for i in ids], dtype=float)
    limits = robot_config.base.max_velocity
    arm = robot_config.arm
    models = _control_models(robot_config, scene_config, pose)
    spread = scene_config.cloth.pose
    return FakeTaskContext(
        base=FakeBase(clock, (limits.linear, limits.lateral, limits.angular), pose),
        arm=FakeArm(clock, arm.joints, arm.max_joint_velocity, arm.home),
        gripper=FakeGripper(clock, close_s=robot_config.gripper.close_duration),
        features=FakeFeatureSensor(clock, ids, xyz.reshape(len(ids), 3)),
        table_height_sensor=KnownTableHeight(height),
        cloth=FakeClothSensor.rectangle(
            clock, spread.position, scene_config.cloth.size, spread.yaw
        ),
        clock=clock,
        robot=robot_config,
        scene=scene_config,
        targets=goal,
        table_height=height,
        rng=np.random.default_rng(seed),
        kinematics=models.kinematics,
        ik=models.ik,
        table=models.table,
        keep_out=models.keep_out,
        reach=models.reach,
        control_period=FAKE_CONTROL_PERIOD,
    )


def _robot(robot: RobotConfig | str | Path | None) -> RobotConfig:
    from clothbt.config import RobotConfig, load_robot

    if isinstance(robot, RobotConfig):
        return robot
    if robot is None:
        if not SHIPPED_ROBOT.is_file():
            raise FileNotFoundError(
                f"fake_task_context: the shipped robot file {SHIPPED_ROBOT} is not there (an "
                "installed clothbt has no robots/ folder): pass robot='path/to/robot.yaml'"
            )
        return _load_robot_once(str(SHIPPED_ROBOT))
    return load_robot(robot)


@functools.lru_cache(maxsize=8)
def _load_robot_once(path: str) -> RobotConfig:
    from clothbt.config import load_robot

    return load_robot(path)  # frozen pydantic model: safe to share between contexts


def _scene_around(
    targets: Mapping[int, Sequence[float]], table_height: float, robot: RobotConfig
) -> SceneConfig:
    """A small scene whose table and spread cloth cover the targets."""
    from clothbt.config import SceneConfig
    from clothbt.control.mpc import footprint_radius

    xy = np.array([targets[i] for i in sorted(targets)], dtype=float).reshape(-1, 2)
    low, high = xy.min(axis=0), xy.max(axis=0)
    centre = (low + high) / 2.0
    cloth = np.maximum(high - low, 0.1)
    table = cloth + 2.0 * _TABLE_MARGIN
    safe_distance = 0.05
    front = (
        centre[1] - table[1] / 2.0 - safe_distance - footprint_radius(robot.base, facing_table=True)
    )
    features = [
        {"id": int(i), "marker": n, "uv": [float(v) for v in np.clip((p - low) / cloth, 0, 1)]}
        for n, (i, p) in enumerate(zip(sorted(targets), xy, strict=True))
    ]
    return SceneConfig.model_validate({
        "description": "fake_task_context scene: a table under the targets",
        "table": {"size": table.tolist(), "height": table_height, "position": centre.tolist()},
        "cloth": {"size": cloth.tolist(), "resolution": [5, 5], "mass": 0.3,
                  "pose": {"position": centre.tolist()}},
        "features": features,
        "targets": {int(i): [float(v) for v in xy[n]] for n, i in enumerate(sorted(targets))},
        "tolerance": 0.03,
        "camera": {"position": [*centre.tolist(), table_height + 1.2],
                   "look_at": [*centre.tolist(), table_height], "fov_deg": 60,
                   "resolution": [320, 240], "rate_hz": 30},
        "robot_start": {"position": [float(centre[0]), float(front)], "yaw": math.pi / 2},
        "safe_distance": safe_distance,
        "max_time": 60,
    })  # fmt: skip


class _ControlModels(NamedTuple):
    kinematics: MobileManipulatorKinematics
    ik: DifferentialIk
    table: TableTop
    keep_out: BaseKeepOut
    reach: float


def _control_models(
    robot: RobotConfig, scene: SceneConfig, base_pose: tuple[float, float, float]
) -> _ControlModels:
    """kinematics, ik, table, keep_out and reach, as the runner builds them."""
    from clothbt.control import BaseKeepOut, DifferentialIk, TableTop
    from clothbt.control.ik import DifferentialIkSettings
    from clothbt.control.kinematics import (
        MobileManipulatorKinematics,
        description_from_robot_config,
    )
    from clothbt.control.mpc import footprint_radius

    kinematics = MobileManipulatorKinematics(description_from_robot_config(robot))
    table = TableTop.from_config(scene.table)
    keep_out = BaseKeepOut(
        table, float(scene.safe_distance), footprint_radius(robot.base, facing_table=True)
    )
    ik = DifferentialIk(kinematics, table, DifferentialIkSettings(dt=FAKE_CONTROL_PERIOD))
    reach = _reach(robot, base_pose, float(scene.table.height), ik, kinematics)
    return _ControlModels(kinematics, ik, table, keep_out, reach)


_REACH_CACHE: dict[tuple[str, tuple[float, float, float], float], float] = {}


def _reach(
    robot: RobotConfig, base_pose: tuple[float, float, float], table_height: float,
    ik: DifferentialIk, kinematics: MobileManipulatorKinematics,
) -> float:  # fmt: skip
    """As the runner: 95 % of the reach the IK measures (cached: a search takes 0.2 s)."""
    from clothbt.control import tabletop_reach

    key = (robot.model_dump_json(), base_pose, table_height)
    if key not in _REACH_CACHE:
        _REACH_CACHE[key] = 0.95 * tabletop_reach(
            kinematics, ik, robot.arm.home, base_pose, table_height
        )
    return _REACH_CACHE[key]
