"""The camera sensor on the project's simulated world (robot, table, deformed cloth)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from clothbt.adapters.sim import SimWorld
from clothbt.adapters.sim.camera import (
    SimCameraFeatureSensor,
    build_scene_camera_sensor,
    build_scene_renderer,
)
from clothbt.adapters.sim.camera_truth import interpolate, surface_points
from clothbt.config import load_robot, load_scene

pytestmark = pytest.mark.slow  # a deformed world, rendered and detected

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def deformed_world(tmp_path_factory):
    """Condition 1 after its scripted displacement (about 9 s to prepare)."""
    world = SimWorld(
        load_robot(ROOT / "robots/a1_gluon.yaml"),
        load_scene(ROOT / "scenes/condition1.yaml"),
        cache_dir=tmp_path_factory.mktemp("meshes"),
    )
    yield world
    world.close()


def _truth(world, sensor):
    uvs = [sensor.texture.marker_centres_uv[f.marker] for f in world.scene_config.features]
    indices, weights = surface_points(world.cloth_grid.uv, world.cloth_grid.triangles, uvs)
    return interpolate(world.cloth_vertices(), indices, weights)


def test_condition_one_features_within_five_millimetres(deformed_world):
    world = deformed_world
    sensor = SimCameraFeatureSensor.from_world(world)
    world.step(1)  # the renderer picks the texture and mesh up at a step
    frame = sensor.features()
    assert frame.ids.tolist() == world.feature_ids.tolist()
    assert frame.visible.all()
    # depth is ignored (the paper): estimates lie on the plane, compare in xy
    errors = np.linalg.norm(frame.xyz[:, :2] - _truth(world, sensor)[:, :2], axis=1)
    assert errors.mean() < 2.5e-3 and errors.max() < 5.0e-3, errors
    # the cloth is really deformed: features 2 and 3 were moved off their targets
    offsets = np.linalg.norm(frame.xyz[:, :2] - world.feature_targets_xy(), axis=1)
    assert offsets.max() > 0.1
    full = SimCameraFeatureSensor.from_world(world, full_frame=True)
    np.testing.assert_allclose(full.features().xyz, frame.xyz, atol=1e-9)


def test_runner_entry_points_build_the_same_camera(deformed_world):
    world = deformed_world
    sensor = build_scene_camera_sensor(world, world.scene_config, seed=3)
    full = SimCameraFeatureSensor.from_world(world, full_frame=True)
    np.testing.assert_allclose(sensor.features().xyz, full.features().xyz, atol=1e-9)
    image = build_scene_renderer(world, world.scene_config).render()
    np.testing.assert_array_equal(image, full.last_image)  # the whole frame, for videos
