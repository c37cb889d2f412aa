"""trees/spread_cloth.xml: the paper's large-scale task, on a reduced scene."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.slow  # simulations of whole runs


def test_large_cloth_is_spread_from_two_standing_positions(run):
    summary = run("spread_cloth.xml", "small_large_cloth.yaml")
    assert summary["status"] == "SUCCESS", (summary["error"], summary["events"])
    assert len(summary["standing_positions"]) >= 2
    xs = [pose[0] for pose in summary["standing_positions"]]
    assert min(xs) < -0.3 and max(xs) > 0.3  # one at each end of the table
    assert summary["max_feature_error_m"] <= 0.03
    assert summary["final_feature_error_m"] < 0.3 * summary["initial_feature_error_m"]
    assert summary["base_path_length_m"] > 1.0
    assert summary["coverage"] > summary["initial_coverage"]


def test_spread_with_marker_dropout(run):
    summary = run("spread_cloth.xml", "small_large_cloth.yaml", dropout=0.3, noise_std=0.001)
    assert summary["status"] == "SUCCESS", (summary["error"], summary["events"])
    assert summary["max_feature_error_m"] <= 0.035
