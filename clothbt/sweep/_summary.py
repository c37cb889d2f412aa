"""DIR/summary.json and DIR/summary.md, from the records of the planned runs."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ._plan import BadScene
from ._stats import failure_counts, grouped, success_rate, time_stats


def summarize(
    records: Sequence[dict[str, Any]],
    *,
    planned: int,
    bad_scenes: Sequence[BadScene],
    tree: str,
    features: str,
    seed: int,
) -> dict[str, Any]:
    """Success overall, per difficulty and per robot (Wilson 95 % intervals), median and
    p90 of sim and wall time (all runs, and successful runs), failure reasons counted."""
    successes = [r for r in records if r.get("success")]
    return {
        "tree": tree,
        "features": features,
        "seed": seed,
        "planned_runs": planned,
        "finished_runs": len(records),
        "complete": len(records) == planned,
        "success": success_rate(records),
        "per_difficulty": {k: success_rate(v) for k, v in grouped(records, "difficulty").items()},
        "per_robot": {k: success_rate(v) for k, v in grouped(records, "robot").items()},
        "sim_time_s": time_stats(records, "sim_time_s"),
        "wall_time_s": time_stats(records, "wall_time_s"),
        "success_sim_time_s": time_stats(successes, "sim_time_s"),
        "success_wall_time_s": time_stats(successes, "wall_time_s"),
        "errors": sum(1 for r in records if r.get("status") == "ERROR"),
        "failure_reasons": failure_counts(records),
        "bad_scenes": [{"file": b.file, "error": b.message} for b in bad_scenes],
    }


def _rate(cell: dict[str, Any]) -> str:
    if not cell["runs"]:
        return "- (0 runs)"
    low, high = cell["wilson95"]
    return (
        f"{cell['successes']}/{cell['runs']} = {100 * cell['rate']:.0f} % "
        f"(95 % CI {100 * low:.0f}-{100 * high:.0f} %)"
    )


def _times(cell: dict[str, Any]) -> str:
    if not cell["n"]:
        return "-"
    return f"median {cell['median']:.1f} s, p90 {cell['p90']:.1f} s (n={cell['n']})"


def markdown(summary: dict[str, Any], plots: Sequence[Path]) -> str:
    lines = [
        f"# Sweep: {summary['tree']}",
        "",
        f"{summary['finished_runs']} of {summary['planned_runs']} runs finished"
        + ("" if summary["complete"] else " (incomplete: run the same command to resume)")
        + f"; features: {summary['features']}; sweep seed {summary['seed']}.",
        "",
        f"**Success: {_rate(summary['success'])}** (Wilson score interval)",
        "",
        "| group | success |",
        "| --- | --- |",
    ]
    for title, key in (("difficulty", "per_difficulty"), ("robot", "per_robot")):
        for name, cell in summary[key].items():
            if name == "-":  # scene files have no difficulty
                continue
            lines.append(f"| {title} {name} | {_rate(cell)} |")
    lines += [
        "",
        "| time | all runs | successful runs |",
        "| --- | --- | --- |",
        f"| sim | {_times(summary['sim_time_s'])} | {_times(summary['success_sim_time_s'])} |",
        f"| wall | {_times(summary['wall_time_s'])} | {_times(summary['success_wall_time_s'])} |",
        "",
    ]
    if summary["failure_reasons"]:
        lines += ["| runs | status | failure reason |", "| --- | --- | --- |"]
        for row in summary["failure_reasons"]:
            status = row["status"] + (f" ({row['error_kind']})" if row["error_kind"] else "")
            lines.append(f"| {row['count']} | {status} | {row['reason'].replace('|', '/')} |")
        lines.append("")
    if summary["bad_scenes"]:
        lines += ["Scenes that could not be loaded (not run):", ""]
        lines += [f"- {b['error'].splitlines()[0]}" for b in summary["bad_scenes"]] + [""]
    lines += [f"![{p.stem}]({p.name})" for p in plots]
    return "\n".join(lines).rstrip() + "\n"


def write_summary(out_dir: Path, summary: dict[str, Any], plots: Sequence[Path]) -> None:
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    (out_dir / "summary.md").write_text(markdown(summary, plots), encoding="utf-8")
