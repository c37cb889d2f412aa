"""One PyBullet world per run: ground, box table, cloth, robot, and its adapters.

Time: `world.time` (s) is task time; it starts at 0 once the scene's initial
perturbations are done and the cloth has settled, and moves only in `step()`, by whole
physics steps of `dt`. Each step first advances the commanded base, arm and gripper by
dt, poses the robot, then lets PyBullet integrate the cloth, then checks its numerical
health (raising `SimulationError`, never hanging).
"""

from __future__ import annotations

import contextlib
from pathlib import Path

import numpy as np
import pybullet as p

from clothbt.config import RobotConfig, SceneConfig

from ._arm import SimArm
from ._base import SimMobileBase
from ._clock import SimClock
from ._cloth import SimCloth
from ._errors import SimulationError
from ._geometry2d import convex_polygon_distance, rectangle_corners
from ._grasp import AnchorHolder
from ._gripper import SimGripper
from ._ground_truth import CoverageRaster, FeatureInterpolator, GroundTruth
from ._perturbation import run_perturbation
from ._robot_bodies import RobotBodies
from ._transforms import yaw_quaternion

GRAVITY = 9.81  # m/s^2


class SimWorld:
    """The simulated scene with its robot.

    Adapters (the Protocols of `clothbt.adapters`): `base`, `arm`, `gripper`, `clock`;
    features come from `GroundTruthFeatureSensor(world)` or the camera sensor.
    For rendering: `client` (PyBullet client id), `cloth_id`, `cloth_grid` (vertex / uv
    layout), `apply_cloth_texture(path)`.
    """

    def __init__(
        self,
        robot: RobotConfig,
        scene: SceneConfig,
        *,
        gui: bool = False,
        seed: int | None = None,
        cache_dir: str | Path | None = None,
        apply_initial: bool = True,
    ):
        self.robot_config = robot
        self.scene_config = scene
        self.seed = scene.seed if seed is None else int(seed)
        self.dt = float(scene.simulation.timestep)
        self.client = p.connect(p.GUI if gui else p.DIRECT)
        if self.client < 0:
            raise SimulationError("could not connect to PyBullet" + (" GUI" if gui else ""))
        self._closed = False
        self._task_steps = 0
        self._physics_steps = 0
        self._preparing = True
        self._vertex_cache: np.ndarray | None = None
        self._steps_since_check = 0
        self._check_interval = scene.simulation.health_check_interval
        try:
            self._build(cache_dir)
            if gui:
                self._aim_gui_camera()
            self._cloth.check_health(self._vertices(), self.dt, self._when)
            if apply_initial:
                self._apply_initial_deformation()
            self._preparing = False
        except BaseException:
            self.close()
            raise

    # -- construction ----------------------------------------------------------------------
    def _build(self, cache_dir: str | Path | None) -> None:
        c, scene = self.client, self.scene_config
        p.resetSimulation(p.RESET_USE_DEFORMABLE_WORLD, physicsClientId=c)
        p.setGravity(0.0, 0.0, -GRAVITY, physicsClientId=c)
        p.setTimeStep(self.dt, physicsClientId=c)
        p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0, physicsClientId=c)
        plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=c)
        self.ground_id = p.createMultiBody(0.0, plane, physicsClientId=c)
        table = scene.table
        half = [table.size[0] / 2.0, table.size[1] / 2.0, table.height / 2.0]
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        visual = p.createVisualShape(
            p.GEOM_BOX, halfExtents=half, rgbaColor=[0.55, 0.4, 0.25, 1.0], physicsClientId=c
        )
        self.table_id = p.createMultiBody(
            0.0,
            shape,
            visual,
            basePosition=[table.position[0], table.position[1], table.height / 2.0],
            baseOrientation=yaw_quaternion(table.yaw),
            physicsClientId=c,
        )
        p.changeDynamics(self.table_id, -1, lateralFriction=table.friction, physicsClientId=c)
        self._cloth = SimCloth(c, scene, Path(cache_dir) if cache_dir is not None else None)
        if scene.cloth.texture is not None:
            self._cloth.apply_texture(scene.cloth.texture)
        self._features = FeatureInterpolator(self._cloth.grid, scene)
        self._coverage = CoverageRaster(self._cloth.grid, scene.table)
        self._bodies = RobotBodies(c, self.robot_config)
        self.base = SimMobileBase(
            self.robot_config.base, scene.start_pose_for(self.robot_config.name)
        )
        self.arm = SimArm(self.robot_config.arm, self._bodies.arm_lower, self._bodies.arm_upper)
        self.gripper = SimGripper(
            self.robot_config.gripper,
            AnchorHolder(c, self._cloth),
            self._vertices,
            self._cloth.grid.triangles,
        )
        self._helper = AnchorHolder(c, self._cloth)
        self._pin = AnchorHolder(c, self._cloth)  # the helper's second hand: holds cloth still
        self.clock = SimClock(self)
        self._pose_robot()

    def _aim_gui_camera(self) -> None:
        table = self.scene_config.table
        target = [table.position[0], table.position[1], table.height]
        p.resetDebugVisualizerCamera(
            cameraDistance=max(table.size) * 1.4,
            cameraYaw=0.0,
            cameraPitch=-45.0,
            cameraTargetPosition=target,
            physicsClientId=self.client,
        )

    def _apply_initial_deformation(self) -> None:
        cloth = self.scene_config.cloth
        for perturbation in cloth.initial:
            run_perturbation(self, self._helper, self._pin, perturbation)
        self._physics_only(round(cloth.settle_time / self.dt))

    # -- stepping --------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """s of task time (0 when the task starts)."""
        return self._task_steps * self.dt

    @property
    def steps(self) -> int:
        """Physics steps of task time so far."""
        return self._task_steps

    def step(self, steps: int = 1) -> None:
        """Advance the world by `steps` physics steps of `dt` s."""
        for _ in range(int(steps)):
            self.base.advance(self.dt)
            self.arm.advance(self.dt)
            self.gripper.advance(self.dt)
            self._pose_robot()
            self._physics_step()
            self._task_steps += 1

    def _pose_robot(self) -> None:
        moved = self._bodies.write(
            self.base.root_link_in_world(),
            self.base.leg_angles(),
            self.arm.joint_positions(),
            self.gripper.finger_positions(),
        )
        if not moved:
            return  # the tool, and so the gripper's holder, is where it was
        position, quaternion = self._bodies.tcp_in_world()
        self.gripper.follow_tool(position, quaternion)

    def _physics_step(self) -> None:
        self._ensure_open()
        p.stepSimulation(physicsClientId=self.client)
        self._physics_steps += 1
        self._vertex_cache = None
        self._steps_since_check += 1
        if self._steps_since_check >= self._check_interval:
            elapsed = self._steps_since_check * self.dt
            self._cloth.check_health(self._vertices(), elapsed, self._when)
            self._steps_since_check = 0

    def _vertices(self) -> np.ndarray:
        """(n, 3) m, grid order, read from PyBullet at most once per step."""
        if self._vertex_cache is None:
            self._vertex_cache = self._cloth.positions()
        return self._vertex_cache

    def _when(self) -> str:
        if self._preparing:
            return f"scene preparation (physics step {self._physics_steps})"
        return f"t={self.time:.3f} s"

    def _physics_only(self, steps: int) -> None:
        """Step the physics without advancing task time (scene preparation)."""
        for _ in range(steps):
            self._physics_step()

    def move_helper_and_step(
        self, position, quaternion=(0.0, 0.0, 0.0, 1.0), steps: int = 1
    ) -> None:
        """Used by the scene preparation: place the hidden helper gripper, step physics."""
        self._helper.move_to(position, quaternion)
        self._physics_only(steps)

    # -- ground truth ----------------------------------------------------------------------
    @property
    def cloth_id(self) -> int:
        return self._cloth.body_id

    @property
    def cloth_grid(self):
        """`ClothGrid`: vertex index j * nx + i, uv, triangles, rest shape."""
        return self._cloth.grid

    def cloth_vertices(self) -> np.ndarray:
        """(n, 3) m in world, grid order, as of the last step."""
        return self._vertices().copy()

    @property
    def feature_ids(self) -> np.ndarray:
        return self._features.ids.copy()

    def feature_positions(self) -> np.ndarray:
        """(k, 3) m in world, rows in `feature_ids` order."""
        return self._features.positions(self._vertices())

    def feature_targets_xy(self) -> np.ndarray:
        """(k, 2) m in world."""
        return self._features.target_xy.copy()

    def stacked_feature_error(self) -> float:
        """m, ||s_target - s|| over the stacked xy of every feature."""
        return float(np.linalg.norm(self._features.errors(self.feature_positions())))

    def coverage(self) -> float:
        return self._coverage.coverage(self._vertices())

    def ground_truth(self) -> GroundTruth:
        xyz = self.feature_positions()
        errors = self._features.errors(xyz)
        return GroundTruth(
            time=self.time,
            vertices=self.cloth_vertices(),
            feature_ids=self.feature_ids,
            feature_xyz=xyz,
            target_xy=self.feature_targets_xy(),
            feature_errors=errors,
            stacked_error=float(np.linalg.norm(errors)),
            coverage=self.coverage(),
        )

    def tcp_pose_in_world(self) -> tuple[np.ndarray, np.ndarray]:
        """Tool point position (3,) m and rotation (3, 3), as posed for the last step."""
        return self._bodies.tcp_position_and_rotation()

    def robot_table_clearance(self) -> float:
        """m, xy distance between the base footprint and the table top (0 if overlapping)."""
        table = self.scene_config.table
        corners = rectangle_corners(table.position, table.size, table.yaw)
        return convex_polygon_distance(self.base.footprint_corners(), corners)

    def robot_table_contacts(self, margin: float = 0.0) -> list[str]:
        """Robot links touching the table (within `margin` m): the paper's requirement that
        the manipulator never hits the supporting table, checked on the robot's collision
        shapes (about 0.5 ms: call it at the control rate, not every physics step)."""
        return self._bodies.links_touching(self.table_id, margin)

    # -- rendering hooks -------------------------------------------------------------------
    def apply_cloth_texture(self, path: str | Path) -> None:
        """Map an image on the cloth by its uv (row (1 - v) * H of the image)."""
        self._cloth.apply_texture(path)

    @property
    def robot_body_ids(self) -> tuple[int, int]:
        """(base body, arm body) PyBullet ids."""
        return self._bodies.base_id, self._bodies.arm_id

    @property
    def tcp_link_index(self) -> int:
        """PyBullet link index of the arm's `tcp_frame` (before `tcp_offset`)."""
        return self._bodies.tcp_link

    # -- lifetime --------------------------------------------------------------------------
    def _ensure_open(self) -> None:
        if self._closed:
            raise SimulationError("the world was closed")

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            if p.isConnected(self.client):
                p.disconnect(self.client)

    def __enter__(self) -> SimWorld:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:
        with contextlib.suppress(Exception):
            self.close()
