"""One line of results.jsonl: what a run did, in the same fields whatever happened."""

from __future__ import annotations

import re
from typing import Any

from ._plan import RunSpec

# What a record holds besides the run's identity (the README lists them with their units).
OUTCOME_FIELDS = (
    "status",
    "success",
    "error_kind",
    "failure_reason",
    "initial_error_m",
    "final_error_m",
    "worst_feature_error_m",
    "coverage",
    "sim_time_s",
    "wall_time_s",
    "ticks",
    "stops",
    "grasps",
    "grasp_successes",
    "time_to_tolerance_s",
)

# The fields that must not depend on the number of workers or the order (determinism).
DETERMINISTIC_FIELDS = (
    "status",
    "success",
    "initial_error_m",
    "final_error_m",
    "worst_feature_error_m",
    "coverage",
    "sim_time_s",
    "ticks",
    "stops",
    "grasps",
    "grasp_successes",
    "seed",
)


def base_record(spec: RunSpec, features: str) -> dict[str, Any]:
    return {
        "run_id": spec.run_id,
        "scene": spec.scene,
        "robot": spec.robot,
        "seed": spec.seed,
        "difficulty": spec.difficulty,
        "scene_seed": spec.scene_seed,
        "features": features,
        **{name: None for name in OUTCOME_FIELDS},
        "params": dict(spec.params),
        "run_folder": f"runs/{spec.run_id}",
        "log": f"runs/{spec.run_id}/worker.log",
        "inputs": dict(spec.inputs),
    }


def failure_reason(status: str, error: str | None) -> str | None:
    if status == "SUCCESS":
        return None
    if error:
        return error.strip().splitlines()[0][:300]
    return f"the tree ended {status}"


def outcome_record(spec: RunSpec, features: str, summary: dict[str, Any]) -> dict[str, Any]:
    """The record of a run that finished (whatever its status) from its summary.json."""
    record = base_record(spec, features)
    status = str(summary.get("status", "ERROR"))
    record.update(
        {
            "status": status,
            "success": status == "SUCCESS",
            "error_kind": "run" if status == "ERROR" else None,
            "failure_reason": failure_reason(status, summary.get("error")),
            "initial_error_m": summary.get("initial_feature_error_m"),
            "final_error_m": summary.get("final_feature_error_m"),
            "worst_feature_error_m": summary.get("max_feature_error_m"),
            "coverage": summary.get("coverage"),
            "sim_time_s": summary.get("sim_time_s"),
            "wall_time_s": summary.get("wall_time_s"),
            "ticks": summary.get("ticks"),
            "stops": len(summary.get("standing_positions") or []),
            "grasps": summary.get("grasp_attempts"),
            "grasp_successes": summary.get("grasp_successes"),
            "time_to_tolerance_s": summary.get("time_to_tolerance_s"),
        }
    )
    return record


def error_record(spec: RunSpec, features: str, kind: str, reason: str) -> dict[str, Any]:
    """A run that produced no outcome: kind is setup | timeout | crash | error."""
    record = base_record(spec, features)
    record.update(status="ERROR", success=False, error_kind=kind, failure_reason=reason)
    return record


def reason_group(reason: str | None) -> str:
    """Failure reasons counted together when they differ only in their numbers."""
    if not reason:
        return "-"
    return re.sub(r"\d+(\.\d+)?", "N", reason)
