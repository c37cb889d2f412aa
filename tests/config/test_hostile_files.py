"""Hostile robot and scene files, written by the tests: each is one clear error at once
(file, line or field, the limit), never a traceback, a hang or a flood of text."""

from __future__ import annotations

import copy
import math
import os
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from clothbt.config import ConfigError, load_robot, load_scene, robot_json_schema, scene_json_schema
from clothbt.config._yaml import MAX_FILE_BYTES

ROOT = Path(__file__).resolve().parents[2]
GOOD_SCENE_TEXT = (ROOT / "scenes" / "test_small.yaml").read_text()
GOOD_SCENE = yaml.safe_load(GOOD_SCENE_TEXT)
GOOD_ROBOT = yaml.safe_load((ROOT / "robots" / "a1_gluon.yaml").read_text())
GOOD_ROBOT["arm"]["urdf"] = str(ROOT / "robots" / "urdf" / "gluon_6l3.urdf")


def scene_error(tmp_path: Path, text: str) -> str:
    path = tmp_path / "hostile.yaml"
    path.write_text(text)
    started = time.monotonic()
    with pytest.raises(ConfigError) as info:
        load_scene(path)
    assert time.monotonic() - started < 5.0
    message = str(info.value)
    assert message.startswith(f"{path}: ") and len(message) < 1000, message[:2000]
    return message


def alias_bomb(levels: int = 9, width: int = 9) -> str:
    lines = [f"a0: &a0 [{', '.join(['lol'] * width)}]"]
    for i in range(1, levels):
        lines.append(f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * width)}]")
    return GOOD_SCENE_TEXT + "\nbomb:\n" + "\n".join("  " + line for line in lines) + "\n"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (GOOD_SCENE_TEXT.replace("mass: 0.3", "mass: !!float 0.3"),
         "YAML tags (!!float) are not accepted: write the plain value"),
        ("when: !!timestamp 2024-01-01\n" + GOOD_SCENE_TEXT, "YAML tags (!!timestamp)"),
        ("x: !!python/object/apply:os.system [ls]\n", "YAML tags (!!python/object/apply"),
        ("seed: " + "7" * 4301 + "\n", "a number written with 4301 characters (at most 64)"),
        ("a: " + "[" * 1000 + "]" * 1000 + "\n", "nested more than 32 levels deep"),
        ("a: " + "{b: " * 1000 + "1" + "}" * 1000 + "\n", "nested more than 32 levels deep"),
        (alias_bomb(), "expands to more than 100000 values"),
        ("a: &x [1, *x]\n", "the alias *x refers to a value that contains it"),
        ("".join(f"k{i}: &k{i} 1\n" for i in range(101))
         + "".join(f"r{i}: *k{i}\n" for i in range(101)), "more than 100 aliases"),
        ("description: " + "x" * 20_000 + "\n", "a value of 20000 characters (at most 10000)"),
    ],
    ids=["float tag", "timestamp tag", "python tag", "4301-digit integer", "deep lists",
         "deep mappings", "alias bomb", "recursive alias", "too many aliases", "long value"],
)  # fmt: skip
def test_hostile_yaml(tmp_path, text, expected):
    message = scene_error(tmp_path, text)
    assert expected in message
    assert "line " in message  # where in the file


def test_a_date_is_text_not_a_timestamp(tmp_path):
    message = scene_error(tmp_path, GOOD_SCENE_TEXT.replace("seed: 0", "seed: 2024-01-01"))
    assert "seed: expected a valid integer" in message and "'2024-01-01'" in message


def test_a_large_file_is_refused_unread(tmp_path):
    message = scene_error(tmp_path, "#" * (MAX_FILE_BYTES + 1))
    assert f"robot and scene files are limited to {MAX_FILE_BYTES}" in message


@pytest.mark.parametrize("special", ["/dev/zero", "/dev/urandom", "fifo", "folder", "loop"])
def test_files_that_are_not_regular_files(tmp_path, special):
    if special == "fifo":
        path = tmp_path / "scene.yaml"
        os.mkfifo(path)  # reading it would block forever
    elif special == "folder":
        path = tmp_path / "scene.yaml"
        path.mkdir()
    elif special == "loop":
        path = tmp_path / "scene.yaml"
        path.symlink_to(tmp_path / "other.yaml")
        (tmp_path / "other.yaml").symlink_to(path)
    else:
        path = Path(special)
    started = time.monotonic()
    with pytest.raises(ConfigError) as info:
        load_scene(path)
    assert time.monotonic() - started < 2.0
    message = str(info.value)
    expected = {"folder": "a folder", "loop": "cannot read the file"}.get(
        special, "not a regular file"
    )
    assert expected in message and len(message) < 300


def _numeric_leaves(data: Any, path: tuple = ()) -> list[tuple]:
    if isinstance(data, bool):
        return []
    if isinstance(data, (int, float)):
        return [path]
    if isinstance(data, dict):
        return [p for k, v in data.items() for p in _numeric_leaves(v, (*path, k))]
    if isinstance(data, list):
        return [p for i, v in enumerate(data) for p in _numeric_leaves(v, (*path, i))]
    return []


def _with(data: dict, path: tuple, value: Any) -> dict:
    data = copy.deepcopy(data)
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return data


def _field(path: tuple) -> str:
    return "".join(f"[{p}]" if isinstance(p, int) else (f".{p}" if i else p)
                   for i, p in enumerate(path))  # fmt: skip


