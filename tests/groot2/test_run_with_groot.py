"""`clothbt run`: transitions.btlog in every run folder, `--groot` serving Groot2 while the
tree runs, and a breakpoint that freezes the run's clock (the world does not step)."""

from __future__ import annotations

import json
import struct
import threading
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from clothbt.bt.loggers.btlog import read_btlog
from clothbt.cli import app
from clothbt.cli.run import with_groot_port
from clothbt.runner import RunRequest, RunSetupError, run

from ._client import _free
from ._reference import models_of, trees_of

REPO = Path(__file__).resolve().parents[2]
HELLO = REPO / "trees" / "hello.xml"
LOOP = """<root BTCPP_format="4" main_tree_to_execute="Loop">
  <BehaviorTree ID="Loop">
    <KeepRunningUntilFailure>
      <Sequence><AlwaysSuccess name="mark"/><Sleep msec="10"/></Sequence>
    </KeepRunningUntilFailure>
  </BehaviorTree>
</root>"""
STATUS_NAMES = {0: "IDLE", 1: "RUNNING", 2: "SUCCESS", 3: "FAILURE"}


def free_port() -> int:
    for port in range(21000 + (time.monotonic_ns() // 1000) % 20000, 62000, 7):
        if _free(port) and _free(port + 1):
            return port
    raise RuntimeError("no free port pair")


class Recorder:
    """A ProgressSink that keeps every tick's run time and when it arrived."""

    def __init__(self):
        self.ticks: list[tuple[int, float, float]] = []  # (ticks, run time s, wall s)
        self.warnings: list[str] = []
        self.stages: list[str] = []

    def stage(self, message):
        self.stages.append(message)

    def warning(self, message):
        self.warnings.append(message)

    def update(self, state):
        self.ticks.append((state.ticks, state.time_s, time.perf_counter()))

    def close(self):
        pass

    def paused(self) -> bool:
        return any("paused by a Groot2 breakpoint" in w for w in self.warnings)


def test_every_run_folder_has_a_btlog_timed_by_the_tree_clock(tmp_path):
    outcome = run(RunRequest(tree_file=HELLO, backend="none", clock="sim", rate_hz=20,
                             out_dir=tmp_path / "run"))  # fmt: skip
    assert outcome.status == "SUCCESS"
    xml, _, transitions = read_btlog(outcome.folder / "transitions.btlog")
    jsonl = [json.loads(line) for line in (outcome.folder / "transitions.jsonl").open()]
    assert [(uid, STATUS_NAMES[s]) for _, uid, s in transitions] == [
        (r["uid"], r["status"]) for r in jsonl if r["status"] != "SKIPPED"
    ]
    # ticks every 50 ms of simulated time: each transition happens at a multiple of it
    assert {t % 50_000 for t, _, _ in transitions} == {0}
    # the last transition (the root's reset) at the run's end, on the simulated clock
    assert transitions[-1][0] == round(outcome.summary["run_time_s"] * 1e6) > 300_000
    assert trees_of(xml)[0][:2] == ("BehaviorTree", {"ID": "Hello", "_fullpath": ""})
    assert "Sleep" in models_of(xml) and "Script" in models_of(xml)


def test_groot_flag_without_a_port_means_1667():
    assert with_groot_port(["run", "t.xml", "--groot"]) == ["run", "t.xml", "--groot", "1667"]
    assert with_groot_port(["run", "--groot", "t.xml"]) == ["run", "--groot", "1667", "t.xml"]
    assert with_groot_port(["run", "t.xml", "--groot", "1777"]) == [
        "run", "t.xml", "--groot", "1777"]  # fmt: skip
    assert with_groot_port(["run", "--groot-bind", "0.0.0.0"]) == ["run", "--groot-bind",
                                                                    "0.0.0.0"]  # fmt: skip


def test_cli_serves_groot_and_a_taken_port_is_exit_2(tmp_path):
    port = free_port()
    args = ["run", str(HELLO), "--backend", "none", "--clock", "sim", "--groot", str(port)]
    result = CliRunner().invoke(app, [*args, "--out", str(tmp_path / "a")])
    assert result.exit_code == 0, result.output
    assert f"serving Groot2 on 127.0.0.1:{port}" in result.output
    import zmq

    context = zmq.Context()
    blocker = context.socket(zmq.REP)
    blocker.bind(f"tcp://127.0.0.1:{port + 1}")
    try:
        result = CliRunner().invoke(app, ["run", str(HELLO), "--backend", "none", "--groot",
                                          str(port), "--out", str(tmp_path / "b")])  # fmt: skip
    finally:
        blocker.close()
        context.term()
    assert result.exit_code == 2
    assert f"--groot {port}: Groot2 publisher cannot listen on tcp://127.0.0.1:{port + 1}" in (
        result.output
    )
    assert json.loads((tmp_path / "b" / "summary.json").read_text())["status"] == "ERROR"


class RunEndedFirst(Exception):
    """The run finished before the test could pause it (its thread was not scheduled)."""


def hold_a_breakpoint(request: RunRequest, uid_of, hold_s: float) -> tuple:
    """Run `request` in a thread; pause it at the node `uid_of(xml)` for `hold_s`."""
    import zmq

    port = request.groot_port
    context = zmq.Context()
    req = context.socket(zmq.REQ)
    req.setsockopt(zmq.RCVTIMEO, 120_000)
    req.connect(f"tcp://127.0.0.1:{port}")
    recorder = Recorder()
    result = {}

    def go() -> None:
        try:
            result["outcome"] = run(request, progress=recorder)
        except BaseException as exc:
            result["error"] = exc

    worker = threading.Thread(target=go)
    worker.start()

    def ask(kind: str, body: bytes | None = None) -> list[bytes]:
        req.send_multipart([struct.pack("<BBI", 2, ord(kind), 1)] + ([body] if body else []))
        deadline = time.monotonic() + 120
        while not req.poll(50):  # a run that has ended answers nothing: don't wait for it
            if not worker.is_alive():
                raise RunEndedFirst(f"the run ended before answering {kind!r}: {result}")
            assert time.monotonic() < deadline, f"no answer to {kind!r} in 120 s"
        return req.recv_multipart()

    try:
        xml = ask("T")[1].decode()  # answered once the publisher is up
        uid = uid_of(xml)
        while len(recorder.ticks) < 3 and worker.is_alive():  # pause between two ticks
            time.sleep(0.001)
        hook = {"enabled": True, "uid": uid, "mode": 0, "once": False,
                "desired_status": "SKIPPED", "position": 0}  # fmt: skip
        ask("I", json.dumps(hook).encode())
        # (the PUB message is tested elsewhere: a SUB connecting now may miss it)
        deadline = time.monotonic() + 300
        while not recorder.paused() and worker.is_alive() and time.monotonic() < deadline:
            time.sleep(0.01)
        if not recorder.paused() and not worker.is_alive():
            raise RunEndedFirst(f"the run ended before reaching the breakpoint: {result}")
        assert recorder.paused(), f"the breakpoint was not reached in 300 s: {result}"
        paused_at = len(recorder.ticks)
        time.sleep(hold_s)
        assert len(recorder.ticks) == paused_at  # no tick while paused
        unlock = {"uid": uid, "desired_status": "SKIPPED", "position": 0,
                  "remove_when_done": True}  # fmt: skip
        ask("U", json.dumps(unlock).encode())
    finally:
        worker.join(600)
        req.close(linger=0)
        context.term()
    if "error" in result:
        raise result["error"]
    return result["outcome"], recorder


def _uid_of(name: str):
    def find(xml: str) -> int:
        import xml.etree.ElementTree as ET

        for element in ET.fromstring(xml).iter():
            if element.get("name") == name:
                return int(element.get("_uid"))
        raise AssertionError(f"no node named {name}")

    return find


def assert_clock_held(recorder: Recorder, hold_s: float) -> None:
    steps = [(b[1] - a[1], b[2] - a[2]) for a, b in zip(recorder.ticks, recorder.ticks[1:],
                                                         strict=False)]  # fmt: skip
    paused = [run_dt for run_dt, wall_dt in steps if wall_dt >= 0.8 * hold_s]
    others = [run_dt for run_dt, wall_dt in steps if wall_dt < 0.8 * hold_s]
    assert len(paused) == 1, "the pause shows as one long wall-clock gap between two ticks"
    # across the pause the run's clock moved by one tick period, as between any two ticks
    assert paused[0] <= max(others) + 1e-9


def test_a_breakpoint_freezes_the_run_clock_and_the_tick_watchdog(tmp_path):
    tree = tmp_path / "loop.xml"
    tree.write_text(LOOP)
    max_ticks = 5_000  # about 1 s of wall time: the test pauses it after its 3rd tick
    for _ in range(5):
        request = RunRequest(tree_file=tree, backend="none", clock="sim", rate_hz=100,
                             max_ticks=max_ticks, groot_port=free_port(), tick_timeout_s=0.3,
                             out_dir=tmp_path / "run")  # fmt: skip
        try:
            outcome, recorder = hold_a_breakpoint(request, _uid_of("mark"), hold_s=1.0)
            break
        except RunSetupError:  # the port was taken meanwhile: another one
            continue
        except RunEndedFirst:  # a loaded machine let the run finish first: a longer one
            max_ticks *= 4
    else:
        pytest.fail("no run could be paused in 5 attempts")
    # paused 1 s with --tick-timeout 0.3 s: the watchdog did not count the pause
    assert outcome.status == "MAX_TICKS", outcome.error
    assert_clock_held(recorder, 1.0)
    assert any("paused by a Groot2 breakpoint at Loop/" in w for w in recorder.warnings)


@pytest.mark.slow
def test_in_simulation_the_world_does_not_step_while_paused(tmp_path):
    request = RunRequest(tree_file=REPO / "trees" / "spread_cloth.xml", backend="sim",
                         features="ground_truth", max_ticks=12, groot_port=free_port(),
                         out_dir=tmp_path / "run")  # fmt: skip
    outcome, recorder = hold_a_breakpoint(request, lambda xml: 1, hold_s=1.5)
    assert outcome.status in ("MAX_TICKS", "SUCCESS", "FAILURE"), outcome.error
    assert_clock_held(recorder, 1.5)
    _, _, transitions = read_btlog(outcome.folder / "transitions.btlog")
    assert transitions  # the simulated run's replay


@pytest.mark.slow
def test_ctrl_c_stops_a_run_paused_at_a_breakpoint(tmp_path):
    import signal

    import zmq

    from tests.runner._helpers import CliProcess

    tree = tmp_path / "loop.xml"
    tree.write_text(LOOP)
    port = free_port()
    cli = CliProcess(["run", str(tree), "--backend", "none", "--groot", str(port), "--out",
                      str(tmp_path / "run")], cwd=tmp_path)  # fmt: skip
    context = zmq.Context()
    req = context.socket(zmq.REQ)
    req.setsockopt(zmq.RCVTIMEO, 60_000)
    req.connect(f"tcp://127.0.0.1:{port}")
    try:
        hook = {"enabled": True, "uid": 1, "mode": 0, "once": False,
                "desired_status": "SKIPPED", "position": 0}  # fmt: skip
        req.send_multipart([struct.pack("<BBI", 2, ord("I"), 1), json.dumps(hook).encode()])
        req.recv_multipart()
        cli.wait_for("paused by a Groot2 breakpoint at Loop/KeepRunningUntilFailure")
        cli.send(signal.SIGINT)
        code, _, stderr = cli.finish()
    finally:
        req.close(linger=0)
        context.term()
    assert code == 130, stderr
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["status"] == "INTERRUPTED"
    assert (tmp_path / "run" / "transitions.btlog").stat().st_size > 0
