"""A node that never returns: the per-tick watchdog stops the run and names the node;
the hardware safety watchdog's trip ends the run and is recorded."""

from __future__ import annotations

import json
import time

import pytest
import yaml
from typer.testing import CliRunner

from clothbt.cli import app
from clothbt.runner import RunRequest, run

from ._helpers import ROOT, CliProcess, plugin, tree_with

NODES = """
import time

class Sleeper(SyncActionNode):
    def tick(self):
        time.sleep(10**6)
        return NodeStatus.SUCCESS

class Spinner(SyncActionNode):
    def tick(self):
        while True:
            pass

class Stubborn(SyncActionNode):
    def tick(self):
        while True:
            try:
                time.sleep(10**6)
            except BaseException:
                pass
"""


@pytest.mark.parametrize("node", ["Sleeper", "Spinner"])
def test_a_node_that_never_returns_is_stopped_and_named(tmp_path, node):
    plugins = plugin(tmp_path, NODES)
    tree = tree_with(tmp_path, f'<{node} name="stuck"/>')
    out = tmp_path / "run"
    started = time.monotonic()
    result = CliRunner().invoke(app, [
        "run", str(tree), "--backend", "none", "--plugins", str(plugins),
        "--tick-timeout", "0.5", "--out", str(out),
    ])  # fmt: skip
    assert time.monotonic() - started < 10
    assert result.exit_code == 1, result.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "TICK_TIMEOUT" and summary["stuck_node"] == "T/Sequence/stuck"
    assert "T/Sequence/stuck did not return within 0.5 s (--tick-timeout)" in summary["error"]
    assert "hard_exit" not in summary
    statuses = [json.loads(line) for line in (out / "transitions.jsonl").read_text().splitlines()]
    assert statuses[-1]["status"] == "IDLE"  # the tree was halted


@pytest.mark.slow
def test_a_node_that_swallows_the_stop_ends_the_process_with_a_summary(tmp_path):
    plugins = plugin(tmp_path, NODES)
    tree = tree_with(tmp_path, '<Stubborn name="stuck"/>')
    out = tmp_path / "run"
    cli = CliProcess(["run", str(tree), "--backend", "none", "--plugins", str(plugins),
                      "--tick-timeout", "0.5", "--out", str(out)], cwd=tmp_path)  # fmt: skip
    code, _, stderr = cli.finish(timeout_s=60)
    assert code == 1, stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "TICK_TIMEOUT" and summary["hard_exit"] is True
    assert summary["stuck_node"] == "T/Sequence/stuck"
    assert "did not give control back" in summary["error"] and "so the process was ended" in stderr


@pytest.mark.slow  # a run on the wall clock
def test_the_hardware_watchdog_ends_the_run_and_is_recorded(tmp_path):
    from tests.hardware.test_hardware_backend import robot_file, targets_xyz

    robot = robot_file(tmp_path, targets_xyz())
    data = yaml.safe_load(robot.read_text())
    data["hardware"]["watchdog_timeout_s"] = 0.3
    robot.write_text(yaml.safe_dump(data))
    plugins = plugin(tmp_path, NODES)
    tree = tree_with(tmp_path, '<InitializeWholeRobotSystem/><Sleeper name="blocked"/>')
    request = RunRequest(tree_file=tree, backend="hardware", robot_file=robot,
                         scene_file=ROOT / "scenes/condition1.yaml", rate_hz=50,
                         plugin_dirs=(plugins,), out_dir=tmp_path / "run")  # fmt: skip
    started = time.monotonic()
    outcome = run(request)
    assert time.monotonic() - started < 15
    assert outcome.status == "WATCHDOG" and outcome.exit_code == 1
    summary = outcome.summary
    assert "the tree stopped ticking" in summary["error"]
    assert "(running: T/Sequence/blocked)" in summary["error"]
    assert summary["stuck_node"] == "T/Sequence/blocked"
    assert len(summary["watchdog_trips"]) == 1
    assert "the tree stopped ticking" in summary["watchdog_trips"][0][1]
    assert json.loads((tmp_path / "run/summary.json").read_text())["status"] == "WATCHDOG"
