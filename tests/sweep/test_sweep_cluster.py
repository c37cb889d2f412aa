"""`--address`: a sweep on an existing Ray cluster, as the README shows it: a head started
with `ray start --head` and a second node joining it (both on this machine, 1 CPU each)."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from clothbt.cli import app

from .conftest import PLUGINS, TREE, read_results, small_scene, write_scenes

pytestmark = pytest.mark.slow
RAY = str(Path(sys.executable).with_name("ray"))


def _free_port() -> int:
    with socket.socket() as probe:  # an ephemeral port: outside Ray's worker port range
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _start(args: list[str], log: Path) -> subprocess.Popen:
    # a loaded machine can take more than Ray's default 30 s to start a ray:// client server
    env = {
        **os.environ,
        "RAY_USAGE_STATS_ENABLED": "0",
        "RAY_CLIENT_SERVER_CHECK_CHANNEL_TIMEOUT_S": "180",
    }
    return subprocess.Popen(
        [RAY, "start", "--block", "--num-cpus", "1", *args],
        env=env,
        stdout=log.open("w"),
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )


def _stop(process: subprocess.Popen) -> None:
    """Stop the processes this test started (their own process group), nothing else."""
    if process.poll() is None:
        os.killpg(process.pid, signal.SIGTERM)
        with contextlib.suppress(subprocess.TimeoutExpired):
            process.wait(timeout=60)
    with contextlib.suppress(ProcessLookupError):  # raylet, gcs, workers left in the group
        os.killpg(process.pid, signal.SIGKILL)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """(address, ray:// address) of a 2-node cluster of 1 CPU each."""
    import ray

    if ray.is_initialized():  # another test's local Ray would serve `--address` instead
        ray.shutdown()
    base = tmp_path_factory.mktemp("cluster")
    port, client_port = _free_port(), _free_port()
    head = _start(
        [
            "--head",
            "--port",
            str(port),
            "--ray-client-server-port",
            str(client_port),
            "--include-dashboard",
            "false",
            "--temp-dir",
            str(base / "ray"),
        ],
        base / "head.log",
    )
    nodes = [head]
    try:
        _wait_for(lambda: _answers(port), 120, base / "head.log")
        nodes.append(_start(["--address", f"127.0.0.1:{port}"], base / "node.log"))
        _wait_for(
            lambda: "started" in (base / "node.log").read_text().lower(), 120, base / "node.log"
        )
        time.sleep(2)
        yield f"127.0.0.1:{port}", f"ray://127.0.0.1:{client_port}"
    finally:
        for process in reversed(nodes):
            _stop(process)


def _answers(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=1).close()
    except OSError:
        return False
    return True


def _wait_for(condition, seconds: float, log: Path) -> None:
    deadline = time.monotonic() + seconds
    while not condition():
        assert time.monotonic() < deadline, log.read_text()[-2000:]
        time.sleep(0.5)


def _sweep(tmp_path: Path, address: str, count: int):
    tree = tmp_path / "check.xml"
    tree.write_text(TREE)
    write_scenes(tmp_path / "scenes", {f"c{i}": small_scene(50 + i) for i in range(count)})
    out = tmp_path / "out"
    result = CliRunner().invoke(
        app,
        [
            "sweep",
            str(tree),
            "--scenes",
            str(tmp_path / "scenes" / "*.yaml"),
            "--features",
            "ground_truth",
            "--plugins",
            str(PLUGINS),
            "--address",
            address,
            "--out",
            str(out),
        ],
    )
    return out, result


def test_sweep_on_a_two_node_cluster_found_by_address_auto(cluster, tmp_path, monkeypatch):
    address, _ = cluster
    monkeypatch.setenv("RAY_ADDRESS", address)  # what `ray start --head` leaves for "auto"
    out, result = _sweep(tmp_path, "auto", 2)
    assert result.exit_code == 0, result.output
    assert "on the Ray cluster at auto, 2 at a time" in result.output
    records = read_results(out)
    assert [r["status"] for r in records.values()] == ["SUCCESS", "SUCCESS"]
    assert len({r["timing"]["node"] for r in records.values()}) == 2  # one run on each node


def test_sweep_through_the_ray_client(cluster, tmp_path):
    _, client = cluster
    out, result = _sweep(tmp_path, client, 1)
    assert result.exit_code == 0, result.output
    assert read_results(out)["c0__a1_gluon"]["status"] == "SUCCESS"


def test_an_address_where_nothing_answers_fails_in_seconds(tmp_path):
    started = time.monotonic()
    _out, result = _sweep(tmp_path, f"127.0.0.1:{_free_port()}", 1)
    assert result.exit_code == 2
    assert "nothing answers at 127.0.0.1" in result.output and "ray start --head" in result.output
    assert time.monotonic() - started < 30
