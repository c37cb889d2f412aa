"""A sweep of 4 small simulated runs on 2 local Ray workers: one crashes its process, one
scene in the glob is bad. What it writes, what it counts, resume, the time limit, and the
same numbers as the same runs one after another in this process."""

from __future__ import annotations

import json
import shutil
import tempfile
from pathlib import Path

import pytest
from typer.testing import CliRunner

from clothbt.cli import app
from clothbt.sweep._plan import plan_from_scene_files
from clothbt.sweep._record import DETERMINISTIC_FIELDS
from clothbt.sweep._worker import SweepJob, run_one

from .conftest import PLUGINS, ROOT, TREE, read_results, small_scene, write_scenes

pytestmark = pytest.mark.slow  # each sweep: a few seconds of simulation per run


@pytest.fixture(scope="module")
def sweep(tmp_path_factory, ray_session):
    """(folder, CLI result, tree file, scene glob) of the module's one 4-run sweep."""
    base = tmp_path_factory.mktemp("sweep")
    tree = base / "check.xml"
    tree.write_text(TREE)
    bad = small_scene(4)
    bad["cloth"]["size"] = [-0.7, 0.35]
    write_scenes(
        base / "scenes",
        {
            "spread_a": small_scene(11),
            "spread_b": small_scene(12),
            "displaced": small_scene(13, displaced=True),
            "crashing": small_scene(14, description="this scene makes the node crash"),
            "zz_bad": bad,
        },
    )
    out = base / "out"
    args = [
        "sweep",
        str(tree),
        "--scenes",
        str(base / "scenes" / "*.yaml"),
        "--features",
        "ground_truth",
        "--plugins",
        str(PLUGINS),
        "--out",
        str(out),
    ]
    result = CliRunner().invoke(app, args)
    return out, result, args


def test_every_good_scene_has_a_record_and_a_run_folder(sweep):
    out, result, _ = sweep
    assert result.exit_code == 1, result.output  # 1: a scene was skipped
    records = read_results(out)
    assert sorted(records) == [
        "crashing__a1_gluon",
        "displaced__a1_gluon",
        "spread_a__a1_gluon",
        "spread_b__a1_gluon",
    ]
    assert len((out / "results.jsonl").read_text().splitlines()) == 4
    for run_id in ("spread_a__a1_gluon", "spread_b__a1_gluon"):
        record = records[run_id]
        assert record["status"] == "SUCCESS" and record["success"] is True
        assert record["final_error_m"] < 0.03 and record["coverage"] > 0.9
        assert record["failure_reason"] is None and record["sim_time_s"] > 0
        summary = json.loads((out / "runs" / run_id / "summary.json").read_text())
        assert summary["status"] == "SUCCESS" and summary["seed"] == record["seed"]
        for name in ("tree.xml", "scene.yaml", "time_series.csv", "worker.log"):
            assert (out / "runs" / run_id / name).is_file(), name
    displaced = records["displaced__a1_gluon"]
    assert displaced["status"] == "FAILURE" and displaced["final_error_m"] > 0.05
    assert displaced["params"]["displacement"] == "slide"
    assert records["spread_a__a1_gluon"]["params"]["displacement"] == "none"
    assert {r["seed"] for r in records.values()}.__len__() == 4  # one seed per run id


def test_a_process_killed_by_a_plugin_node_is_an_error_with_its_log(sweep):
    out, result, _ = sweep
    record = read_results(out)["crashing__a1_gluon"]
    assert record["status"] == "ERROR" and record["error_kind"] == "crash"
    assert "worker process died" in record["failure_reason"]
    assert record["attempts"] == 2  # Ray ran it again once
    log = (out / record["log"]).read_text()  # runs/<id>/worker.log
    assert log.count("CrashIfScene: killing this process") == 2
    assert "CrashIfScene: killing this process" in record["log_tail"]
    summary = json.loads((out / "runs" / "crashing__a1_gluon" / "summary.json").read_text())
    assert summary["status"] == "ERROR" and summary["error_kind"] == "crash"
    assert "ERROR" in result.output and "crashing__a1_gluon" in result.output


def test_a_bad_scene_is_reported_with_file_and_field_and_skipped(sweep):
    out, result, _ = sweep
    assert "zz_bad.yaml: cloth.size[0]: must be in (0, 20] (got -0.7)" in result.output
    assert "Traceback" not in result.output
    summary = json.loads((out / "summary.json").read_text())
    assert [Path(b["file"]).name for b in summary["bad_scenes"]] == ["zz_bad.yaml"]
    assert "cloth.size[0]" in summary["bad_scenes"][0]["error"]
    assert "zz_bad.yaml" in (out / "summary.md").read_text()


def test_summary_counts_with_wilson_intervals(sweep):
    out, _, _ = sweep
    summary = json.loads((out / "summary.json").read_text())
    assert summary["planned_runs"] == summary["finished_runs"] == 4 and summary["complete"]
    # 2 of 4: Wilson 95 % interval (0.1500, 0.8500), computed by hand from the formula
    assert summary["success"] == {"runs": 4, "successes": 2, "rate": 0.5, "wilson95": [0.15, 0.85]}
    assert summary["per_robot"]["a1_gluon"]["successes"] == 2
    assert summary["errors"] == 1
    kinds = {(row["status"], row["error_kind"]): row["count"] for row in summary["failure_reasons"]}
    assert kinds == {("FAILURE", None): 1, ("ERROR", "crash"): 1}
    assert summary["sim_time_s"]["n"] == 3  # the crashed run has no time
    assert summary["sim_time_s"]["median"] > 0
    assert "2/4 = 50 %" in (out / "summary.md").read_text()
    for name in ("success_by_parameter.png", "time_histogram.png", "sweep.json"):
        assert (out / name).stat().st_size > 0, name


