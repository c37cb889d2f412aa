"""`clothbt run --backend hardware` on adapters named in the robot file (here: the fakes
of clothbt.testing standing in for a third party's drivers)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from clothbt.cli import app
from clothbt.config import load_scene
from clothbt.task import scene_targets

ROOT = Path(__file__).resolve().parents[2]
TREE = """<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
  <InitializeWholeRobotSystem/><IsClothFlattened/><StopRobot/>
</Sequence></BehaviorTree></root>"""


def robot_file(tmp_path: Path, features_xyz: list[list[float]]) -> Path:
    data = yaml.safe_load((ROOT / "robots/a1_gluon.yaml").read_text())
    for section, key in (("base", "urdf"), ("arm", "urdf")):
        path = data[section][key]
        if not path.startswith("pybullet_data/"):
            data[section][key] = str((ROOT / "robots" / path).resolve())
    arm = data["arm"]
    data["hardware"] = {
        "base": "clothbt.testing:FakeBase",
        "arm": "clothbt.testing:FakeArm",
        "gripper": "clothbt.testing:FakeGripper",
        "features": "clothbt.testing:FakeFeatureSensor",
        "options": {
            "base": {"start_pose": [0.0, -0.75, 1.5708]},
            "arm": {"joint_names": arm["joints"], "max_joint_velocity": arm["max_joint_velocity"],
                    "home": arm["home"], "start": arm["start"]},
            "features": {"ids": [1, 2, 3, 4], "xyz": features_xyz},
        },
        "watchdog_timeout_s": 5.0,
    }  # fmt: skip
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def targets_xyz() -> list[list[float]]:
    """condition1's targets (the spread cloth's feature positions) on the table top."""
    scene = load_scene(ROOT / "scenes/condition1.yaml")
    targets = scene_targets(scene)
    return [[*map(float, targets[i]), scene.table.height + 0.005] for i in sorted(targets)]


def run(tmp_path: Path, xyz) -> tuple[int, dict, str]:
    tree = tmp_path / "t.xml"
    tree.write_text(TREE)
    out = tmp_path / "run"
    result = CliRunner().invoke(app, [
        "run", str(tree), "--backend", "hardware", "--robot", str(robot_file(tmp_path, xyz)),
        "--scene", str(ROOT / "scenes/condition1.yaml"), "--rate", "50", "--out", str(out),
    ])  # fmt: skip
    summary = (
        json.loads((out / "summary.json").read_text()) if (out / "summary.json").exists() else {}
    )
    return result.exit_code, summary, result.output


@pytest.mark.slow  # a whole run on the wall clock
def test_tree_runs_on_hardware_adapters_named_in_the_robot_file(tmp_path):
    code, summary, output = run(tmp_path, targets_xyz())
    assert code == 0, output
    assert summary["status"] == "SUCCESS" and summary["backend"] == "hardware"
    assert summary["final_feature_error_m"] < 0.01
    assert "no ground truth" in summary["error_source"]
    assert (tmp_path / "run/time_series.csv").is_file()


@pytest.mark.slow  # a whole run on the wall clock
def test_measured_errors_decide_on_hardware(tmp_path):
    xyz = targets_xyz()
    xyz[1][0] += 0.1  # feature 2 is 10 cm off its target
    code, summary, _ = run(tmp_path, xyz)
    assert code == 1 and summary["status"] == "FAILURE"
    assert summary["per_feature_error_m"]["2"] > 0.09


def test_missing_hardware_section_is_exit_2_with_the_fix(tmp_path):
    tree = tmp_path / "t.xml"
    tree.write_text(TREE)
    result = CliRunner().invoke(app, ["run", str(tree), "--backend", "hardware",
                                      "--scene", str(ROOT / "scenes/condition1.yaml")])  # fmt: skip
    assert result.exit_code == 2
    assert "hardware" in result.output and "docs/hardware-adapters.md" in result.output


PERCEIVE = """
from clothbt.bt import NodeStatus, OutputPort, SyncActionNode
from clothbt.task import TaskNode


class PerceiveTableHeight(TaskNode, SyncActionNode):
    @classmethod
    def provided_ports(cls):
        return [OutputPort("heights", list[float])]

    def tick(self):
        sensor = self.task.table_height_sensor
        self.set_output("heights", [sensor.table_height() for _ in range(50)])
        return NodeStatus.SUCCESS
"""


@pytest.mark.slow  # a whole run on the wall clock
def test_hardware_runs_perceive_the_table_height_without_simulated_noise(tmp_path):
    """The 8 mm height noise belongs to the simulation; a hardware run gets the scene's
    height as it is."""
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    (plugins / "perceive.py").write_text(PERCEIVE)
    tree = tmp_path / "t.xml"
    tree.write_text('<root BTCPP_format="4"><BehaviorTree ID="T">'
                    '<PerceiveTableHeight heights="{heights}"/></BehaviorTree></root>')  # fmt: skip
    out = tmp_path / "run"
    result = CliRunner().invoke(app, [
        "run", str(tree), "--backend", "hardware", "--plugins", str(plugins),
        "--robot", str(robot_file(tmp_path, targets_xyz())),
        "--scene", str(ROOT / "scenes/condition1.yaml"), "--out", str(out),
    ])  # fmt: skip
    assert result.exit_code == 0, result.output
    heights = json.loads((out / "summary.json").read_text())["blackboard"]["heights"]
    assert heights == [load_scene(ROOT / "scenes/condition1.yaml").table.height] * 50
