"""`--random N`: scenes from clothbt.scenegen (INTERFACES.md section 4), planned without
running them; and the clear error while the generator is not installed."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from clothbt.cli import app
from clothbt.sweep._random_scenes import plan_random_scenes

from .conftest import ROOT, TREE


def test_without_the_generator_random_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "clothbt.scenegen", None)  # import fails
    tree = tmp_path / "t.xml"
    tree.write_text(TREE.replace('<CrashIfScene word="crash"/>', ""))
    result = CliRunner().invoke(
        app, ["sweep", str(tree), "--random", "3", "--out", str(tmp_path / "o")]
    )
    assert result.exit_code == 2
    assert "--random needs the scene generator" in result.output and "--scenes" in result.output


def test_generated_scenes_are_written_validated_and_the_same_again(tmp_path):
    pytest.importorskip("clothbt.scenegen")
    tree = tmp_path / "t.xml"
    tree.write_text(TREE)
    robot = ROOT / "robots" / "a1_gluon.yaml"
    runs, bad = plan_random_scenes(
        3, "normal", [robot], out_dir=tmp_path, tree_file=tree, features="camera", sweep_seed=5
    )
    assert not bad, bad
    assert [r.run_id for r in runs] == [f"normal-s{s}__a1_gluon" for s in (5, 6, 7)]
    assert [r.scene_seed for r in runs] == [5, 6, 7]
    for spec in runs:
        assert yaml.safe_load(spec.scene_text) == yaml.safe_load(Path(spec.scene_file).read_text())
        assert spec.params["displacement"] and spec.params["cloth_area_m2"] > 0
    again, _ = plan_random_scenes(
        3, "normal", [robot], out_dir=tmp_path, tree_file=tree, features="camera", sweep_seed=5
    )
    assert again == runs