def test_same_numbers_one_after_another_in_this_process(sweep, tmp_path, monkeypatch):
    """Determinism: each run's numbers do not depend on the worker count or the order."""
    out, _, args = sweep
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # where an unshared run goes
    tree = Path(args[1])
    runs, _ = plan_from_scene_files(
        [args[3]],
        [ROOT / "robots" / "a1_gluon.yaml"],
        tree_file=tree,
        features="ground_truth",
        sweep_seed=0,
    )
    job = SweepJob(
        tree_file=str(tree),
        features="ground_truth",
        out_dir=str(tmp_path),
        token="not-shared",
        plugin_dirs=(str(PLUGINS),),
    )
    in_ray = read_results(out)
    chosen = [r for r in runs if r.run_id.startswith(("displaced", "spread_b"))]
    for spec in reversed(chosen):
        here = run_one(spec, job)  # tmp_path has no marker: the folder comes back packed
        assert here.pop("folder_archive")
        for name in DETERMINISTIC_FIELDS:
            assert here[name] == in_ray[spec.run_id][name], (spec.run_id, name)


def test_resume_skips_finished_runs(sweep, tmp_path):
    out, _, args = sweep
    copy = tmp_path / "out"
    shutil.copytree(out, copy)
    args = [*args[:-1], str(copy)]
    again = CliRunner().invoke(app, args)
    assert again.exit_code == 1, again.output
    assert "resuming: 4 of 4 runs already" in again.output and "runs on" not in again.output
    assert len((copy / "results.jsonl").read_text().splitlines()) == 4
    # as after an interrupted sweep: two results missing (one cut off mid-line)
    lines = (copy / "results.jsonl").read_text().splitlines()
    kept = [line for line in lines if "spread_b__" not in line and "displaced__" not in line]
    (copy / "results.jsonl").write_text("\n".join(kept) + "\n" + kept[0][:40])
    again = CliRunner().invoke(app, args)
    assert "resuming: 2 of 4 runs already" in again.output
    assert "2 runs on" in again.output, again.output
    records = read_results(copy)
    assert len(records) == 4 and len((copy / "results.jsonl").read_text().splitlines()) == 4
    before = read_results(out)
    assert records["spread_a__a1_gluon"]["timing"] == before["spread_a__a1_gluon"]["timing"]
    assert (
        records["displaced__a1_gluon"]["final_error_m"]
        == before["displaced__a1_gluon"]["final_error_m"]
    )


def test_changed_inputs_are_not_mixed_into_a_finished_sweep(sweep, tmp_path):
    out, _, args = sweep
    copy = tmp_path / "out"
    shutil.copytree(out, copy)
    result = CliRunner().invoke(app, [*args[:-1], str(copy), "--seed", "5"])
    assert result.exit_code == 2
    assert "was made with other inputs" in result.output and "--seed" in result.output


def test_a_run_past_the_timeout_is_stopped_and_recorded(tmp_path, ray_session):
    tree = tmp_path / "wait.xml"
    tree.write_text(TREE.replace("<IsClothFlattened/>", '<Sleep msec="60000"/>'))
    write_scenes(tmp_path / "scenes", {"slow": {**small_scene(21), "max_time": 120.0}})
    out = tmp_path / "out"
    result = CliRunner().invoke(
        app,
        [
            "sweep",
            str(tree),
            "--scenes",
            str(tmp_path / "scenes" / "slow.yaml"),
            "--features",
            "ground_truth",
            "--plugins",
            str(PLUGINS),
            "--timeout",
            "5",
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    record = read_results(out)["slow__a1_gluon"]
    assert record["status"] == "ERROR" and record["error_kind"] == "timeout"
    assert "--timeout 5 s" in record["failure_reason"]
    summary = json.loads((out / "runs" / "slow__a1_gluon" / "summary.json").read_text())
    assert summary["status"] == "INTERRUPTED"  # stopped in order: tree halted, files written
    assert summary["error_kind"] == "timeout" and "--timeout 5 s" in summary["error"]


def test_a_random_sweep_runs_generated_scenes_end_to_end(tmp_path, ray_session):
    """`clothbt sweep --random 2`: two generated scenes built and run on Ray; every record
    carries its generator seed and the drawn parameters the plots are made of."""
    pytest.importorskip("clothbt.scenegen")
    tree = tmp_path / "t.xml"
    tree.write_text(TREE.replace('<CrashIfScene word="crash"/>', ""))
    out = tmp_path / "out"
    args = ["sweep", str(tree), "--random", "2", "--seed", "40", "--out", str(out)]
    result = CliRunner().invoke(app, [*args, "--features", "ground_truth"])
    assert result.exit_code == 0, result.output
    records = sorted(
        (json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()),
        key=lambda r: r["run_id"],
    )
    assert [r["run_id"] for r in records] == ["normal-s40__a1_gluon", "normal-s41__a1_gluon"]
    for record in records:
        # the cloth starts displaced, so the check fails: a real world was built and judged
        assert record["status"] == "FAILURE", record
        assert record["initial_error_m"] > 0.0
        assert (out / "runs" / record["run_id"] / "summary.json").is_file()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["planned_runs"] == summary["finished_runs"] == 2
