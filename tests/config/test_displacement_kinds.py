"""A displacement's `kind` is checked against its parameters; folds need a soft cloth."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from clothbt.config import ConfigError, load_scene

ROOT = Path(__file__).resolve().parents[2]


def _scene_with(tmp_path, initial: list[dict], physics: dict | None = None):
    data = yaml.safe_load((ROOT / "scenes" / "test_small.yaml").read_text())
    data["cloth"]["initial"] = initial
    if physics is not None:
        data["cloth"]["physics"] = physics
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _error(path) -> str:
    with pytest.raises(ConfigError) as caught:
        load_scene(path)
    return str(caught.value)


def test_each_kind_loads_with_fitting_parameters(tmp_path):
    path = _scene_with(tmp_path, [
        {"kind": "slide", "grasp": [0, 0.5], "move": [0.1, 0.1]},
        {"kind": "swing", "grasp": [0, 0.5], "move": [0.1, 0.1], "turn": 0.5},
        {"kind": "fold", "grasp": [1, 0], "move": [-0.2, 0.2], "lift": 0.1},
    ], {"bending_stiffness": 0.1})  # fmt: skip
    assert [p.kind for p in load_scene(path).cloth.initial] == ["slide", "swing", "fold"]


def test_a_lifted_slide_names_the_fix(tmp_path):
    message = _error(_scene_with(tmp_path, [
        {"kind": "slide", "grasp": [0, 0.5], "move": [0.1, 0.1], "lift": 0.05}]))  # fmt: skip
    assert "cloth.initial[0]" in message and "set lift and turn to 0" in message


def test_a_swing_without_turn_and_a_dragged_fold_are_errors(tmp_path):
    assert "needs a turn" in _error(_scene_with(tmp_path, [
        {"kind": "swing", "grasp": [0, 0.5], "move": [0.1, 0.1]}]))  # fmt: skip
    message = _error(_scene_with(tmp_path, [
        {"kind": "fold", "grasp": [1, 0], "move": [-0.3, 0.3], "lift": 0.05}],
        {"bending_stiffness": 0.1}))  # fmt: skip
    assert "at least a quarter of the move" in message


def test_a_fold_on_a_stiff_cloth_says_it_would_spring_open(tmp_path):
    message = _error(_scene_with(tmp_path, [
        {"kind": "fold", "grasp": [1, 0], "move": [-0.2, 0.2], "lift": 0.1}]))  # fmt: skip
    assert "scene.yaml" in message and "cloth" in message
    assert "springs back open" in message and "bending_stiffness" in message


def test_an_unknown_kind_or_triangulation_lists_the_choices(tmp_path):
    message = _error(_scene_with(tmp_path, [{"kind": "crumple", "grasp": [0, 0], "move": [0, 0]}]))
    assert "cloth.initial[0].kind" in message and "'slide'" in message
    data = yaml.safe_load((ROOT / "scenes" / "test_small.yaml").read_text())
    data["cloth"]["triangulation"] = "hexagonal"
    path = tmp_path / "t.yaml"
    path.write_text(yaml.safe_dump(data))
    assert "'diamond'" in _error(path)
