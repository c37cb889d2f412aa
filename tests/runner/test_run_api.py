"""`clothbt.runner.run()`: one call for every backend; bad requests are RunSetupError."""

from __future__ import annotations

import json
import math
import sqlite3
from pathlib import Path

import pytest

from clothbt.runner import RunRequest, RunSetupError, TickProgress, run

from ._helpers import FOREVER, ROOT, plugin, tree_with, write

HELLO = ROOT / "trees" / "hello.xml"


class Recorder:
    """A ProgressSink that keeps what it was told."""

    def __init__(self) -> None:
        self.stages: list[str] = []
        self.updates: list[TickProgress] = []
        self.warnings: list[str] = []
        self.closed = 0

    def stage(self, message: str) -> None:
        self.stages.append(message)

    def warning(self, message: str) -> None:
        self.warnings.append(message)

    def update(self, state: TickProgress) -> None:
        self.updates.append(state)

    def close(self) -> None:
        self.closed += 1


def none_request(tree: Path, out: Path, **options) -> RunRequest:
    options.setdefault("clock", "sim")
    options.setdefault("backend", "none")
    return RunRequest(tree_file=tree, out_dir=out, **options)


def test_run_returns_the_outcome_and_its_folder(tmp_path):
    sink = Recorder()
    outcome = run(none_request(HELLO, tmp_path / "r"), progress=sink)
    assert outcome.status == "SUCCESS" and outcome.exit_code == 0
    assert outcome.folder == tmp_path / "r"
    summary = json.loads((outcome.folder / "summary.json").read_text())
    assert summary == outcome.summary | {} and summary["tree_id"] == "Hello"
    assert summary["status_meaning"] == "the root returned SUCCESS"
    assert sink.stages[0].startswith("loading the nodes") and sink.closed >= 1
    assert len(sink.updates) == outcome.ticks == summary["ticks"]
    assert sink.updates[-1].time_s == pytest.approx(summary["run_time_s"])


BAD_REQUESTS = [
    ({"seed": -1}, "--seed: must be between 0 and 4294967295 (got -1)"),
    ({"seed": 2**40}, "--seed: must be between 0 and"),
    ({"rate_hz": 1e-9}, "--rate: must be in [0.01, 10000] Hz (got 1e-09)"),
    ({"rate_hz": math.inf}, "--rate: must be a finite number (got inf)"),
    ({"max_time_s": math.nan}, "--max-time: must be a finite number (got nan)"),
    ({"max_time_s": 0.0}, "--max-time: must be in (0, 1e+06] s (got 0)"),
    ({"max_ticks": 0}, "--max-ticks: must be >= 1 (got 0)"),
    ({"dropout": 1.0}, "--dropout: must be in [0, 0.99] (got 1)"),
    ({"noise_m": -0.1}, "--noise: must be in [0, 1] m"),
    ({"tick_timeout_s": 0.0}, "--tick-timeout: must be in (0, 86400] s"),
    ({"clock": "cpu"}, "--clock: expected one of wall, sim (got 'cpu')"),
    ({"backend": "real"}, "--backend: expected one of sim, hardware, none (got 'real')"),
    ({"video": True}, "--video needs --backend sim (got --backend none)"),
    ({"tree_id": " "}, "--tree: the tree ID is empty"),
]


@pytest.mark.parametrize(
    ("options", "expected"), BAD_REQUESTS, ids=[str(o) for o, _ in BAD_REQUESTS]
)
def test_bad_requests_are_setup_errors_before_any_folder(tmp_path, options, expected):
    with pytest.raises(RunSetupError) as info:
        run(none_request(HELLO, tmp_path / "r", **options))
    assert expected in info.value.message
    assert info.value.folder is None and not (tmp_path / "r").exists()


def test_tree_id_picks_the_tree_and_an_unknown_one_says_so(tmp_path):
    tree = write(tmp_path / "two.xml", """
        <root BTCPP_format="4" main_tree_to_execute="A">
          <BehaviorTree ID="A"><AlwaysFailure/></BehaviorTree>
          <BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
        </root>
    """)  # fmt: skip
    assert run(none_request(tree, tmp_path / "a")).status == "FAILURE"
    chosen = run(none_request(tree, tmp_path / "b", tree_id="B"))
    assert chosen.status == "SUCCESS" and chosen.summary["tree_id"] == "B"
    with pytest.raises(RunSetupError) as info:
        run(none_request(tree, tmp_path / "c", tree_id="C"))
    assert "'C' is not registered (known: A, B)" in info.value.message
    assert "(--tree)" in info.value.message


