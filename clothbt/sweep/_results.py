"""DIR/results.jsonl: one line per finished run, appended (and flushed to disk) as each run
finishes, so an interrupted sweep keeps every result it had. Read back to resume."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from ._plan import RunSpec, SweepSetupError

INPUT_NAMES = {
    "tree_sha": "the tree file",
    "scene_sha": "the scene file",
    "robot_sha": "the robot file",
    "features": "--features",
    "seed": "the run's seed (--seed)",
}


class ResultsFile:
    def __init__(self, path: Path):
        self.path = path

    def read(self) -> dict[str, dict[str, Any]]:
        """Run id -> its last record. A line cut short by a kill is ignored (that run is
        done again)."""
        records: dict[str, dict[str, Any]] = {}
        if not self.path.is_file():
            return records
        for line in self.path.read_text(encoding="utf-8").splitlines():
            try:
                record = json.loads(line)
            except json.JSONDecodeError:
                continue
            if isinstance(record, dict) and "run_id" in record:
                records[record["run_id"]] = record
        return records

    def append(self, record: dict[str, Any]) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with self.path.open("a", encoding="utf-8") as stream:
            stream.write(json.dumps(record, sort_keys=False) + "\n")
            stream.flush()
            os.fsync(stream.fileno())

    def repair(self) -> None:
        """Drop a last line a kill cut short, so the next append starts on its own line."""
        if not self.path.is_file():
            return
        data = self.path.read_bytes()
        if data and not data.endswith(b"\n"):
            self.path.write_bytes(data[: data.rfind(b"\n") + 1])


def finished_runs(
    plan: list[RunSpec], records: dict[str, dict[str, Any]], results_path: Path
) -> dict[str, dict[str, Any]]:
    """The planned runs already in results.jsonl. A record made with other inputs (the tree,
    scene or robot file changed, other --features or --seed) is an error: mixing them would
    make the summary lie."""
    done = {}
    for spec in plan:
        record = records.get(spec.run_id)
        if record is None:
            continue
        old = record.get("inputs") or {}
        changed = [INPUT_NAMES.get(k, k) for k, v in spec.inputs.items() if old.get(k) != v]
        if changed:
            raise SweepSetupError(
                f"{results_path}: run {spec.run_id} was made with other inputs "
                f"({', '.join(changed)} changed); use another --out DIR, or delete "
                f"{results_path.parent} to start this sweep over"
            )
        done[spec.run_id] = record
    return done
