"""The `clothbt` command: run, validate, nodes; exit codes and the run folder."""

from __future__ import annotations

import json
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from clothbt.cli import app

ROOT = Path(__file__).resolve().parents[1]
runner = CliRunner()


def write(path: Path, text: str) -> Path:
    path.write_text(textwrap.dedent(text).lstrip())
    return path


def test_run_hello_writes_summary_and_logs(tmp_path):
    out = tmp_path / "run"
    hello = str(ROOT / "trees/hello.xml")
    result = runner.invoke(
        app, ["run", hello, "--backend", "none", "--out", str(out), "--clock", "sim"]
    )
    assert result.exit_code == 0, result.output
    assert "SUCCESS" in result.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "SUCCESS" and summary["success"] is True
    assert summary["blackboard"] == {"count": 3, "message": "counted to 3"}
    assert summary["ticks"] >= 30 and summary["wall_time_s"] >= 0
    rows = sqlite3.connect(out / "transitions.db").execute("SELECT COUNT(*) FROM transitions")
    assert rows.fetchone()[0] == len((out / "transitions.jsonl").read_text().splitlines()) > 0


def test_run_default_folder_is_timestamped_under_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    tree = write(
        tmp_path / "ok.xml",
        """
        <root BTCPP_format="4"><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree></root>
    """,
    )
    assert runner.invoke(app, ["run", str(tree), "--backend", "none"]).exit_code == 0
    (folder,) = (tmp_path / "runs").iterdir()
    assert folder.name.endswith("-ok") and (folder / "summary.json").is_file()


def test_run_failure_exit_code_1(tmp_path):
    tree = write(
        tmp_path / "fail.xml",
        """
        <root BTCPP_format="4"><BehaviorTree ID="T"><AlwaysFailure/></BehaviorTree></root>
    """,
    )
    result = runner.invoke(
        app, ["run", str(tree), "--backend", "none", "--out", str(tmp_path / "r")]
    )
    assert result.exit_code == 1
    assert json.loads((tmp_path / "r/summary.json").read_text())["status"] == "FAILURE"


def test_run_max_ticks_halts_and_still_writes_summary(tmp_path):
    tree = write(
        tmp_path / "forever.xml",
        """
        <root BTCPP_format="4"><BehaviorTree ID="T">
          <KeepRunningUntilFailure><AlwaysSuccess/></KeepRunningUntilFailure>
        </BehaviorTree></root>
    """,
    )
    args = ["--backend", "none", "--max-ticks", "5", "--rate", "1000", "--out", str(tmp_path / "r")]
    result = runner.invoke(app, ["run", str(tree), *args])
    assert result.exit_code == 1
    summary = json.loads((tmp_path / "r/summary.json").read_text())
    assert summary["status"] == "MAX_TICKS" and summary["ticks"] == 5
    assert "max-ticks 5" in summary["error"]


def test_run_node_exception_is_reported_with_the_node_path(tmp_path):
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    write(
        plugins / "boom.py",
        """
        from clothbt.bt import SyncActionNode
        class Boom(SyncActionNode):
            def tick(self):
                raise RuntimeError("motor on fire")
    """,
    )
    tree = write(
        tmp_path / "t.xml",
        """
        <root BTCPP_format="4"><BehaviorTree ID="T">
          <Sequence><Boom name="drive"/></Sequence></BehaviorTree></root>
    """,
    )
    result = runner.invoke(app, ["run", str(tree), "--backend", "none", "--plugins", str(plugins),
                                 "--out", str(tmp_path / "r")])  # fmt: skip
    assert result.exit_code == 1
    summary = json.loads((tmp_path / "r/summary.json").read_text())
    assert summary["status"] == "ERROR"
    assert "T/Sequence/drive" in summary["error"] and "motor on fire" in summary["error"]
    assert (tmp_path / "r/traceback.txt").is_file()


def test_run_bad_tree_exit_code_2_with_file_and_line(tmp_path):
    tree = write(
        tmp_path / "bad.xml",
        """
        <root BTCPP_format="4">
          <BehaviorTree ID="T">
            <Sequense/>
          </BehaviorTree>
        </root>
    """,
    )
    result = runner.invoke(app, ["run", str(tree)])
    assert result.exit_code == 2
    assert f"{tree}:3:" in result.output and "did you mean 'Sequence'" in result.output
    assert "Traceback" not in result.output


def test_run_missing_file_exit_code_2(tmp_path):
    result = runner.invoke(app, ["run", str(tmp_path / "none.xml")])
    assert result.exit_code == 2 and "file not found" in result.output


def test_validate_reports_each_bad_file_and_exits_nonzero(tmp_path):
    good = write(
        tmp_path / "good.xml",
        """
        <root BTCPP_format="4"><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree></root>
    """,
    )
    bad = write(
        tmp_path / "bad.xml",
        """
        <root BTCPP_format="4">
          <BehaviorTree ID="T">
            <Repeat num_cycles="many"><AlwaysSuccess/></Repeat>
          </BehaviorTree>
        </root>
    """,
    )
    result = runner.invoke(app, ["validate", str(good), str(bad)])
    assert result.exit_code == 1
    assert f"{good}: OK" in result.output
    assert f"{bad}:3:" in result.output and "num_cycles" in result.output
    assert runner.invoke(app, ["validate", str(good)]).exit_code == 0


def test_validate_shipped_trees():
    trees = sorted(str(p) for p in (ROOT / "trees").glob("*.xml"))
    result = runner.invoke(app, ["validate", *trees])
    assert result.exit_code == 0, result.output


def test_nodes_formats(tmp_path):
    table = runner.invoke(app, ["nodes"])
    assert table.exit_code == 0
    assert any(line.startswith("Sequence ") and "builtin" in line
               for line in table.output.splitlines())  # fmt: skip
    data = json.loads(runner.invoke(app, ["nodes", "--format", "json"]).output)
    repeat = next(d for d in data if d["id"] == "Repeat")
    assert repeat["kind"] == "Decorator"
    assert repeat["ports"][0]["name"] == "num_cycles" and repeat["ports"][0]["type"] == "int"
    xml = runner.invoke(app, ["nodes", "--format", "xml"]).output
    assert xml.startswith('<root BTCPP_format="4">') and "<TreeNodesModel>" in xml
    assert '<Decorator ID="Repeat">' not in xml  # as BT.CPP: Groot2 knows the built-ins
    assert '<input_port name="gain" type="double" default="3.5">' in xml
    xml = runner.invoke(app, ["nodes", "--format", "xml", "--builtin"]).output
    assert '<Decorator ID="Repeat">' in xml


def test_nodes_shows_plugin_origin(tmp_path):
    (tmp_path / "mine.py").write_text(
        textwrap.dedent("""
        from clothbt.bt import NodeStatus, SyncActionNode
        class Mine(SyncActionNode):
            def tick(self):
                return NodeStatus.SUCCESS
    """)
    )
    result = runner.invoke(app, ["nodes", "--plugins", str(tmp_path), "--no-builtin"])
    assert result.exit_code == 0
    (line,) = [line for line in result.output.splitlines() if line.startswith("Mine")]
    assert "mine.py" in line


def test_console_script_is_installed():
    result = subprocess.run([sys.executable, "-m", "clothbt.cli", "--help"],
                            capture_output=True, text=True)  # fmt: skip
    assert result.returncode == 0 and "validate" in result.stdout


@pytest.mark.parametrize("command", [["run"], ["validate"]])
def test_missing_argument_is_a_usage_error(command):
    assert runner.invoke(app, command).exit_code == 2
