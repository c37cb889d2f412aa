"""What scenes/tablecloth.yaml and scenes/folded_corner.yaml promise, checked in PyBullet:
the tablecloth's middle features are beyond reach from both long sides once the scene is
prepared; the folded corner's marker faces down and is not seen."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from clothbt.adapters.sim import SimWorld
from clothbt.adapters.sim.camera import SimCameraFeatureSensor
from clothbt.config import load_scene
from clothbt.scenegen import SHIPPED_ROBOTS, long_side_standing_pose

ROOT = Path(__file__).resolve().parents[2]


def _visible(world: SimWorld) -> dict[int, bool]:
    sensor = SimCameraFeatureSensor.from_world(world)
    world.step(1)  # the renderer takes the texture up at a step
    frame = sensor.features()
    return dict(zip(frame.ids.tolist(), frame.visible.tolist(), strict=True))


@pytest.mark.slow
def test_the_tablecloth_keeps_two_features_beyond_reach_from_both_long_sides(a1_robot, tmp_path):
    scene = load_scene(ROOT / "scenes" / "tablecloth.yaml")
    assert scene.cloth.size[0] >= 2.0 and scene.cloth.size[1] >= 0.7
    assert scene.table.size[1] >= 1.1
    with SimWorld(a1_robot, scene, cache_dir=tmp_path) as world:
        assert world.robot_table_contacts() == []
        start = world.feature_positions()
        beyond = [
            int(feature_id) for feature_id, xyz in zip(world.feature_ids, start, strict=True)
            if all(long_side_standing_pose(scene, xyz, name) is None for name in SHIPPED_ROBOTS)
        ]  # fmt: skip
        # the middle line's two, and the corners the ends' displacements moved inwards
        assert beyond == [1, 3, 5, 6]
        # the ends really were displaced, and every marker is in view
        assert np.linalg.norm(start[:, :2] - world.feature_targets_xy(), axis=1).max() > 0.08
        assert all(_visible(world).values())


@pytest.mark.slow
def test_the_folded_corner_hides_its_marker_face_down(a1_robot, tmp_path):
    scene = load_scene(ROOT / "scenes" / "folded_corner.yaml")
    with SimWorld(a1_robot, scene, cache_dir=tmp_path) as world:
        grid, vertices = world.cloth_grid, world.cloth_vertices()
        marker = grid.nearest_vertex((0.95, 0.1))
        around = [t for t in grid.triangles if marker in t]
        assert all(
            np.cross(vertices[b] - vertices[a], vertices[c] - vertices[a])[2] < 0
            for a, b, c in around
        )
        assert _visible(world) == {1: True, 2: True, 3: True, 4: False}
        corner = vertices[grid.nearest_vertex((1.0, 0.0))]
        assert np.linalg.norm(corner[:2] - np.array([0.35, -0.05])) < 0.02  # (0.6, -0.3) moved
