"""Replay of BehaviorTree.CPP 4.10's reference traces (shared/bt_traces/traces.jsonl).

Each line of the file is a tree and what BT.CPP 4.10.0 did with it, recorded with the
protocol of shared/bt_traces/README.md, which `replay()` follows exactly: a fresh factory
with the leaf `Step` registered; the root blackboard gets x = y = 0 (ints) after the tree
is created; up to 12 tick_exactly_once(), stopping after the first status that is not
RUNNING; the Step records and x, y; halt_tree(); the records and x, y again.

Every tree on which BT.CPP did not throw must give identical ticks, leaves, bb, after_halt
and bb_after_halt. Trees on which BT.CPP threw (IfThenElse or WhileDoElse over a SKIPPED
child, an int entry assigned a double by a script) are left out of the count: clothbt
keeps its documented choice there.

The file lives beside the repository (CI clones the repository next to `shared`).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from clothbt.bt import (
    BehaviorTreeFactory,
    InputPort,
    ManualClock,
    NodeStatus,
    OutputPort,
    StatefulActionNode,
)

TRACES = Path(__file__).resolve().parents[2].parent / "shared" / "bt_traces" / "traces.jsonl"
COMPARED = ("ticks", "leaves", "bb", "after_halt", "bb_after_halt")
TOKENS = {"R": NodeStatus.RUNNING, "S": NodeStatus.SUCCESS, "F": NodeStatus.FAILURE}


def step_class(records: dict[str, list[int]]) -> type[StatefulActionNode]:
    """The traces' `Step` leaf; `records[name]` is [tick record, halt record]."""

    class Step(StatefulActionNode):
        @classmethod
        def provided_ports(cls):
            return [
                InputPort("seq", str, description="R, S, F tokens separated by ;"),
                OutputPort("count", int, description="calls of onStart/onRunning so far"),
            ]

        def __init__(self, name, config):
            super().__init__(name, config)
            self.calls = 0  # never reset by a halt
            records.setdefault(name, [0, 0])

        def _next(self) -> NodeStatus:
            tokens = self.get_input("seq").split(";")
            token = tokens[self.calls % len(tokens)]
            self.calls += 1
            records[self.name][0] += 1
            self.set_output("count", self.calls)
            return TOKENS[token.strip()]

        def on_start(self) -> NodeStatus:
            return self._next()

        def on_running(self) -> NodeStatus:
            return self._next()

        def on_halted(self) -> None:
            records[self.name][1] += 1

    return Step


def _as_double(value: Any) -> str | None:
    if value is None:
        return None
    try:
        return f"{float(value):.6g}"
    except (TypeError, ValueError):
        return str(value)


def replay(xml: str) -> dict[str, Any]:
    """What clothbt does with `xml`, in the traces' fields."""
    records: dict[str, list[int]] = {}
    factory = BehaviorTreeFactory()
    factory.register_node_type(step_class(records), "Step")
    out: dict[str, Any] = {"load_error": None, "ticks": [], "error": None}
    try:
        tree = factory.create_tree_from_text(xml, clock=ManualClock())
    except Exception as exc:  # reported, not raised: the summary names every tree
        out["load_error"] = str(exc)
        return out
    board = tree.root_blackboard
    board["x"] = 0
    board["y"] = 0

    def snapshot() -> tuple[dict[str, list[int]], dict[str, str | None]]:
        leaves = {name: list(record) for name, record in records.items()}
        return leaves, {key: _as_double(board.get(key)) for key in ("x", "y")}

    for tick in range(1, 13):
        try:
            status = tree.tick_exactly_once()
        except Exception as exc:
            out["error"] = f"tick {tick}: {exc}"
            break
        out["ticks"].append(status.name)
        if status is not NodeStatus.RUNNING:
            break
    out["leaves"], out["bb"] = snapshot()
    try:
        tree.halt_tree()
    except Exception as exc:
        out["halt_error"] = str(exc)
    out["after_halt"], out["bb_after_halt"] = snapshot()
    return out


def differences(reference: dict[str, Any], ours: dict[str, Any]) -> list[str]:
    if ours["load_error"] or ours["error"]:
        return [f"clothbt raised: {ours['load_error'] or ours['error']}"]
    return [
        f"{field}: BT.CPP {reference[field]} clothbt {ours.get(field)}"
        for field in COMPARED
        if reference[field] != ours.get(field)
    ]


@pytest.fixture(scope="module")
def traces() -> list[dict[str, Any]]:
    if not TRACES.is_file():
        pytest.skip(f"the BT.CPP reference traces are not there: {TRACES} (clone the "
                    "repository beside `shared`)")  # fmt: skip
    with TRACES.open(encoding="utf-8") as lines:
        return [json.loads(line) for line in lines if line.strip()]


def test_every_tree_behaves_as_in_bt_cpp(traces):
    compared = [t for t in traces if t["bt_cpp"]["load_error"] is None and not t["bt_cpp"]["error"]]
    mismatches = []
    for trace in compared:
        found = differences(trace["bt_cpp"], replay(trace["xml"]))
        if found:
            mismatches.append(f"{trace['id']}: " + "; ".join(found))
    summary = f"{len(compared) - len(mismatches)} identical of {len(compared)}"
    print(f"BT.CPP 4.10 traces: {summary} ({len(traces) - len(compared)} where BT.CPP threw)")
    assert not mismatches, summary + "\n" + "\n".join(mismatches[:10])
    assert len(compared) > 1500  # the whole file was read


def test_the_replay_sees_a_difference(traces):
    # The comparison can fail: a trace with its first tick status changed is reported.
    trace = next(t for t in traces if t["bt_cpp"]["ticks"] and not t["bt_cpp"]["error"])
    reference = dict(trace["bt_cpp"], ticks=["SKIPPED"])
    assert differences(reference, replay(trace["xml"]))[0].startswith("ticks: BT.CPP")
