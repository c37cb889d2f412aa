"""trees/spread_any_cloth.xml: grasp anywhere, pull-to-reach, unfolding, giving up; on
reduced scenes (ground-truth features, the perceived cloth from the simulated camera)."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.slow


def grasps(summary: dict) -> list[str]:
    return [m for _, m in summary["events"] if m.startswith("grasp the cloth") or
            m.startswith("grasp feature")]  # fmt: skip


def test_features_beyond_reach_from_every_stop_are_pulled_in_and_fixed(run):
    summary = run("spread_any_cloth.xml", "small_beyond_reach.yaml")
    assert summary["status"] == "SUCCESS", (summary["error"], summary["events"])
    assert summary["max_feature_error_m"] <= 0.03
    assert summary["coverage"] >= 0.95
    chosen = grasps(summary)
    assert chosen[0].startswith("grasp the cloth")  # no feature in reach: the cloth is pulled
    # it stops as soon as the cloth is spread (the paper's tree went on to its 8 mm)
    assert summary["sim_time_s"] <= 1.3 * summary["time_to_tolerance_s"] + 5.0
    assert summary["distinct_standing_positions"] <= len(summary["standing_positions"]) + 1


def test_a_cloth_beyond_any_reach_ends_in_failure_with_its_reason(run, tmp_path):
    summary = run("spread_any_cloth.xml", "small_hopeless.yaml")
    assert summary["status"] == "FAILURE"
    reasons = [m for _, m in summary["events"] if m.startswith("nothing more can be done")]
    assert len(reasons) == 1  # told once, not every tick
    assert "within the arm's reach from any standing pose" in reasons[0]
    assert summary["sim_time_s"] < 10.0
    assert summary["grasp_attempts"] == 0 and summary["standing_positions"] == []
    folder = tmp_path / "run"
    for name in ("summary.json", "transitions.jsonl", "time_series.csv", "tree.xml"):
        assert (folder / name).is_file(), name


def test_a_folded_corner_is_laid_back_and_then_the_cloth_spread(run):
    summary = run("spread_any_cloth.xml", "small_folded_corner.yaml")
    messages = [m for _, m in summary["events"]]
    unfold = next(i for i, m in enumerate(messages) if m.startswith("unfold: feature 4"))
    spread = [i for i, m in enumerate(messages) if m.startswith("grasp the cloth")
              or m.startswith("grasp feature")]  # fmt: skip
    assert all(i > unfold for i in spread)  # the fold first, then deformation control
    assert summary["status"] == "SUCCESS", (summary["error"], messages)
    assert summary["max_feature_error_m"] <= 0.03
    assert summary["coverage"] >= 0.95


def test_the_shipped_folded_corner_is_laid_back_and_its_marker_seen_by_the_camera(run):
    # camera features: the marker faces down until the flap is laid back tip and all (the
    # first pass grasps 2 cm short of the tip, out of reach; the end left folded gets a
    # pass of its own)
    summary = run("spread_any_cloth.xml", "folded_corner.yaml", features="camera")
    messages = [m for _, m in summary["events"]]
    passes = [m for m in messages if m.startswith("unfold: feature 4 is folded under")]
    assert len(passes) >= 2, messages  # the flap, then the end of it left folded
    assert summary["status"] == "SUCCESS", (summary["error"], messages)
    assert summary["max_feature_error_m"] <= 0.03
    assert summary["coverage"] >= 0.95
