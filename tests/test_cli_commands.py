"""The CLI a user expects: --version, the shipped scenes and robots, help that shows flags
as flags, --quiet / --verbose, validate and plot that say what they expect."""

from __future__ import annotations

import io
import json
import re
from pathlib import Path

import pytest
import yaml
from rich.console import Console
from typer.testing import CliRunner

from clothbt import __version__
from clothbt.cli import app
from clothbt.cli._display import RichProgress, eta_s
from clothbt.runner import TickProgress

ROOT = Path(__file__).resolve().parents[1]
HELLO = str(ROOT / "trees" / "hello.xml")
runner = CliRunner()
ANSI = re.compile(r"\x1b\[")


def test_version():
    result = runner.invoke(app, ["--version"])
    assert result.exit_code == 0 and result.output.strip() == f"clothbt {__version__}"


def test_scenes_lists_every_shipped_scene():
    result = runner.invoke(app, ["scenes"])
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert lines[0].split()[:2] == ["SCENE", "CLOTH"]
    for path in sorted((ROOT / "scenes").glob("*.yaml")):
        (line,) = [line for line in lines if line.startswith(f"scenes/{path.name}")]
        description = yaml.safe_load(path.read_text())["description"]
        assert description in line and "does not load" not in line


def test_robots_lists_every_shipped_robot():
    result = runner.invoke(app, ["robots"])
    assert result.exit_code == 0, result.output
    for path in sorted((ROOT / "robots").glob("*.yaml")):
        (line,) = [line for line in result.output.splitlines()
                   if line.startswith(f"robots/{path.name}")]  # fmt: skip
        assert "6-joint arm" in line and "does not load" not in line


@pytest.mark.parametrize("command", [[], ["run"], ["nodes"], ["scenes"], ["validate"]])
def test_help_shows_flags_as_flags(command):
    result = runner.invoke(app, [*command, "--help"], terminal_width=120)
    assert result.exit_code == 0
    assert "<bool>" not in result.output
    assert re.search(r"--help\s+Show this message", result.output)
    if command == ["run"]:
        assert re.search(r"--gui\s+Show the PyBullet window", result.output)
        assert re.search(r"--quiet\s+-q\s+No progress", result.output)


def test_validate_a_folder_says_what_it_expects():
    result = runner.invoke(app, ["validate", str(ROOT / "trees")])
    assert result.exit_code == 2
    assert "a folder; validate checks tree XML files, e.g. clothbt validate" in result.output


def test_plot_without_robot_data_says_so(tmp_path):
    out = tmp_path / "run"
    assert runner.invoke(app, ["run", HELLO, "--backend", "none", "--clock", "sim",
                               "--out", str(out)]).exit_code == 0  # fmt: skip
    result = runner.invoke(app, ["plot", str(out)])
    assert result.exit_code == 1
    assert "nothing to plot: a run without a robot (--backend none)" in result.output


def test_quiet_prints_the_result_only(tmp_path):
    result = runner.invoke(app, ["run", HELLO, "--backend", "none", "--clock", "sim", "-q",
                                 "--out", str(tmp_path / "r")])  # fmt: skip
    assert result.exit_code == 0
    lines = result.output.splitlines()
    assert lines == [lines[0], f"run folder: {tmp_path / 'r'}"] and lines[0].startswith("SUCCESS")


@pytest.mark.slow  # several seconds: two runs in fresh interpreters
def test_default_and_verbose_output_show_the_start_up_steps(tmp_path):
    args = ["run", HELLO, "--backend", "none", "--clock", "sim", "--out", str(tmp_path / "r")]
    normal = runner.invoke(app, args)
    assert normal.exit_code == 0
    assert "loading the nodes and the tree ..." in normal.output
    assert "running Hello (none) ..." in normal.output
    assert "status_meaning" not in normal.output and "the root returned SUCCESS" in normal.output
    assert not ANSI.search(normal.output)  # no colour when not on a terminal
    verbose = runner.invoke(app, [*args, "--verbose"])
    assert verbose.exit_code == 0 and re.search(r"\(\d+\.\d s\)", verbose.output)
    both = runner.invoke(app, [*args, "-q", "-v"])
    assert both.exit_code == 2 and "exclude each other" in both.output


def state(time_s: float, wall_time_s: float, max_time_s: float | None = 100.0) -> TickProgress:
    return TickProgress(ticks=10, time_s=time_s, wall_time_s=wall_time_s, node="Walk",
                        error_m=0.1234, max_time_s=max_time_s)  # fmt: skip


def test_eta_against_the_time_limit():
    assert eta_s(state(25.0, 10.0)) == pytest.approx(30.0)  # 75 s to go at 2.5 sim s / s
    assert eta_s(state(0.0, 10.0)) is None and eta_s(state(5.0, 0.5)) is None
    assert eta_s(state(5.0, 2.0, max_time_s=None)) is None


def test_the_terminal_display_draws_time_bar_eta_node_and_error():
    stream = io.StringIO()
    console = Console(file=stream, force_terminal=True, width=120, color_system="standard")
    display = RichProgress(console)
    display.stage("building the simulated world")
    display.update(state(25.0, 10.0))
    display.close()
    text = stream.getvalue()
    assert "✓" in text and "building the simulated world" in text
    plain = ANSI.sub("", re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", text))
    assert "t   25.00" in plain and "/ 100 s" in plain and "ETA 0:30" in plain
    assert "Walk" in plain and "error 0.123 m" in plain
    assert ANSI.search(text)  # colour on a terminal


def test_the_plain_display_logs_lines_without_colour():
    stream = io.StringIO()
    display = RichProgress(Console(file=stream, width=120), log_every_s=10.0)
    for t in (0.0, 5.0, 10.0, 15.0, 20.0):
        display.update(state(t, t / 2 + 1.0))
    display.close()
    lines = stream.getvalue().splitlines()
    assert len(lines) == 3 and lines[1].startswith("t=10.00/100 s  node=Walk  error=0.123 m")
    assert not ANSI.search(stream.getvalue())


@pytest.mark.slow  # a whole run on the wall clock
def test_scene_yaml_records_the_seed_and_time_limit_used(tmp_path):
    from tests.hardware.test_hardware_backend import TREE, robot_file, targets_xyz

    tree = tmp_path / "t.xml"
    tree.write_text(TREE)
    out = tmp_path / "run"
    result = runner.invoke(app, [
        "run", str(tree), "--backend", "hardware", "--robot",
        str(robot_file(tmp_path, targets_xyz())), "--scene", str(ROOT / "scenes/condition1.yaml"),
        "--rate", "50", "--seed", "7", "--max-time", "20", "--out", str(out),
    ])  # fmt: skip
    assert result.exit_code == 0, result.output
    recorded = yaml.safe_load((out / "scene.yaml").read_text())
    assert recorded["seed"] == 7 and recorded["max_time"] == 20
    summary = json.loads((out / "summary.json").read_text())
    assert summary["seed"] == 7 and summary["max_time_s"] == 20
