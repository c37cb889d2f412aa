"""trees/deformation_control.xml: the paper's validation experiment, on a reduced scene."""

from __future__ import annotations

from pathlib import Path

import pytest

pytestmark = pytest.mark.slow  # simulations of whole runs
SCENES = Path(__file__).parent / "scenes"


def test_features_are_regulated_from_one_grasp(run, tmp_path):
    summary = run("deformation_control.xml", "small_condition.yaml")
    assert summary["status"] == "SUCCESS", summary["error"]
    assert summary["initial_feature_error_m"] > 0.15
    assert summary["final_feature_error_m"] < 0.5 * summary["initial_feature_error_m"]
    assert summary["max_feature_error_m"] <= 0.035
    assert summary["grasp_attempts"] >= 1 and summary["standing_positions"] == []
    folder = tmp_path / "run"
    for name in ("time_series.csv", "transitions.jsonl", "transitions.db", "geometry.json",
                 "feature_error.png", "top_down.png"):  # fmt: skip
        assert (folder / name).is_file(), name


def test_same_seed_same_run(run):
    first = run("deformation_control.xml", "small_condition.yaml", seed=3)
    second = run("deformation_control.xml", "small_condition.yaml", seed=3)
    for key in ("final_feature_error_m", "per_feature_error_m", "ticks", "sim_time_s"):
        assert first[key] == second[key], key


@pytest.mark.parametrize("robot", ["husky_xarm6"])
def test_the_same_tree_runs_on_the_wheeled_robot(run, robot):
    summary = run("deformation_control.xml", "small_condition.yaml", robot=robot)
    assert summary["status"] == "SUCCESS", summary["error"]
    assert summary["final_feature_error_m"] < 0.5 * summary["initial_feature_error_m"]


def test_with_camera_features(run):
    """Features from rendered images and ArUco detection, not from the mesh."""
    summary = run("deformation_control.xml", "small_condition.yaml", features="camera")
    assert summary["features"] == "camera"
    assert summary["status"] == "SUCCESS", (summary["error"], summary["events"])
    assert summary["final_feature_error_m"] < 0.5 * summary["initial_feature_error_m"]


def test_condition_2_is_spread_with_one_regrasp(run):
    """The paper's condition 2 (full scene): the first grasp stops in a local minimum;
    the tree lets go, grasps again at the lagging feature 2, and gets below 3 cm."""
    summary = run("deformation_control.xml", "condition2.yaml")
    assert summary["status"] == "SUCCESS", (summary["error"], summary["events"])
    assert summary["initial_feature_error_m"] > 0.45  # the paper: 0.524 m
    assert summary["final_feature_error_m"] < 0.03
    assert summary["grasp_successes"] == 2 and summary["standing_positions"] == []
    messages = [message for _, message in summary["events"]]
    assert any("stagnated" in m for m in messages)
    assert any(m.startswith("regrasp: feature 2") for m in messages)


MISSING_TREE = """
<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T"><Sequence>
  <InitializeWholeRobotSystem/>
  <LocateFeature feature_id="3" grasp_point="{grasp}"/>
  <RetryUntilSuccessful num_attempts="8">
    <MoveEndEffectorAndCheck grasp_point="{grasp}" feature_id="3"/>
  </RetryUntilSuccessful>
</Sequence></BehaviorTree></root>
"""


def test_grasp_misses_are_recovered_by_the_retry(run, tmp_path):
    """With 2 cm of perceived-height noise (the scene's simulated sensing) some grasps close
    above the cloth; the vertical offset added after each miss and RetryUntilSuccessful
    recover."""
    scene = tmp_path / "noisy_height.yaml"
    text = (SCENES / "small_condition.yaml").read_text()
    scene.write_text(text + "simulation: {table_height_noise: 0.02}\n")
    summary = run(None, str(scene), tree_text=MISSING_TREE, seed=3)
    assert summary["status"] == "SUCCESS", summary["events"]
    assert summary["grasp_attempts"] > summary["grasp_successes"] == 1
    assert any("grasp missed" in message for _, message in summary["events"])
