"""Ctrl-C: SIGINT to the sweep's process group (what a terminal sends) keeps every
finished result, says how to resume, and the same command then does only the rest."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from .conftest import PLUGINS, TREE, read_results, small_scene, write_scenes

pytestmark = pytest.mark.slow


def test_sigint_keeps_finished_results_and_the_same_command_resumes(tmp_path):
    tree = tmp_path / "wait.xml"  # runs of about 4 s of simulated time each
    tree.write_text(TREE.replace("<IsClothFlattened/>", '<Sleep msec="3000"/><IsClothFlattened/>'))
    write_scenes(tmp_path / "scenes", {f"s{i}": small_scene(30 + i) for i in range(5)})
    out = tmp_path / "out"
    command = [
        sys.executable,
        "-m",
        "clothbt.cli",
        "sweep",
        str(tree),
        "--scenes",
        str(tmp_path / "scenes" / "*.yaml"),
        "--features",
        "ground_truth",
        "--plugins",
        str(PLUGINS),
        "--workers",
        "2",
        "--out",
        str(out),
    ]
    sweep = subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True
    )
    results = out / "results.jsonl"
    deadline = time.monotonic() + 240
    while not (results.is_file() and results.read_text().count("\n") >= 1):
        assert sweep.poll() is None, sweep.communicate()[0]
        assert time.monotonic() < deadline, "no run finished in 240 s"
        time.sleep(0.2)
    os.killpg(sweep.pid, signal.SIGINT)  # the whole group, as Ctrl-C in a terminal
    try:
        output, _ = sweep.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        os.killpg(sweep.pid, signal.SIGKILL)
        raise
    assert sweep.returncode == 130, output
    assert "interrupted:" in output and "to resume, run the same command again" in output
    assert "Traceback" not in output
    kept = read_results(out)  # every line whole JSON
    assert 1 <= len(kept) < 5
    for record in kept.values():  # finished runs only: none halted by the Ctrl-C
        assert record["status"] in ("SUCCESS", "FAILURE", "TIMEOUT"), record
        assert record["error_kind"] is None, record
    assert json.loads((out / "summary.json").read_text())["complete"] is False
    assert "incomplete" in (out / "summary.md").read_text()

    again = subprocess.run(command, capture_output=True, text=True, timeout=400)
    assert again.returncode == 0, again.stdout + again.stderr
    assert f"resuming: {len(kept)} of 5 runs already" in again.stdout
    done = read_results(out)
    assert len(done) == 5 and len(results.read_text().splitlines()) == 5
    for run_id, record in kept.items():  # not run again
        assert done[run_id]["timing"] == record["timing"]


def test_sigterm_stops_in_order_keeps_results_and_completes_every_folder(tmp_path):
    """SIGTERM to the sweep's process alone (kill, a batch scheduler): the runs in flight
    stop in order, each folder ends with its summary, finished results stay, exit 143."""
    tree = tmp_path / "wait.xml"
    tree.write_text(TREE.replace("<IsClothFlattened/>", '<Sleep msec="6000"/><IsClothFlattened/>'))
    write_scenes(tmp_path / "scenes", {f"s{i}": small_scene(40 + i) for i in range(5)})
    out = tmp_path / "out"
    command = [
        sys.executable, "-m", "clothbt.cli", "sweep", str(tree),
        "--scenes", str(tmp_path / "scenes" / "*.yaml"), "--features", "ground_truth",
        "--plugins", str(PLUGINS), "--workers", "2", "--out", str(out),
    ]  # fmt: skip
    sweep = subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True
    )
    results = out / "results.jsonl"
    deadline = time.monotonic() + 240
    while not (results.is_file() and results.read_text().count("\n") >= 1):
        assert sweep.poll() is None, sweep.communicate()[0]
        assert time.monotonic() < deadline, "no run finished in 240 s"
        time.sleep(0.2)
    time.sleep(1.5)  # the next runs are in their trees
    sweep.send_signal(signal.SIGTERM)  # the sweep's process only: its workers get nothing
    try:
        output, _ = sweep.communicate(timeout=240)
    except subprocess.TimeoutExpired:
        os.killpg(sweep.pid, signal.SIGKILL)
        raise
    assert sweep.returncode == 143, output
    assert "interrupted:" in output and "to resume, run the same command again" in output
    assert "Traceback" not in output and "SIGTERM received" not in output
    kept = read_results(out)
    assert 1 <= len(kept) < 5
    started = [f for f in (out / "runs").iterdir() if f.is_dir()]
    assert len(started) > len(kept)  # some were in flight
    for folder in started:  # every folder complete, the stopped ones not counted as results
        summary = json.loads((folder / "summary.json").read_text())
        if folder.name not in kept:
            assert summary["status"] in ("INTERRUPTED", "ERROR"), summary
    assert json.loads((out / "summary.json").read_text())["complete"] is False
    again = subprocess.run(command, capture_output=True, text=True, timeout=400)
    assert again.returncode == 0, again.stdout + again.stderr
    assert len(read_results(out)) == 5
