"""Ctrl-C must stop a sweep even when Ray swallows the KeyboardInterrupt: its core worker
checks for signals while the driver waits in `ray.wait`, catches the exception Python's
handler raised, and a wait that then ends by its timeout reports nothing. A fake Ray does
exactly that here, with a real SIGINT to this process."""

from __future__ import annotations

import contextlib
import signal
from types import SimpleNamespace
from typing import Any

import pytest
from ray.exceptions import TaskCancelledError

from clothbt.sweep._plan import RunSpec
from clothbt.sweep._ray_executor import execute_on_ray
from clothbt.sweep._stop_signals import StopSignals
from clothbt.sweep._worker import SweepJob


class _SwallowingRay:
    """Tasks that end at the wait after they were submitted, run0 with its result, the
    others cancelled if they were asked to stop; the first wait takes a SIGINT and
    swallows the KeyboardInterrupt, as Ray's `check_signals` does."""

    def __init__(self) -> None:
        self.submitted: list[str] = []
        self.cancelled: list[tuple[str, bool]] = []
        self.waits = 0

    def remote(self, **_: Any) -> Any:
        def make(function: Any) -> Any:
            return SimpleNamespace(remote=self._submit)

        return make

    def _submit(self, spec: RunSpec, job: SweepJob) -> str:
        self.submitted.append(spec.run_id)
        return spec.run_id

    def wait(self, refs: list[str], num_returns: int, timeout: float) -> tuple[list, list]:
        self.waits += 1
        if self.waits == 1:
            with contextlib.suppress(KeyboardInterrupt):  # what Ray's check_signals does
                signal.raise_signal(signal.SIGINT)
            return [], refs
        return refs[:num_returns], refs[num_returns:]

    def get(self, ref: str) -> dict[str, Any]:
        if ref != "run0" and (ref, False) in self.cancelled:
            raise TaskCancelledError()
        return {"run_id": ref, "status": "SUCCESS", "timing": {}}

    def cancel(self, ref: str, force: bool) -> None:
        self.cancelled.append((ref, force))


def _spec(run_id: str) -> RunSpec:
    return RunSpec(run_id, "s.yaml", "/s.yaml", "a1_gluon", "/a1_gluon.yaml", seed=0)


def _execute(ray: _SwallowingRay, stop: StopSignals | None, records: list) -> None:
    session = SimpleNamespace(ray=ray, capacity=2)
    job = SweepJob(tree_file="/t.xml", features="ground_truth", out_dir="/nowhere", token="")
    specs = [_spec(f"run{i}") for i in range(4)]
    execute_on_ray(specs, job, session, records.append, stop=stop)  # type: ignore[arg-type]


def test_a_swallowed_ctrl_c_stops_the_sweep_in_order_and_keeps_finished_runs():
    ray, records = _SwallowingRay(), []
    with StopSignals() as stop, pytest.raises(KeyboardInterrupt):
        _execute(ray, stop, records)
    assert stop.received == "SIGINT"
    assert ray.submitted == ["run0", "run1"]  # nothing new started after the Ctrl-C
    assert ray.cancelled[:2] == [("run0", False), ("run1", False)]  # asked to stop in order
    assert [r["run_id"] for r in records] == ["run0"]  # finished meanwhile: its result kept


def test_without_the_flag_the_swallowed_ctrl_c_is_lost():
    """Why the flag: with Python's own handler the same sweep runs to its end."""
    ray, records = _SwallowingRay(), []
    _execute(ray, None, records)
    assert len(records) == 4 and not ray.cancelled


def test_a_second_signal_while_stopping_is_ignored_and_handlers_are_restored():
    before = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
    with StopSignals() as stop:
        with pytest.raises(KeyboardInterrupt, match="SIGTERM"):
            signal.raise_signal(signal.SIGTERM)
        signal.raise_signal(signal.SIGINT)  # the orderly stop goes on
        assert stop.received == "SIGTERM"
    assert (signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)) == before