SCENE_NUMBERS = _numeric_leaves(GOOD_SCENE)
ROBOT_NUMBERS = _numeric_leaves(GOOD_ROBOT)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
def test_nan_and_inf_are_refused_in_every_number_of_a_scene(tmp_path, value):
    assert len(SCENE_NUMBERS) > 40
    for path in SCENE_NUMBERS:
        file = tmp_path / "scene.yaml"
        file.write_text(yaml.safe_dump(_with(GOOD_SCENE, path, value)))
        with pytest.raises(ConfigError) as info:
            load_scene(file)
        assert _field(path) in str(info.value), (path, str(info.value))


@pytest.mark.parametrize("value", [math.nan, math.inf], ids=["nan", "inf"])
def test_nan_and_inf_are_refused_in_every_number_of_a_robot(tmp_path, value):
    assert len(ROBOT_NUMBERS) > 40
    for path in ROBOT_NUMBERS:
        file = tmp_path / "robot.yaml"
        file.write_text(yaml.safe_dump(_with(GOOD_ROBOT, path, value)))
        with pytest.raises(ConfigError) as info:
            load_robot(file)
        assert _field(path) in str(info.value), (path, str(info.value))


def _numbers_in_schema(schema: dict, node: Any = None, where: str = "") -> list[tuple]:
    definitions = schema.get("$defs", {})
    node = schema if node is None else node
    while "$ref" in node:
        node = definitions[node["$ref"].rsplit("/", 1)[-1]]
    found = []
    for option in node.get("anyOf", []):
        found += _numbers_in_schema(schema, option, where)
    if node.get("type") in ("number", "integer"):
        found.append((where, node))
    for name, child in node.get("properties", {}).items():
        found += _numbers_in_schema(schema, child, f"{where}.{name}")
    for index, child in enumerate(node.get("prefixItems", [])):
        found += _numbers_in_schema(schema, child, f"{where}[{index}]")
    for key in ("items", "additionalProperties"):
        if isinstance(node.get(key), dict):
            found += _numbers_in_schema(schema, node[key], f"{where}[]")
    return found


@pytest.mark.parametrize(
    "schema", [robot_json_schema(), scene_json_schema()], ids=["robot", "scene"]
)
def test_the_schema_gives_every_number_a_finite_range(schema):
    numbers = _numbers_in_schema(schema)
    assert len(numbers) > 35
    for where, node in numbers:
        low = node.get("minimum", node.get("exclusiveMinimum"))
        high = node.get("maximum", node.get("exclusiveMaximum"))
        assert low is not None and high is not None, where
        assert math.isfinite(low) and math.isfinite(high) and low < high, where


@pytest.mark.parametrize(
    ("field", "value", "expected"),
    [
        ("camera.rate_hz", 1e-9, "camera.rate_hz: must be in [0.1, 1000] (got 1e-09)"),
        ("cloth.settle_time", 1e9, "cloth.settle_time: must be in [0, 60] (got 1000000000.0)"),
        ("cloth.resolution", [10000, 10000], "cloth.resolution[0]: must be in [2, 200]"),
        ("cloth.resolution", [200, 200], "200 x 200 = 40000 vertices; at most 10000"),
        ("max_time", 1e12, "max_time: must be in (0, 100000]"),
        (
            "cloth.initial",
            [{"grasp": [0, 0], "move": [0, 0], "duration": 1e9}],
            "cloth.initial[0].duration: must be in (0, 600]",
        ),
        ("seed", -1, "seed: must be in [0, 4294967295] (got -1)"),
        ("features.0.marker", 50, "features[0].marker: must be in [0, 50) (got 50)"),
        ("camera.resolution", [100000, 100000], "camera.resolution[0]: must be in [1, 4096]"),
        ("table.yaw", 1e6, "table.yaw: must be in [-10, 10]"),
    ],
)
def test_values_that_would_hang_or_exhaust_a_run(tmp_path, field, value, expected):
    keys = tuple(int(k) if k.isdigit() else k for k in field.split("."))
    message = scene_error(tmp_path, yaml.safe_dump(_with(GOOD_SCENE, keys, value)))
    assert expected in message


@pytest.mark.parametrize("section", ["texture", "urdf"])
def test_a_300_character_file_name(tmp_path, section):
    name = "t" * 300 + (".png" if section == "texture" else ".urdf")
    if section == "texture":
        data = _with(GOOD_SCENE, ("cloth", "texture"), name)
        file = tmp_path / "scene.yaml"
        file.write_text(yaml.safe_dump(data))
        loader, field = load_scene, "cloth.texture"
    else:
        data = _with(GOOD_ROBOT, ("arm", "urdf"), str(tmp_path / name))
        file = tmp_path / "robot.yaml"
        file.write_text(yaml.safe_dump(data))
        loader, field = load_robot, "arm.urdf"
    with pytest.raises(ConfigError) as info:
        loader(file)
    message = str(info.value)
    assert f"{field}: a file or folder name of 30" in message and "(at most 255)" in message
    assert len(message) < 500


def test_an_error_about_a_huge_value_shows_a_short_excerpt(tmp_path):
    text = GOOD_SCENE_TEXT.replace("mass: 0.3", "mass: '" + "9" * 5000 + "'")
    message = scene_error(tmp_path, text)
    assert "cloth.mass" in message and "(5002 characters)" in message


def test_the_cli_prints_one_short_line_for_an_alias_bomb(tmp_path):
    from typer.testing import CliRunner

    from clothbt.cli import app

    scene = tmp_path / "bomb.yaml"
    scene.write_text(alias_bomb())
    started = time.monotonic()
    result = CliRunner().invoke(app, ["run", str(ROOT / "trees/hello.xml"), "--scene", str(scene)])
    assert time.monotonic() - started < 10
    assert result.exit_code == 2 and "Traceback" not in result.output
    (line,) = [line for line in result.output.splitlines() if line.startswith("error:")]
    assert "expands to more than 100000 values" in line and len(line) < 300
