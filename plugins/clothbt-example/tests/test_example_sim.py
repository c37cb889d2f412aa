"""The shipped tree in the PyBullet simulation (condition 1 of the paper, ground-truth
features): it picks the feature the run's summary reports as farthest from its target.
Needs the clothbt repository's scene files."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from clothbt_example import tree_path

REPO = Path(__file__).resolve().parents[3]
SCENE = REPO / "scenes" / "condition1.yaml"
pytestmark = [
    pytest.mark.slow,  # a simulated run
    pytest.mark.skipif(not SCENE.is_file(), reason="run from a clothbt checkout"),
]


def run_in_simulation(tree: str, out: Path, max_time_s: float) -> dict:
    script = "import sys; from clothbt.cli import main; sys.argv[0] = 'clothbt'; main()"
    args = ["run", str(tree_path(tree)), "--scene", str(SCENE), "--features", "ground_truth"]
    args += ["--max-time", str(max_time_s), "--out", str(out)]
    result = subprocess.run(
        [sys.executable, "-c", script, *args], cwd=REPO, capture_output=True, text=True,
        timeout=900,
    )  # fmt: skip
    assert result.returncode == 0, result.stdout + result.stderr
    return json.loads((out / "summary.json").read_text())


def test_farthest_feature_tree(tmp_path):
    summary = run_in_simulation("farthest_feature.xml", tmp_path / "run", 5.0)
    errors = {int(k): v for k, v in summary["per_feature_error_m"].items()}
    board = summary["blackboard"]
    assert summary["status"] == "SUCCESS" and board["attempts"] == 1
    assert board["worst_id"] == max(errors, key=errors.__getitem__)
    assert board["worst_error"] == pytest.approx(errors[board["worst_id"]], abs=1e-3)
    assert board["worst_error"] > 0.03  # condition 1 starts deformed
