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


def _start(tmp_path, sleep_ms: int, first_seed: int):
    """A sweep of 5 short runs (each sleeping `sleep_ms` in its tree) on 2 workers, in a
    session of its own; returns (command, process, out) once the first result is in."""
    tree = tmp_path / "wait.xml"
    tree.write_text(TREE.replace("<IsClothFlattened/>",
                                 f'<Sleep msec="{sleep_ms}"/><IsClothFlattened/>'))  # fmt: skip
    scenes = {f"s{i}": small_scene(first_seed + i) for i in range(5)}
    write_scenes(tmp_path / "scenes", scenes)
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
    return command, sweep, out


def _wait_for_a_run_in_its_tree(out, timeout: float = 120.0) -> None:
    """Until a run without a result has begun ticking its tree (its transitions.jsonl has
    a line). A fixed wait raced the next runs' set-up on a loaded CI machine: all of them
    were still building their worlds, finished in full, and none was left in flight."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        done = set(read_results(out))
        for folder in (out / "runs").iterdir():
            log = folder / "transitions.jsonl"
            if folder.name not in done and log.is_file() and log.stat().st_size > 0:
                return
        time.sleep(0.1)
    raise AssertionError(f"no run began its tree within {timeout:g} s")


def _output(sweep: subprocess.Popen, timeout: float) -> str:
    try:
        output, _ = sweep.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(sweep.pid, signal.SIGKILL)
        raise
    return output


def test_sigint_keeps_finished_results_and_the_same_command_resumes(tmp_path):
    command, sweep, out = _start(tmp_path, 3000, 30)  # runs of about 4 s simulated each
    os.killpg(sweep.pid, signal.SIGINT)  # the whole group, as Ctrl-C in a terminal
    output = _output(sweep, 120)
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
    assert len(done) == 5 and len((out / "results.jsonl").read_text().splitlines()) == 5
    for run_id, record in kept.items():  # not run again
        assert done[run_id]["timing"] == record["timing"]


def test_sigterm_stops_in_order_keeps_results_and_completes_every_folder(tmp_path):
    """SIGTERM to the sweep's process alone (kill, a batch scheduler): the runs in flight
    stop in order, each folder ends with its summary, finished results stay, exit 143."""
    command, sweep, out = _start(tmp_path, 6000, 40)
    _wait_for_a_run_in_its_tree(out)  # stopped before its tree, a run may just go on
    sweep.send_signal(signal.SIGTERM)  # the sweep's process only: its workers get nothing
    output = _output(sweep, 240)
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
