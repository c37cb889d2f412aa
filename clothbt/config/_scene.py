"""Scene file model (`scenes/*.yaml`): table, cloth, features, targets, camera, robot start.

Frames: the world frame has z up and its origin on the ground. The cloth frame has its
origin at the centre of the spread cloth, x along `size[0]`; uv = (0, 0) is the cloth
corner at (-size[0]/2, -size[1]/2), u grows along x and v along y.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field, model_validator

from ._types import (
    Angle,
    Duration,
    ExistingFile,
    Friction,
    Name,
    PlanarPose,
    PositiveVec2,
    SourcedModel,
    StrictModel,
    Vec2,
    Vec3,
)

Unit = Annotated[float, Field(ge=0.0, le=1.0)]
UV = tuple[Unit, Unit]
MAX_GRID_SIDE = 200
MAX_GRID_VERTICES = 10_000  # PyBullet's cloth beyond it is far too slow to run a task on
GridCount = Annotated[int, Field(ge=2, le=MAX_GRID_SIDE)]
Radius = Annotated[float, Field(gt=0.0, le=5.0)]  # m
MAX_FEATURES = 50  # the ArUco dictionary DICT_4X4_50 has 50 markers
MAX_SEED = 2**32 - 1


class TableConfig(StrictModel):
    """A solid box standing on the ground; `size` is its top surface (m)."""

    size: PositiveVec2
    height: float = Field(gt=0.0, le=5.0, description="m, height of the top surface")
    position: Vec2 = (0.0, 0.0)
    yaw: Angle = 0.0
    friction: Friction = 0.5


class ClothPhysics(StrictModel):
    """Mass-spring parameters (PyBullet `loadSoftBody`). The defaults are stable at the
    default time step; at 1/240 s elastic stiffness above about 750 explodes."""

    elastic_stiffness: float = Field(default=100.0, gt=0.0, le=1e5)
    damping_stiffness: float = Field(default=0.1, ge=0.0, le=1e4)
    bending_stiffness: float = Field(default=2.0, ge=0.0, le=1e5)
    use_bending_springs: bool = True
    collision_margin: float = Field(default=0.005, gt=0.0, le=0.1, description="m")


Displacement = Annotated[float, Field(ge=-20.0, le=20.0)]  # m


# A folded flap holds on the table only while the bending springs are weaker than its
# friction: measured on 2.2 x 0.75 m cloths (31 x 11 and 61 x 21 grids, friction 1.0),
# a corner folded over stays folded for the length of a run at bending stiffness <= 0.2,
# stands up in a 6 cm crease at 0.5 and springs back within 2 s at the default 2.0.
FOLD_MAX_BENDING_STIFFNESS = 0.3


class Perturbation(StrictModel):
    """A hidden helper gripper grasps the cloth at `grasp` (uv), holding every vertex
    within `radius`, and moves it by `move` (dx, dy in m, world frame) over `duration` s,
    turning the held part by `turn` about the grasp point (yaw, rad, counter-clockwise seen
    from above), rising up to `lift` m half way and back down, then lets go. Cloth within
    `pin_radius` of each `pin` point (uv) is held where it lies meanwhile (a second hand).

    `kind` names what the move does to the cloth (checked against the parameters when
    given): "slide" (dragged along the table: no lift, no turn), "swing" (turned about the
    grasp point) or "fold" (a corner or edge lifted and laid over the cloth, its markers
    face down: needs a lift at least a quarter of the move, and a cloth soft enough to stay
    folded, see `FOLD_MAX_BENDING_STIFFNESS`)."""

    kind: Literal["slide", "swing", "fold"] | None = None
    grasp: UV
    move: tuple[Displacement, Displacement]
    lift: float = Field(default=0.0, ge=0.0, le=5.0, description="m")
    turn: Angle = Field(default=0.0, description="rad, yaw of the held part about the grasp point")
    pin: list[UV] = Field(
        default_factory=list, max_length=20, description="uv points held still during the move"
    )
    pin_radius: Radius = Field(default=0.05, description="m, cloth held around each pin")
    duration: Duration = Field(default=2.0, description="s")
    radius: Radius = Field(
        default=0.02, description="m, cloth held within this distance of the grasp point"
    )

    @model_validator(mode="after")
    def _parameters_fit_the_kind(self) -> Perturbation:
        distance = math.hypot(*self.move)
        if self.kind == "slide" and (self.lift > 0.0 or self.turn != 0.0):
            raise ValueError(
                "kind: slide moves the cloth along the table: set lift and turn to 0 "
                "(or kind: swing for a turn, kind: fold for a lift)"
            )
        if self.kind == "swing" and self.turn == 0.0:
            raise ValueError("kind: swing needs a turn (rad); without one it is a slide")
        if self.kind == "fold" and self.lift < 0.25 * distance:
            raise ValueError(
                f"kind: fold lays the grasped part over the cloth: lift ({self.lift} m) must "
                f"be at least a quarter of the move ({distance:.3f} m), or the part is "
                f"dragged instead of folded"
            )
        return self


class ClothConfig(StrictModel):
    size: PositiveVec2 = Field(description="m, along the cloth x and y")
    resolution: tuple[GridCount, GridCount] = Field(description="grid vertices along x, y")
    triangulation: Literal["diagonal", "diamond"] = Field(
        default="diagonal",
        description="cells split along one diagonal everywhere, or along the one square to "
        "the direction of the centre ('diamond': corners fold flat along i +- j = const)",
    )
    mass: float = Field(gt=0.0, le=100.0, description="kg, whole cloth")
    friction: Friction = 0.5
    pose: PlanarPose = Field(
        default_factory=PlanarPose, description="spread cloth centre on the table: the targets"
    )
    initial: list[Perturbation] = Field(default_factory=list, max_length=20)
    settle_time: float = Field(
        default=3.0, ge=0.0, le=60.0,
        description="s simulated after the perturbations before the task starts",
    )  # fmt: skip
    physics: ClothPhysics = Field(default_factory=ClothPhysics)
    texture: ExistingFile | None = Field(default=None, description="image mapped by the uv")

    @model_validator(mode="after")
    def _grid_not_too_fine(self) -> ClothConfig:
        nx, ny = self.resolution
        if nx * ny > MAX_GRID_VERTICES:
            raise ValueError(
                f"resolution: {nx} x {ny} = {nx * ny} vertices; at most {MAX_GRID_VERTICES} "
                "(PyBullet's cloth gets far too slow)"
            )
        return self

    @model_validator(mode="after")
    def _folds_can_hold(self) -> ClothConfig:
        stiffness = self.physics.bending_stiffness
        folds = [i for i, p in enumerate(self.initial) if p.kind == "fold"]
        if folds and self.physics.use_bending_springs and stiffness > FOLD_MAX_BENDING_STIFFNESS:
            raise ValueError(
                f"initial[{folds[0]}] is a fold, but with physics.bending_stiffness "
                f"{stiffness:g} the simulated cloth springs back open: set "
                f"physics.bending_stiffness to at most {FOLD_MAX_BENDING_STIFFNESS:g} "
                f"(0.1 holds folds flat)"
            )
        return self


class FeatureConfig(StrictModel):
    id: int = Field(ge=0, le=10_000)
    uv: UV
    marker: int = Field(ge=0, lt=MAX_FEATURES, description="ArUco id (DICT_4X4_50)")


Pixels = Annotated[int, Field(ge=1, le=4096)]


class CameraConfig(StrictModel):
    position: Vec3
    look_at: Vec3
    up: Vec3 = Field(default=(0.0, 1.0, 0.0), description="image 'up' direction in the world")
    fov_deg: float = Field(gt=0.0, lt=180.0, description="vertical field of view, degrees")
    resolution: tuple[Pixels, Pixels] = Field(description="pixels, width x height")
    rate_hz: float = Field(ge=0.1, le=1000.0, description="Hz, images per second: the tick rate")


class SimulationConfig(StrictModel):
    """Physics stepping, the health limits beyond which a run stops with an error, and the
    simulated robot's sensing errors."""

    timestep: float = Field(default=1.0 / 240.0, ge=1e-4, le=0.05, description="s")
    max_vertex_speed: float = Field(default=10.0, gt=0.0, le=1000.0, description="m/s")
    max_edge_stretch: float = Field(
        default=3.0, gt=1.0, le=100.0, description="ratio of an edge's length to its rest length"
    )
    health_check_interval: int = Field(
        default=4, ge=1, le=1000, description="physics steps between two cloth health checks"
    )
    table_height_noise: float = Field(
        default=0.008,
        ge=0.0,
        le=0.1,
        description="m, std of the table-top height the simulated robot perceives (a depth "
        "sensor's error): a grasp may close above the cloth and miss",
    )


