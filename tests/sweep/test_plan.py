"""Run ids, seeds, globs and the drawn parameters: no Ray, no simulation."""

from __future__ import annotations

from pathlib import Path

import pytest

from clothbt.config import load_scene
from clothbt.sweep import SweepSetupError, derive_seed
from clothbt.sweep._plan import expand_scene_patterns, plan_from_scene_files, scene_keys
from clothbt.sweep._results import ResultsFile, finished_runs
from clothbt.sweep._scene_params import drawn_parameters

from .conftest import ROOT, TREE, small_scene, write_scenes

ROBOT = ROOT / "robots" / "a1_gluon.yaml"


def test_seed_depends_on_sweep_seed_and_run_id_only():
    assert derive_seed(0, "a__r") == derive_seed(0, "a__r")
    seeds = {derive_seed(s, f"scene{i}__r") for s in range(3) for i in range(50)}
    assert len(seeds) == 150 and all(0 <= s < 2**31 for s in seeds)


def test_run_ids_are_unique_and_the_same_when_planned_again(tmp_path):
    write_scenes(tmp_path / "a", {"x": small_scene(1), "y": small_scene(2)})
    write_scenes(tmp_path / "b", {"x": small_scene(3)})
    tree = tmp_path / "t.xml"
    tree.write_text(TREE)
    patterns = [str(tmp_path / "a" / "*.yaml"), str(tmp_path / "b" / "x.yaml")]
    robots = [ROBOT, ROOT / "robots" / "husky_xarm6.yaml"]
    runs, bad = plan_from_scene_files(
        patterns, robots, tree_file=tree, features="camera", sweep_seed=7
    )
    ids = [r.run_id for r in runs]
    assert len(ids) == 6 == len(set(ids)) and not bad
    assert ids[0].endswith("a-x__a1_gluon") and ids[1].endswith("a-x__husky_xarm6")
    again, _ = plan_from_scene_files(
        patterns, robots, tree_file=tree, features="camera", sweep_seed=7
    )
    assert again == runs
    other, _ = plan_from_scene_files(
        patterns, robots, tree_file=tree, features="camera", sweep_seed=8
    )
    assert [r.seed for r in other] != [r.seed for r in runs]


def test_scene_keys_use_the_stem_unless_it_collides():
    assert scene_keys([Path("s/a.yaml"), Path("s/b.yaml")]) == ["a", "b"]
    assert scene_keys([Path("s/a.yaml"), Path("t/a.yaml")]) == ["s-a", "t-a"]


def test_a_pattern_that_matches_nothing_is_an_error(tmp_path):
    with pytest.raises(SweepSetupError, match="no file matches"):
        expand_scene_patterns([str(tmp_path / "*.yaml")])
    with pytest.raises(SweepSetupError, match="file not found"):
        expand_scene_patterns([str(tmp_path / "missing.yaml")])


def test_drawn_parameters_of_shipped_scenes():
    condition2 = drawn_parameters(load_scene(ROOT / "scenes" / "condition2.yaml"))
    assert condition2["displacement"] in ("swing", "slide+swing", "swing+slide")
    spread = drawn_parameters(load_scene(ROOT / "scenes" / "test_small.yaml"))
    assert spread == {
        "cloth_size_m": [0.72, 0.35],
        "cloth_area_m2": 0.252,
        "table_size_m": [1.2, 0.6],
        "table_depth_m": 0.6,
        "displacement": "none",
    }


def test_a_record_from_other_inputs_names_what_changed(tmp_path):
    write_scenes(tmp_path / "s", {"x": small_scene(1)})
    tree = tmp_path / "t.xml"
    tree.write_text(TREE)
    runs, _ = plan_from_scene_files(
        [str(tmp_path / "s" / "x.yaml")], [ROBOT], tree_file=tree, features="camera", sweep_seed=0
    )
    results = ResultsFile(tmp_path / "results.jsonl")
    results.append({"run_id": runs[0].run_id, "inputs": dict(runs[0].inputs), "success": True})
    assert list(finished_runs(runs, results.read(), results.path)) == [runs[0].run_id]
    tree.write_text(TREE.replace("Check", "Changed"))
    changed, _ = plan_from_scene_files(
        [str(tmp_path / "s" / "x.yaml")], [ROBOT], tree_file=tree, features="camera", sweep_seed=0
    )
    with pytest.raises(SweepSetupError, match=r"other inputs \(the tree file changed\)"):
        finished_runs(changed, results.read(), results.path)
