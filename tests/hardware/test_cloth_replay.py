"""The hardware cloth sensor on recorded frames (tests/hardware/cloth_replay, made by
record_cloth_frames.py from the simulation): the camera file replays the folder through
OpenCVCameraFeatureSensor and OpenCVCameraClothSensor segments its frames. Each outline
lies within 2 cm of the mesh's footprint recorded with the frame."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from clothbt.adapters import ClothSensor
from clothbt.adapters.hardware import (
    OpenCVCameraClothSensor,
    OpenCVCameraFeatureSensor,
    load_camera_config,
)
from clothbt.config import load_scene
from clothbt.perception import missing_from, outline_errors

REPLAYS = Path(__file__).resolve().parent / "cloth_replay"
NAMES = sorted(p.name for p in REPLAYS.iterdir() if (p / "camera.yaml").is_file())


def _sensors(name: str):
    folder = REPLAYS / name
    scene = load_scene(folder / "scene.yaml")
    camera = OpenCVCameraFeatureSensor.from_files(folder / "camera.yaml", scene)
    return scene, camera, OpenCVCameraClothSensor(camera, scene)


def test_the_recordings_are_there():
    assert set(NAMES) >= {"folded_corner", "tablecloth", "generated_hard_5"}


@pytest.mark.parametrize("name", NAMES)
def test_replayed_outlines_are_within_two_centimetres_of_the_mesh(name):
    _, camera, cloth = _sensors(name)
    assert isinstance(cloth, ClothSensor)
    truth = json.loads((REPLAYS / name / "truth.json").read_text())
    period = 1.0 / load_camera_config(REPLAYS / name / "camera.yaml").rate_hz
    for index, expected in enumerate(truth):
        if index:
            camera.features()  # the tree reads the features: the replay moves on a frame
        observation = cloth.cloth()
        assert observation.timestamp == pytest.approx(index * period)
        to_truth, to_perceived = outline_errors(observation.outline_xy, expected["outline_xy"])
        assert max(to_truth.max(), to_perceived.max()) < 0.02, name
        assert np.mean(to_truth) < 0.006
        assert observation.area_m2 == pytest.approx(expected["area_m2"], rel=0.03)
        assert cloth.cloth() is observation  # the same frame is segmented once
    camera.close()


def test_the_folded_corner_is_missing_from_the_replayed_cloth():
    scene, camera, cloth = _sensors("folded_corner")
    observation = cloth.cloth()
    spread = np.array([scene.uv_to_spread_xy(uv) for uv in ((0, 0), (1, 0), (1, 1), (0, 1))])
    flap = 0.5 * 0.25 * 0.25  # m^2, the corner folded over 0.25 m along both edges
    assert observation.area_m2 == pytest.approx(scene.cloth.size[0] * scene.cloth.size[1] - flap,
                                                rel=0.02)  # fmt: skip
    missing = missing_from(spread, observation.contains, spacing_m=0.02)
    assert len(missing) * 0.02**2 == pytest.approx(flap, rel=0.35)
    corner = np.array(scene.uv_to_spread_xy((1.0, 0.0)))
    assert np.all(np.linalg.norm(missing - corner, axis=1) < 0.36)  # all of it at the corner
    camera.close()