class SceneConfig(SourcedModel):
    """A scene file. Paths are resolved (absolute) after loading."""

    description: str = Field(default="", max_length=10_000)
    table: TableConfig
    cloth: ClothConfig
    features: list[FeatureConfig] = Field(min_length=1, max_length=MAX_FEATURES)
    targets: dict[Annotated[int, Field(ge=0, le=10_000)], Vec2] = Field(
        default_factory=dict,
        max_length=MAX_FEATURES,
        description="m, world xy per feature id; default: spread cloth",
    )
    tolerance: float = Field(
        gt=0.0, le=10.0, description="m, xy distance at which a feature is at target"
    )
    camera: CameraConfig
    robot_start: PlanarPose = Field(default_factory=PlanarPose)
    robot_start_for: dict[Name, PlanarPose] = Field(
        default_factory=dict,
        max_length=100,
        description="start pose per robot name, where a robot's size needs another one",
    )
    safe_distance: float = Field(ge=0.0, le=10.0, description="m between base footprint and table")
    max_time: float = Field(gt=0.0, le=1e5, description="s of simulated time before giving up")
    seed: int = Field(default=0, ge=0, le=MAX_SEED)
    simulation: SimulationConfig = Field(default_factory=SimulationConfig)

    @model_validator(mode="after")
    def _unique_ids_and_known_targets(self) -> SceneConfig:
        seen_ids: set[int] = set()
        seen_markers: set[int] = set()
        for i, feature in enumerate(self.features):
            if feature.id in seen_ids:
                raise ValueError(f"features[{i}].id: duplicate feature id {feature.id}")
            if feature.marker in seen_markers:
                raise ValueError(f"features[{i}].marker: duplicate marker id {feature.marker}")
            seen_ids.add(feature.id)
            seen_markers.add(feature.marker)
        for target_id in self.targets:
            if target_id not in seen_ids:
                known = sorted(seen_ids)
                raise ValueError(f"targets: {target_id} is not a feature id (known: {known})")
        return self

    def start_pose_for(self, robot_name: str) -> PlanarPose:
        """The robot's start pose: its entry in `robot_start_for`, else `robot_start`."""
        return self.robot_start_for.get(robot_name, self.robot_start)

    def feature_ids(self) -> list[int]:
        return [f.id for f in self.features]

    def uv_to_spread_xy(self, uv: tuple[float, float]) -> tuple[float, float]:
        """World xy (m) of cloth point `uv` when the cloth lies spread at `cloth.pose`."""
        sx, sy = self.cloth.size
        local_x, local_y = (uv[0] - 0.5) * sx, (uv[1] - 0.5) * sy
        c, s = math.cos(self.cloth.pose.yaw), math.sin(self.cloth.pose.yaw)
        px, py = self.cloth.pose.position
        return (px + c * local_x - s * local_y, py + s * local_x + c * local_y)

    def target_xy(self, feature_id: int) -> tuple[float, float]:
        """World xy (m) a feature must reach: the override in `targets`, else its spot on
        the spread cloth."""
        if feature_id in self.targets:
            return self.targets[feature_id]
        for feature in self.features:
            if feature.id == feature_id:
                return self.uv_to_spread_xy(feature.uv)
        raise KeyError(f"no feature with id {feature_id}")