def test_max_ticks_stops_a_tree_whose_tick_never_returns_by_itself(tmp_path):
    """Repeat(-1) of a synchronous child asks for an immediate re-tick forever: the runner
    counts each re-tick, so --max-ticks still stops it."""
    tree = tree_with(tmp_path, '<Repeat num_cycles="-1"><AlwaysSuccess/></Repeat>')
    outcome = run(none_request(tree, tmp_path / "r", max_ticks=50))
    assert outcome.status == "MAX_TICKS" and outcome.ticks == 50
    assert "--max-ticks 50" in outcome.error


def test_max_time_stops_any_backend(tmp_path):
    tree = write(tmp_path / "forever.xml", FOREVER)
    outcome = run(none_request(tree, tmp_path / "r", max_time_s=0.5, rate_hz=100))
    assert outcome.status == "TIMEOUT" and "--max-time 0.5 s" in outcome.error
    assert 50 <= outcome.ticks <= 52


def test_reusing_out_starts_clean(tmp_path):
    out = tmp_path / "r"
    run(none_request(HELLO, out))
    (out / "left_over.txt").write_text("from an earlier run")
    lines = len((out / "transitions.jsonl").read_text().splitlines())
    run(none_request(HELLO, out))
    assert not (out / "left_over.txt").exists()
    assert len((out / "transitions.jsonl").read_text().splitlines()) == lines
    rows = sqlite3.connect(out / "transitions.db").execute("SELECT COUNT(*) FROM transitions")
    assert rows.fetchone()[0] == lines


def test_a_folder_that_is_not_a_run_is_not_emptied(tmp_path):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "thesis.tex").write_text("precious")
    with pytest.raises(RunSetupError) as info:
        run(none_request(HELLO, out))
    assert "is not a clothbt run folder" in info.value.message
    assert (out / "thesis.tex").read_text() == "precious"


def test_a_node_raising_system_exit_is_an_error_with_its_path(tmp_path):
    plugins = plugin(tmp_path, """
        class Quit(SyncActionNode):
            def tick(self):
                raise SystemExit(3)
    """)  # fmt: skip
    tree = tree_with(tmp_path, '<Quit name="quitter"/>')
    outcome = run(none_request(tree, tmp_path / "r", plugin_dirs=(plugins,)))
    assert outcome.status == "ERROR" and outcome.exit_code == 1
    assert "T/Sequence/quitter raised SystemExit(3)" in outcome.error
    summary = json.loads((tmp_path / "r/summary.json").read_text())
    assert summary["status"] == "ERROR" and (tmp_path / "r/traceback.txt").is_file()


def test_a_plugin_exiting_at_import_is_a_setup_error(tmp_path):
    folder = tmp_path / "plugins"
    folder.mkdir()
    (folder / "bad.py").write_text("raise SystemExit('no')\n")
    with pytest.raises(RunSetupError) as info:
        run(none_request(HELLO, tmp_path / "r", plugin_dirs=(folder,)))
    assert "SystemExit" in info.value.message


def test_setup_failure_after_the_folder_exists_still_writes_the_summary(tmp_path):
    """A robot file whose hardware section names a missing adapter: found after the run
    folder was made, so the folder's summary says ERROR with the same message."""
    robot = ROOT / "robots" / "a1_gluon.yaml"  # has no hardware section
    request = RunRequest(tree_file=HELLO, backend="hardware", robot_file=robot,
                         scene_file=ROOT / "scenes" / "condition1.yaml",
                         out_dir=tmp_path / "r")  # fmt: skip
    with pytest.raises(RunSetupError) as info:
        run(request)
    assert info.value.folder == tmp_path / "r"
    summary = json.loads((tmp_path / "r/summary.json").read_text())
    assert summary["status"] == "ERROR" and summary["error"] == info.value.message
    assert "hardware" in summary["error"] and "docs/hardware-adapters.md" in summary["error"]
