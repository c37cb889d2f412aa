"""The scene generator: deterministic, valid scenes whose guarantees hold.

Geometry is checked over many seeds with the project's own tools (PinholeCamera for the
view, standing_pose_for_grasp and the measured reach for "beyond reach"); a few scenes are
built in PyBullet (slow) to check what only the simulation knows: the robot's start is
collision-free, folded markers face down and are not seen, and at the start (after the
displacements) the middle-band features are still beyond reach from both long sides.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from clothbt.adapters.sim._geometry2d import convex_polygon_distance, rectangle_corners
from clothbt.config import FOLD_MAX_BENDING_STIFFNESS, load_scene
from clothbt.control import TableTop
from clothbt.perception import PinholeCamera
from clothbt.scenegen import HARD, NORMAL, generate_scene, long_side_standing_pose
from clothbt.scenegen._reach import SHIPPED_ROBOTS, depth_reached, shipped_robot

SEEDS = range(40)
ROOT = Path(__file__).resolve().parents[2]


def _load(tmp_path, seed: int, difficulty: str):
    path = tmp_path / f"{difficulty}_{seed}.yaml"
    path.write_text(yaml.safe_dump(generate_scene(seed, difficulty)))
    return load_scene(path)


def test_the_same_seed_gives_the_same_scene_and_another_seed_another():
    for difficulty in ("normal", "hard"):
        assert generate_scene(3, difficulty) == generate_scene(3, difficulty)
        assert generate_scene(3, difficulty) != generate_scene(4, difficulty)
    assert generate_scene(3, "normal") != generate_scene(3, "hard")


def test_bad_arguments_name_the_choices():
    with pytest.raises(ValueError, match="normal, hard"):
        generate_scene(1, "easy")
    with pytest.raises(ValueError, match="integer >= 0"):
        generate_scene(-1)


def _within(value: float, bounds: tuple[float, float]) -> bool:
    return bounds[0] - 1e-3 <= value <= bounds[1] + 1e-3


def _table(scene) -> TableTop:
    return TableTop.from_config(scene.table)


def _check_common(scene, ranges) -> None:
    table = _table(scene)
    assert _within(scene.cloth.size[0], ranges.cloth_length)
    assert _within(scene.cloth.size[1], ranges.cloth_width)
    assert _within(scene.table.size[1], ranges.table_depth)
    assert _within(scene.table.height, ranges.table_height)
    assert ranges.features[0] <= len(scene.features) <= ranges.features[1]
    # the spread cloth lies on the table, and so do the targets
    corners = np.array([scene.uv_to_spread_xy(uv) for uv in ((0, 0), (1, 0), (1, 1), (0, 1))])
    assert table.contains_xy(corners, grow=-0.02).all()
    # the camera sees the whole table top
    block = scene.camera
    camera = PinholeCamera.from_fov(*block.resolution, block.fov_deg, block.position,
                                    block.look_at, block.up)  # fmt: skip
    top = np.column_stack([table.corners_in_world(), np.full(4, scene.table.height)])
    pixels, in_front = camera.project(top)
    assert in_front.all()
    assert (pixels > 0).all() and (pixels < [block.resolution[0], block.resolution[1]]).all()
    # each robot faces the table from a long side, its footprint 0.10 m from it
    for name in SHIPPED_ROBOTS:
        pose = scene.start_pose_for(name)
        footprint = rectangle_corners(pose.position, shipped_robot(name).base.footprint, pose.yaw)
        gap = convex_polygon_distance(footprint, table.corners_in_world())
        assert gap == pytest.approx(0.10, abs=1e-3) and gap >= scene.safe_distance
        local = table.points_in_table(np.asarray(pose.position))
        assert abs(local[1]) > table.half_size_xy[1]  # beside a long side, within its length
        assert abs(local[0]) < table.half_size_xy[0]
        heading = np.array([math.cos(pose.yaw), math.sin(pose.yaw)]) @ table.rotation_table_to_world
        np.testing.assert_allclose(heading, [0.0, -np.sign(local[1])], atol=1e-3)  # facing it


def test_normal_scenes_load_and_keep_their_ranges(tmp_path):
    kinds = set()
    for seed in SEEDS:
        scene = _load(tmp_path, seed, "normal")
        _check_common(scene, NORMAL)
        kinds |= {p.kind for p in scene.cloth.initial}
        assert 1 <= len(scene.cloth.initial) <= 2
    assert kinds == {"slide", "swing"}


def _beyond_reach_from_long_sides(scene, point_xyz, robot_name: str) -> bool:
    return long_side_standing_pose(scene, point_xyz, robot_name) is None


def test_the_long_side_pose_check_agrees_with_the_measured_depth():
    # a point just inside / beyond the band the arm covers from the near long side
    scene = load_scene(ROOT / "scenes" / "tablecloth.yaml")
    for name in SHIPPED_ROBOTS:
        depth = depth_reached(name, scene.table.height, scene.safe_distance)
        edge = -0.5 * scene.table.size[1]
        inside = (0.0, edge + depth - 0.01, scene.table.height + 0.01)  # as reach is measured
        beyond = (0.0, edge + depth + 0.01, scene.table.height + 0.01)
        pose = long_side_standing_pose(scene, inside, name)
        assert pose is not None and pose[1] < edge  # from the near side, facing +y
        assert abs(pose[2] - math.pi / 2) < 1e-6
        assert long_side_standing_pose(scene, beyond, name) is None


@pytest.mark.slow  # several seconds: reach checks on many generated scenes
def test_hard_scenes_fold_corners_and_keep_middle_features_beyond_reach(tmp_path):
    for seed in SEEDS:
        scene = _load(tmp_path, seed, "hard")
        _check_common(scene, HARD)
        folds = [p for p in scene.cloth.initial if p.kind == "fold"]
        assert 1 <= len(folds) <= 2
        assert scene.cloth.triangulation == "diamond"
        assert scene.cloth.physics.bending_stiffness <= FOLD_MAX_BENDING_STIFFNESS
        middle = [f for f in scene.features if abs(f.uv[1] - 0.5) < 0.1]
        assert len(middle) >= 2
        for feature in middle:
            target = (*scene.target_xy(feature.id), scene.table.height)
            for name in SHIPPED_ROBOTS:
                assert _beyond_reach_from_long_sides(scene, target, name), (seed, feature.id)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("seed", "difficulty", "robot"),
    [(0, "normal", "a1_gluon"), (1, "hard", "a1_gluon"), (2, "hard", "husky_xarm6")],
)
def test_generated_scenes_build_as_promised(tmp_path, seed, difficulty, robot):
    from clothbt.adapters.sim import SimWorld
    from clothbt.adapters.sim.camera import SimCameraFeatureSensor

    scene = _load(tmp_path, seed, difficulty)
    with SimWorld(shipped_robot(robot), scene, cache_dir=tmp_path / "cache") as world:
        assert world.robot_table_contacts() == []
        assert world.robot_table_clearance() >= scene.safe_distance
        sensor = SimCameraFeatureSensor.from_world(world)
        world.step(1)
        frame = sensor.features()
        visible = dict(zip(frame.ids.tolist(), frame.visible.tolist(), strict=True))
        truth = world.feature_positions()
        if difficulty == "hard":
            folded = [f for f in scene.features if _in_a_fold(scene, f.uv)]
            assert folded and not any(visible[f.id] for f in folded)
            middle = [i for i, f in enumerate(scene.features) if abs(f.uv[1] - 0.5) < 0.1]
            for index in middle:
                for name in SHIPPED_ROBOTS:
                    assert _beyond_reach_from_long_sides(scene, truth[index], name)
        unfolded = [f.id for f in scene.features if not _in_a_fold(scene, f.uv)]
        assert all(visible[i] for i in unfolded), visible


def _in_a_fold(scene, uv) -> bool:
    """The feature is the one near a folded corner."""
    for p in scene.cloth.initial:
        if p.kind == "fold":
            size = np.asarray(scene.cloth.size)
            if np.all(np.abs((np.asarray(uv) - np.asarray(p.grasp)) * size) < 0.12):
                return True
    return False
