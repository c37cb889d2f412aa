"""Sweep throughput: N short simulated runs as Ray tasks on W workers, against the same N
runs one after another in this process; and Ray's own cost per run.

    python benchmarks/bench_sweep.py [--runs 8] [--workers 2] [--max-time 10]

The runs: trees/deformation_control.xml on N variants of tests/e2e/scenes/small_condition.yaml
(the displacement drawn from a seed per run), ground-truth features, each stopped after
--max-time s of simulated time. Both sides call the same worker function (clothbt.sweep's
run_one: run folder, captured log, the run pipeline), the sequential side in this process.

Printed: wall time and throughput of each side, with and without starting Ray (a sweep
starts it once, however many runs it has), the speed-up, and per run: dispatch (Ray task
submitted -> task function running), set-up (function running -> first tick), and Ray's
overhead = (submitted -> first tick under Ray) - (start -> first tick of the same run
in-process). It also checks that both sides got the same numbers for every run.
"""

from __future__ import annotations

import argparse
import os
import secrets
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from clothbt.sweep._folders import MARKER  # noqa: E402
from clothbt.sweep._plan import plan_from_scene_files  # noqa: E402
from clothbt.sweep._ray_executor import execute_on_ray  # noqa: E402
from clothbt.sweep._ray_session import RaySession  # noqa: E402
from clothbt.sweep._record import DETERMINISTIC_FIELDS  # noqa: E402
from clothbt.sweep._worker import SweepJob, run_one  # noqa: E402

TREE = ROOT / "trees" / "deformation_control.xml"
BASE_SCENE = ROOT / "tests" / "e2e" / "scenes" / "small_condition.yaml"


def make_scenes(folder: Path, count: int, max_time: float) -> str:
    base = yaml.safe_load(BASE_SCENE.read_text())
    folder.mkdir(parents=True)
    for index in range(count):
        rng = np.random.default_rng(100 + index)
        scene = {**base, "max_time": max_time, "description": f"bench scene {index}"}
        move = [round(float(rng.uniform(0.04, 0.1)), 3), round(float(rng.uniform(0.08, 0.16)), 3)]
        scene["cloth"] = {
            **base["cloth"],
            "initial": [{**base["cloth"]["initial"][0], "move": move}],
        }
        (folder / f"bench{index}.yaml").write_text(yaml.safe_dump(scene, sort_keys=False))
    return str(folder / "*.yaml")


def job_for(out_dir: Path) -> SweepJob:
    out_dir.mkdir(parents=True)
    token = secrets.token_hex(8)
    (out_dir / MARKER).write_text(token)
    return SweepJob(
        tree_file=str(TREE),
        features="ground_truth",
        out_dir=str(out_dir),
        token=token,
        timeout_s=900,
    )


def median(values: list[float]) -> float:
    return statistics.median(values) if values else float("nan")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=8)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--max-time", type=float, default=10.0, help="s simulated per run")
    args = parser.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bench-sweep-"))
    pattern = make_scenes(work / "scenes", args.runs, args.max_time)
    runs, bad = plan_from_scene_files(
        [pattern],
        [ROOT / "robots" / "a1_gluon.yaml"],
        tree_file=TREE,
        features="ground_truth",
        sweep_seed=0,
    )
    assert not bad and len(runs) == args.runs
    print(f"load before: {os.getloadavg()[0]:.2f} (1 min), {os.cpu_count()} cores")

    job = job_for(work / "sequential")
    sequential = {}
    started = time.perf_counter()
    for spec in runs:
        sequential[spec.run_id] = run_one(spec, job)
    sequential_s = time.perf_counter() - started

    ray_records: dict[str, dict] = {}
    job = job_for(work / "ray")
    started = time.perf_counter()
    with RaySession(None, args.workers, work / "ray.log") as session:
        up = time.perf_counter()
        execute_on_ray(runs, job, session, lambda r: ray_records.__setitem__(r["run_id"], r))
        ran = time.perf_counter()
    ray_total_s = time.perf_counter() - started
    ray_runs_s = ran - up
    print(f"load after: {os.getloadavg()[0]:.2f}")

    same = all(
        sequential[k][f] == ray_records[k][f] for k in sequential for f in DETERMINISTIC_FIELDS
    )
    statuses = sorted(r["status"] for r in ray_records.values())
    dispatch, setup_ray, setup_seq, overhead, cpu_ray, cpu_seq = [], [], [], [], [], []
    for run_id, record in ray_records.items():
        timing, alone = record["timing"], sequential[run_id]["timing"]
        dispatch.append(timing["started"] - timing["submitted"])
        cpu_ray.append(timing["cpu_s"])
        cpu_seq.append(alone["cpu_s"])
        setup_ray.append(timing["first_tick"] - timing["started"])
        setup_seq.append(alone["first_tick"] - alone["started"])
        overhead.append(
            (timing["first_tick"] - timing["submitted"]) - (alone["first_tick"] - alone["started"])
        )
    first_per_worker = sorted(dispatch)[-min(args.workers, len(dispatch)) :]
    n = args.runs
    print(
        f"\n{n} runs of {args.max_time:g} s simulated ({', '.join(statuses)}); same numbers "
        f"in both: {'yes' if same else 'NO'}\n"
    )
    print("| side | wall s | runs/min | speed-up |\n| --- | --- | --- | --- |")
    print(
        f"| one after another, 1 process | {sequential_s:.1f} | "
        f"{60 * n / sequential_s:.2f} | 1.00 |"
    )
    print(
        f"| Ray, {args.workers} workers (Ray running) | {ray_runs_s:.1f} | "
        f"{60 * n / ray_runs_s:.2f} | {sequential_s / ray_runs_s:.2f} |"
    )
    print(
        f"| Ray, {args.workers} workers (with start/stop {ray_total_s - ray_runs_s:.1f} s) | "
        f"{ray_total_s:.1f} | {60 * n / ray_total_s:.2f} | {sequential_s / ray_total_s:.2f} |"
    )
    print("\nper run (median; max): seconds")
    print(
        f"  dispatch, submitted -> running      {median(dispatch):.3f}; {max(dispatch):.3f}"
        f"  (first task of each worker, warmed up when the session started: "
        f"{', '.join(f'{d:.2f}' for d in first_per_worker)})"
    )
    print(
        f"  set-up to first tick, Ray / alone   {median(setup_ray):.2f} / {median(setup_seq):.2f}"
    )
    print(f"  Ray overhead to first tick          {median(overhead):.3f}; {max(overhead):.3f}")
    print(f"  CPU time of the run, Ray / alone    {median(cpu_ray):.2f} / {median(cpu_seq):.2f}")


if __name__ == "__main__":
    main()
