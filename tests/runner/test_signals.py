"""Ctrl-C (SIGINT) and SIGTERM sent to a real `clothbt run` process, at start-up and in
the middle of a run: an orderly stop, a complete run folder, every transition committed."""

from __future__ import annotations

import json
import signal
import sqlite3
import time

import pytest

from clothbt.runner import RunRequest, run

from ._helpers import FOREVER, ROOT, SMALL_SCENE, CliProcess, write

EXIT_CODES = {signal.SIGINT: 130, signal.SIGTERM: 143}
NAMES = {signal.SIGINT: "SIGINT", signal.SIGTERM: "SIGTERM"}


@pytest.mark.parametrize(
    "signum",
    [pytest.param(signal.SIGINT, marks=pytest.mark.slow), signal.SIGTERM],  # one in the fast loop
    ids=["SIGINT", "SIGTERM"],
)
def test_signal_during_start_up(tmp_path, signum):
    out = tmp_path / "run"
    cli = CliProcess(["run", str(ROOT / "trees/deformation_control.xml"), "--scene",
                      str(SMALL_SCENE), "--features", "ground_truth", "--out", str(out)],
                     cwd=tmp_path)  # fmt: skip
    cli.wait_for("building the simulated world")
    cli.send(signum)
    code, stdout, stderr = cli.finish()
    assert code == EXIT_CODES[signum], stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "INTERRUPTED" and summary["signal"] == NAMES[signum]
    assert summary["ticks"] == 0
    assert "during start-up (building the simulated world" in summary["error"]
    assert (out / "scene.yaml").is_file() and (out / "tree.xml").is_file()
    assert "Traceback" not in stderr and "INTERRUPTED" in stdout


@pytest.mark.parametrize(
    "signum",
    [signal.SIGINT, pytest.param(signal.SIGTERM, marks=pytest.mark.slow)],  # one in the fast loop
    ids=["SIGINT", "SIGTERM"],
)
def test_signal_mid_run_commits_every_transition(tmp_path, signum):
    tree = write(tmp_path / "forever.xml", FOREVER)
    out = tmp_path / "run"
    cli = CliProcess(["run", str(tree), "--backend", "none", "--rate", "200", "--out", str(out)],
                     cwd=tmp_path)  # fmt: skip
    cli.wait_for("t=")  # the first progress line: ticking
    time.sleep(0.5)
    cli.send(signum)
    code, _, stderr = cli.finish()
    assert code == EXIT_CODES[signum], stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "INTERRUPTED" and summary["signal"] == NAMES[signum]
    assert summary["ticks"] > 10 and "the tree was halted" in summary["error"]
    jsonl = (out / "transitions.jsonl").read_text().splitlines()
    rows = sqlite3.connect(out / "transitions.db").execute("SELECT COUNT(*) FROM transitions")
    assert rows.fetchone()[0] == len(jsonl) > 2 * summary["ticks"]
    assert json.loads(jsonl[-1])["status"] == "IDLE"  # halted: the root went back to IDLE
    assert "Traceback" not in stderr


def test_ctrl_c_while_drawing_the_plots(tmp_path, monkeypatch):
    """The run is over and recorded; an interrupt while plotting leaves summary.json
    complete, says the plots were interrupted, and exits 130."""
    import os

    import clothbt.runner._plots as plots
    from tests.hardware.test_hardware_backend import TREE, robot_file, targets_xyz

    def interrupted_plot(folder):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)
        raise AssertionError("the interrupt did not arrive")

    monkeypatch.setattr(plots, "plot_run", interrupted_plot)
    tree = write(tmp_path / "t.xml", TREE)
    request = RunRequest(tree_file=tree, backend="hardware",
                         robot_file=robot_file(tmp_path, targets_xyz()),
                         scene_file=ROOT / "scenes/condition1.yaml", rate_hz=50,
                         out_dir=tmp_path / "run")  # fmt: skip
    started = time.monotonic()
    outcome = run(request)
    assert time.monotonic() - started < 5
    assert outcome.status == "SUCCESS" and outcome.exit_code == 130
    summary = json.loads((tmp_path / "run/summary.json").read_text())
    assert summary["status"] == "SUCCESS" and "interrupted while drawing" in summary["plots"]
