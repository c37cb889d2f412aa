"""trees/spread_any_cloth.xml on generated scenes: the issue's numbers, per difficulty and robot.

    python benchmarks/bench_spread_any_cloth.py [--scenes 30] [--seed 0] [--workers 1]
        [--timeout 900] [--features camera] [--out sweeps/spread_any_cloth] [--report-only]

For each difficulty (normal, hard) it runs `clothbt sweep trees/spread_any_cloth.xml
--random N --difficulty D --seed S --robot robots/a1_gluon.yaml --robot
robots/husky_xarm6.yaml` into OUT/D (a sweep resumes: run it again after an interruption),
then reads every run's summary.json and prints, per difficulty and robot:

- success: the issue's criterion, by ground truth: every feature within the scene's
  tolerance and coverage >= 0.95 (whatever the tree's status); and how often the tree
  itself ended SUCCESS;
- median and p90 of the simulated time (all runs), grasps per run, distinct standing
  positions (stops more than 0.1 m or 10 degrees apart) per run;
- the failure reasons of the rest (the "nothing more can be done" event, a timeout, or
  the ground truth that a SUCCESS did not meet);
- efficiency of the runs that succeeded: the end against the time the cloth first met the
  tolerance (ground truth), whose ratio the issue asks to be at most 1.2.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TREE = ROOT / "trees" / "spread_any_cloth.xml"
ROBOTS = (ROOT / "robots" / "a1_gluon.yaml", ROOT / "robots" / "husky_xarm6.yaml")
DIFFICULTIES = ("normal", "hard")
COVERAGE = 0.95


def sweep(out: Path, difficulty: str, args: argparse.Namespace) -> None:
    command = [
        sys.executable, "-m", "clothbt.cli", "sweep", str(TREE), "--random", str(args.scenes),
        "--difficulty", difficulty, "--seed", str(args.seed), "--features", args.features,
        "--workers", str(args.workers), "--timeout", str(args.timeout), "--out", str(out),
    ]  # fmt: skip
    for robot in ROBOTS:
        command += ["--robot", str(robot)]
    print("$", " ".join(command[2:]).replace(str(ROOT) + "/", ""), flush=True)
    subprocess.run(command, cwd=ROOT, check=False)


def reason(summary: dict) -> str:
    """Why a run did not meet the criterion, in a few words."""
    status = summary.get("status")
    if status == "SUCCESS":
        return (f"tree ended SUCCESS but worst feature {summary.get('max_feature_error_m'):.3f}"
                f" m, coverage {summary.get('coverage'):.3f}")  # fmt: skip
    for _, message in summary.get("events", []):
        if message.startswith("nothing more can be done"):
            text = message.split(": ", 1)[1]
            return text.split(" (")[0].split(" {")[0]
    return f"{status}: {(summary.get('error') or '').splitlines()[0][:80]}"


def succeeded(summary: dict) -> bool:
    tolerance = summary.get("tolerance_m", 0.03)
    worst = summary.get("max_feature_error_m")
    coverage = summary.get("coverage")
    if worst is None or coverage is None:
        return False
    return worst <= tolerance and coverage >= COVERAGE


def wilson(successes: int, runs: int, z: float = 1.96) -> tuple[float, float]:
    """95 % Wilson score interval of a success rate."""
    if runs == 0:
        return 0.0, 1.0
    p = successes / runs
    centre = (p + z * z / (2 * runs)) / (1 + z * z / runs)
    half = z * np.sqrt(p * (1 - p) / runs + z * z / (4 * runs * runs)) / (1 + z * z / runs)
    return float(centre - half), float(centre + half)


def report(out: Path) -> None:
    print("| difficulty | robot | runs | success (GT) | 95 % Wilson | tree SUCCESS "
          "| sim time median / p90 (s) | grasps per run | distinct stops per run |")  # fmt: skip
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    failures: dict[tuple[str, str], Counter] = {}
    efficiency: dict[tuple[str, str], list[tuple[float, float]]] = {}  # (end, to tolerance) s
    for difficulty in DIFFICULTIES:
        records = []
        results = out / difficulty / "results.jsonl"
        if not results.is_file():
            continue
        for line in results.read_text().splitlines():
            record = json.loads(line)
            path = out / difficulty / record["run_folder"] / "summary.json"
            summary = (
                json.loads(path.read_text())
                if path.is_file()
                else {
                    "status": record.get("status") or "ERROR",
                    "error": record.get("failure_reason") or record.get("error_kind") or "",
                }
            )  # a run the sweep stopped (its --timeout) may have written no summary
            records.append((record, summary))
        for robot in sorted({r["robot"] for r, _ in records}):
            mine = [(r, s) for r, s in records if r["robot"] == robot]
            ok = [succeeded(s) for _, s in mine]
            tree_ok = [s.get("status") == "SUCCESS" for _, s in mine]
            times = np.array([s.get("sim_time_s") or np.nan for _, s in mine], float)
            grasps = [s.get("grasp_attempts") or 0 for _, s in mine]
            stops = [s.get("distinct_standing_positions") or 0 for _, s in mine]
            name = Path(robot).stem
            low, high = wilson(sum(ok), len(mine))
            print(f"| {difficulty} | {name} | {len(mine)} | {sum(ok)}/{len(mine)} "
                  f"({100 * np.mean(ok):.0f} %) | {100 * low:.0f}-{100 * high:.0f} % | "
                  f"{sum(tree_ok)}/{len(mine)} | "
                  f"{np.nanmedian(times):.0f} / {np.nanpercentile(times, 90):.0f} | "
                  f"{np.mean(grasps):.1f} | {np.mean(stops):.1f} |")  # fmt: skip
            failures[(difficulty, name)] = Counter(
                reason(s) for (r, s), good in zip(mine, ok, strict=True) if not good
            )
            efficiency[(difficulty, name)] = [
                (s["sim_time_s"], s["time_to_tolerance_s"])
                for (_, s), good in zip(mine, ok, strict=True)
                if good and s.get("sim_time_s") and s.get("time_to_tolerance_s")
            ]
    for (difficulty, name), counts in failures.items():
        for why, count in counts.most_common():
            print(f"- {difficulty}, {name}: {count} x {why}")
    print_efficiency(efficiency)


def print_efficiency(efficiency: dict[tuple[str, str], list[tuple[float, float]]]) -> None:
    """The end against the time to tolerance, over the runs that succeeded."""
    print("\n| difficulty | robot | runs that succeeded | end / time to tolerance median / p90 "
          "| within 1.2x | end - time to tolerance median (s) |")  # fmt: skip
    print("|---|---|---:|---:|---:|---:|")
    for (difficulty, name), times in efficiency.items():
        if not times:
            continue
        end, to_tolerance = np.array(times).T
        ratio = end / to_tolerance
        print(f"| {difficulty} | {name} | {len(times)} | {np.median(ratio):.2f} / "
              f"{np.percentile(ratio, 90):.2f} | {int(np.sum(ratio <= 1.2))}/{len(times)} | "
              f"{np.median(end - to_tolerance):.1f} |")  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=30, help="generated scenes per difficulty")
    parser.add_argument("--seed", type=int, default=0, help="first scene seed")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=900.0, help="s of wall time per run")
    parser.add_argument("--features", default="camera", choices=("camera", "ground_truth"))
    parser.add_argument("--out", type=Path, default=ROOT / "sweeps" / "spread_any_cloth")
    parser.add_argument("--difficulty", choices=DIFFICULTIES, action="append",
                        help="only these (default both)")  # fmt: skip
    parser.add_argument("--report-only", action="store_true")
    args = parser.parse_args()
    if not args.report_only:
        for difficulty in args.difficulty or DIFFICULTIES:
            sweep(args.out / difficulty, difficulty, args)
    report(args.out)


if __name__ == "__main__":
    main()
