"""Folded corners: they stay folded, and their face-down markers are not seen.

A corner folded along a line of the "diamond" mesh's triangle edges folds without
stretching a spring; with a soft cloth (bending stiffness 0.1) the flap then lies flat and
stays (tests/sim measures it over 30 s of simulated time). The camera draws the cloth's
back side plain, so the folded marker is neither detected nor mistaken for another id.
"""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.adapters.sim import SimWorld
from clothbt.adapters.sim.camera import SimCameraFeatureSensor
from clothbt.config import SceneConfig

CELLS = 4  # the fold spans 4 cells along each edge of the corner
NX, NY = 17, 9  # 6.25 x 6.25 cm cells on a 1.0 x 0.5 m cloth
SIZE = (1.0, 0.5)


def _fold_move(corner_uv: tuple[int, int]) -> tuple[float, float]:
    """World move (the cloth lies at yaw 0) taking the corner to its mirror image across
    the line joining the vertices CELLS cells from it along both edges."""
    cell = np.array(SIZE) / (np.array([NX, NY]) - 1)
    inward = np.array([1.0 if corner_uv[0] == 0 else -1.0, 1.0 if corner_uv[1] == 0 else -1.0])
    return tuple(float(v) for v in inward * CELLS * cell)  # the mirror of a 45-degree fold


def folded_scene(corner_uv=(1, 0), triangulation="diamond") -> SceneConfig:
    return SceneConfig.model_validate({
        "table": {"size": [1.4, 0.8], "height": 0.3, "friction": 0.8},
        "cloth": {
            "size": list(SIZE), "resolution": [NX, NY], "triangulation": triangulation,
            "mass": 0.4, "friction": 0.8, "settle_time": 1.0,
            "physics": {"bending_stiffness": 0.1},
            "initial": [{"kind": "fold", "grasp": list(corner_uv), "move": _fold_move(corner_uv),
                         "lift": 0.15, "radius": 0.03, "duration": 2.0}],
        },
        "features": [
            {"id": 1, "uv": [0.95, 0.1], "marker": 7},   # in the flap of corner (1, 0)
            {"id": 2, "uv": [0.05, 0.9], "marker": 12},
            {"id": 3, "uv": [0.05, 0.1], "marker": 30},
            {"id": 4, "uv": [0.5, 0.5], "marker": 44},
        ],
        "tolerance": 0.03,
        "camera": {"position": [0.0, 0.0, 1.3], "look_at": [0.0, 0.0, 0.3], "fov_deg": 60,
                   "resolution": [640, 480], "rate_hz": 30},
        "robot_start": {"position": [0.0, -0.75], "yaw": 1.5708},
        "safe_distance": 0.05, "max_time": 60,
    })  # fmt: skip


@pytest.fixture(scope="module")
def folded_world(a1_robot, tmp_path_factory):
    world = SimWorld(a1_robot, folded_scene(), cache_dir=tmp_path_factory.mktemp("cache"))
    yield world
    world.close()


def _corner(world: SimWorld) -> np.ndarray:
    return world.cloth_vertices()[world.cloth_grid.nearest_vertex((1.0, 0.0))]


def test_the_corner_is_laid_over_face_down(folded_world):
    world = folded_world
    start = world.scene_config.uv_to_spread_xy((1.0, 0.0))
    goal = np.array(start) + _fold_move((1, 0))
    assert np.linalg.norm(_corner(world)[:2] - goal) < 0.02
    # the marker's triangles face down: the flap is turned over
    grid, vertices = world.cloth_grid, world.cloth_vertices()
    marker = grid.nearest_vertex((0.95, 0.1))
    around = [t for t in grid.triangles if marker in t]
    normals = [np.cross(vertices[b] - vertices[a], vertices[c] - vertices[a]) for a, b, c in around]
    assert all(n[2] < 0.0 for n in normals)
    assert vertices[:, 2].max() - world.scene_config.table.height < 0.02  # a flat fold


def test_a_face_down_marker_is_neither_seen_nor_mistaken(folded_world):
    world = folded_world
    for full_frame in (True, False):
        sensor = SimCameraFeatureSensor.from_world(world, full_frame=full_frame)
        world.step(1)  # the renderer takes the texture up at a step
        frame = sensor.features()
        assert dict(zip(frame.ids.tolist(), frame.visible.tolist(), strict=True)) == {
            1: False, 2: True, 3: True, 4: True}  # fmt: skip
        image = sensor.renderer.render()
        seen = {d.marker_id for d in sensor.estimator.detector.detect(image)}
        assert seen == {12, 30, 44}  # nothing mirrored read as another id

    # the flap shows the plain cloth, not the table under where it was
    def colour_at(uv):
        point = world.cloth_vertices()[world.cloth_grid.nearest_vertex(uv)]
        col, row = np.round(sensor.renderer.image_camera.project(point[None])[0][0]).astype(int)
        return image[row, col].astype(int)

    assert np.abs(colour_at((0.97, 0.05)) - colour_at((0.5, 0.3))).max() <= 8


@pytest.mark.slow
def test_the_fold_holds_for_the_length_of_a_run(folded_world):
    world = folded_world
    laid = _corner(world).copy()
    for _ in range(6):
        world.step(round(5.0 / world.dt))  # 30 s of simulated time in all
        assert np.linalg.norm(_corner(world)[:2] - laid[:2]) < 0.015
    assert world.cloth_vertices()[:, 2].max() - world.scene_config.table.height < 0.02


@pytest.mark.slow
@pytest.mark.parametrize("corner", [(0, 0), (0, 1)])
def test_every_corner_folds_flat_on_the_diamond_mesh(make_world, a1_robot, corner):
    world = make_world(a1_robot, folded_scene(corner))
    start = world.scene_config.uv_to_spread_xy(corner)
    laid = world.cloth_vertices()[world.cloth_grid.nearest_vertex(corner)]
    assert np.linalg.norm(laid[:2] - (np.array(start) + _fold_move(corner))) < 0.02
    world.step(round(5.0 / world.dt))
    assert world.cloth_vertices()[:, 2].max() - world.scene_config.table.height < 0.02
