"""The simulated cloth sensor against the mesh: on shipped and generated scenes (slides,
swings and folds applied), the outline lies within 2 cm of the cloth's true footprint;
it perceives at its own rate, lazily, and honours the ClothSensor contract."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from clothbt.adapters.sim import SimWorld, cloth_footprint
from clothbt.adapters.sim.camera import SimCameraFeatureSensor
from clothbt.adapters.sim.camera_cloth import SimCameraClothSensor
from clothbt.config import load_robot, load_scene
from clothbt.perception import outline_errors
from clothbt.scenegen import generate_scene
from clothbt.testing import ClothSensorContract

ROOT = Path(__file__).resolve().parents[2]


def _scene(tmp_path, which: str):
    if which.endswith(".yaml"):
        return load_scene(ROOT / "scenes" / which)
    difficulty, seed = which.split("_")
    path = tmp_path / f"{which}.yaml"
    path.write_text(yaml.safe_dump(generate_scene(int(seed), difficulty)))
    return load_scene(path)


@pytest.mark.slow
@pytest.mark.parametrize(
    "which", ["folded_corner.yaml", "normal_3", "normal_12", "hard_1", "hard_20"]
)
def test_the_outline_is_within_two_centimetres_of_the_cloth(tmp_path, which):
    scene = _scene(tmp_path, which)
    robot = load_robot(ROOT / "robots" / "a1_gluon.yaml")
    with SimWorld(robot, scene, cache_dir=tmp_path / "cache") as world:
        SimCameraFeatureSensor.from_world(world)  # the markers printed on the cloth
        sensor = SimCameraClothSensor.from_world(world)
        world.step(1)
        observation = sensor.cloth()
        truth, area = cloth_footprint(world.cloth_vertices(), world.cloth_grid, scene.table)
        to_truth, to_perceived = outline_errors(observation.outline_xy, truth)
        assert max(to_truth.max(), to_perceived.max()) < 0.02
        assert observation.area_m2 == pytest.approx(area, rel=0.03)
        spread = scene.cloth.size[0] * scene.cloth.size[1]
        if any(p.kind == "fold" for p in scene.cloth.initial):
            assert observation.area_m2 < 0.97 * spread  # the folded part is missing
        # its own rate, lazily: the same observation until a period has passed
        assert sensor.cloth() is observation
        world.step(round(0.5 / world.dt))
        later = sensor.cloth()
        assert later is not observation and later.timestamp == pytest.approx(world.clock.now())
        report = ClothSensorContract(
            lambda: sensor, table_corners_xy=_corners(scene), expected_area_m2=area
        ).run(["outline_is_counter_clockwise_and_encloses_the_area",
               "contains_and_sample_agree_with_the_outline", "outline_lies_on_the_table",
               "area_is_the_cloth_s"])  # fmt: skip
        assert report.passed, str(report)
        sensor.close()


def _corners(scene) -> np.ndarray:
    table = scene.table
    hx, hy = table.size[0] / 2, table.size[1] / 2
    c, s = np.cos(table.yaw), np.sin(table.yaw)
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    return local @ np.array([[c, -s], [s, c]]).T + np.asarray(table.position)
