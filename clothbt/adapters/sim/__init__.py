"""PyBullet implementation of the adapters: one `SimWorld` per run. Example:

world = SimWorld(load_robot("robots/a1_gluon.yaml"), load_scene("scenes/condition1.yaml"))
world.base.stand_up(); world.arm.home(); world.clock.sleep(2.0)
sensor = GroundTruthFeatureSensor(world, noise_std=0.002)
world.ground_truth().stacked_error
"""

from __future__ import annotations

from ._arm import SimArm
from ._base import SimMobileBase
from ._clock import SimClock
from ._cloth_footprint import cloth_footprint
from ._cloth_mesh import ClothGrid, default_cache_dir
from ._errors import SimulationError
from ._feature_sensor import GroundTruthFeatureSensor
from ._gripper import SimGripper
from ._ground_truth import GroundTruth
from ._table_height import NoisyTableHeight
from ._validate import check_robot_urdfs
from ._world import SimWorld

__all__ = [
    "ClothGrid",
    "GroundTruth",
    "GroundTruthFeatureSensor",
    "NoisyTableHeight",
    "SimArm",
    "SimClock",
    "SimGripper",
    "SimMobileBase",
    "SimWorld",
    "SimulationError",
    "check_robot_urdfs",
    "cloth_footprint",
    "default_cache_dir",
]
