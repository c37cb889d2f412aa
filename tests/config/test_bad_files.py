"""A table of broken files and the message each must produce: file, field path, fix."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml

from clothbt.config import ConfigError, load_robot, load_scene

ROOT = Path(__file__).resolve().parents[2]
GOOD_SCENE = yaml.safe_load((ROOT / "scenes" / "test_small.yaml").read_text())
GOOD_ROBOT = yaml.safe_load((ROOT / "robots" / "a1_gluon.yaml").read_text())
GOOD_ROBOT["arm"]["urdf"] = str(ROOT / "robots" / "urdf" / "gluon_6l3.urdf")


def _set(data: dict[str, Any], path: str, value: Any) -> dict[str, Any]:
    """Copy of data with data[a][b][0] = value for path 'a.b.0' (value None deletes)."""
    data = copy.deepcopy(data)
    keys = [int(k) if k.isdigit() else k for k in path.split(".")]
    node = data
    for key in keys[:-1]:
        node = node[key]
    if value is None:
        del node[keys[-1]]
    else:
        node[keys[-1]] = value
    return data


def _rename(data: dict[str, Any], path: str, new_key: str) -> dict[str, Any]:
    data = copy.deepcopy(data)
    *parents, old = path.split(".")
    node = data
    for key in parents:
        node = node[key]
    node[new_key] = node.pop(old)
    return data


SCENE_CASES = [
    (
        "unknown key",
        _rename(GOOD_SCENE, "cloth.size", "sise"),
        "cloth.sise: unknown key 'sise'; did you mean 'size'?",
    ),
    (
        "unknown top-level key",
        _rename(GOOD_SCENE, "tolerance", "tolerence"),
        "tolerence: unknown key 'tolerence'; did you mean 'tolerance'?",
    ),
    ("wrong type", _set(GOOD_SCENE, "cloth.mass", "heavy"), "cloth.mass: expected a valid number"),
    (
        "negative size",
        _set(GOOD_SCENE, "cloth.size.0", -0.1),
        "cloth.size[0]: must be in (0, 20] (got -0.1)",
    ),
    ("zero size", _set(GOOD_SCENE, "table.size.1", 0), "table.size[1]: must be in (0, 20] (got 0)"),
    (
        "too few grid vertices",
        _set(GOOD_SCENE, "cloth.resolution.0", 1),
        "cloth.resolution[0]: must be in [2, 200] (got 1)",
    ),
    (
        "uv outside [0, 1]",
        _set(GOOD_SCENE, "features.0.uv.1", 1.2),
        "features[0].uv[1]: must be in [0, 1] (got 1.2)",
    ),
    (
        "perturbation uv outside",
        _set(GOOD_SCENE, "cloth.initial", [{"grasp": [-0.1, 0.5], "move": [0.1, 0.0]}]),
        "cloth.initial[0].grasp[0]: must be in [0, 1] (got -0.1)",
    ),
    (
        "duplicate feature id",
        _set(GOOD_SCENE, "features.1.id", 1),
        "features[1].id: duplicate feature id 1",
    ),
    (
        "duplicate marker id",
        _set(GOOD_SCENE, "features.2.marker", 1),
        "features[2].marker: duplicate marker id 1",
    ),
    (
        "target for no feature",
        _set(GOOD_SCENE, "targets", {9: [0.0, 0.0]}),
        "targets: 9 is not a feature id",
    ),
    ("missing field", _set(GOOD_SCENE, "tolerance", None), "tolerance: missing required field"),
    (
        "missing texture file",
        _set(GOOD_SCENE, "cloth.texture", "no_such_texture.png"),
        "cloth.texture: file not found:",
    ),
    (
        "vector of the wrong length",
        _set(GOOD_SCENE, "table.position", [0.0]),
        "table.position[1]: missing required field",
    ),
]


@pytest.mark.parametrize(("case", "data", "expected"), SCENE_CASES, ids=[c[0] for c in SCENE_CASES])
def test_bad_scene_messages(tmp_path: Path, case: str, data: dict, expected: str):
    path = tmp_path / "bad_scene.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as info:
        load_scene(path)
    message = str(info.value)
    assert message.startswith(f"{path}: "), message
    assert expected in message, message
    assert len(message.splitlines()) <= 2


ROBOT_CASES = [
    (
        "unknown arm key",
        _rename(GOOD_ROBOT, "arm.joints", "joint"),
        "arm.joint: unknown key 'joint'; did you mean 'joints'?",
    ),
    (
        "home of the wrong length",
        _set(GOOD_ROBOT, "arm.home", [0.0] * 5),
        "arm: 'home' needs one value per joint (6), got 5",
    ),
    (
        "missing urdf",
        _set(GOOD_ROBOT, "base.urdf", "pybullet_data/no/robot.urdf"),
        "base.urdf: file not found:",
    ),
    (
        "relative urdf next to the file",
        _set(GOOD_ROBOT, "arm.urdf", "urdf/gluon_6l3.urdf"),
        "arm.urdf: file not found:",
    ),
    (
        "bad base type",
        _set(GOOD_ROBOT, "base.type", "flying"),
        "base.type: expected 'legged' or 'wheeled'",
    ),
    (
        "legged without postures",
        _set(GOOD_ROBOT, "base.standing_joints", {}),
        "base: a legged base needs 'standing_joints'",
    ),
    (
        "zero speed limit",
        _set(GOOD_ROBOT, "arm.max_joint_velocity.2", 0.0),
        "arm.max_joint_velocity[2]: must be in (0, 50] (got 0.0)",
    ),
    (
        "negative grasp region",
        _set(GOOD_ROBOT, "gripper.grasp_region.size.2", -0.03),
        "gripper.grasp_region.size[2]: must be in (0, 1] (got -0.03)",
    ),
]


@pytest.mark.parametrize(("case", "data", "expected"), ROBOT_CASES, ids=[c[0] for c in ROBOT_CASES])
def test_bad_robot_messages(tmp_path: Path, case: str, data: dict, expected: str):
    path = tmp_path / "bad_robot.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as info:
        load_robot(path)
    message = str(info.value)
    assert message.startswith(f"{path}: "), message
    assert expected in message, message


def test_unknown_key_without_a_close_match_lists_the_valid_keys(tmp_path: Path):
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(_rename(GOOD_SCENE, "camera.rate_hz", "zzz")))
    with pytest.raises(ConfigError) as info:
        load_scene(path)
    message = str(info.value)
    assert "camera.zzz: unknown key 'zzz' (valid keys: position, look_at" in message


def test_several_problems_fit_in_two_lines(tmp_path: Path):
    data = _set(_set(_set(GOOD_SCENE, "cloth.mass", -1), "tolerance", 0), "seed", -3)
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as info:
        load_scene(path)
    error = info.value
    assert len(error.problems) == 3
    lines = str(error).splitlines()
    assert len(lines) == 2
    assert "cloth.mass: must be in (0, 100] (got -1)" in lines[0]
    assert "tolerance: must be in (0, 10] (got 0)" in lines[1]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("table: [1, 2\n", "invalid YAML"),
        ("- just\n- a list\n", "expected a mapping of keys, got a list"),
        ("", "expected a mapping of keys, got empty"),
        ("a: !!python/object:os.system ls\n", "YAML tags (!!python/object:os.system) are not"),
    ],
)
def test_unreadable_files(tmp_path: Path, text: str, expected: str):
    path = tmp_path / "scene.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_scene(path)
    message = str(info.value)
    assert message.startswith(f"{path}: ") and expected in message


def test_missing_file_names_it(tmp_path: Path):
    path = tmp_path / "nowhere.yaml"
    with pytest.raises(ConfigError) as info:
        load_robot(path)
    message = str(info.value)
    assert message.startswith(f"{path}: file not found")
