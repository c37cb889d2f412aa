"""What the grasp-anywhere planner's grasps achieved, by the way they drag the cloth.

    python benchmarks/bench_grasp_outcomes.py SWEEP_RESULTS.jsonl [...]

Reads every run of the given sweeps (`results.jsonl` of `clothbt sweep` or of
bench_spread_any_cloth.py) and, from each run's events, every grasp `ChooseGrasp` chose
("grasp ... from [stop pose], drag [...] ... (task cost C -> P m^2 predicted)"). A grasp is
a *pull* when its drag points towards the standing robot (within 60 degrees), a *push* when
it points away from it, else *sideways*. Per kind, per robot, it prints

- how the deformation control after it ended (its features within tolerance, every
  feature of the scene within it, held at the limit of the arm's reach, stagnated, other);
- the task cost change the follow model predicted (P - C), and the one realised: the task
  cost the next ChooseGrasp saw before it (C of the next grasp), for grasps followed by
  another with no unfolding pass in between.

The follow model's prior (`clothbt.control.spreading.FollowModel`) ranks the grasps; a
kind whose realised gain falls short of the predicted one is overrated by it.
"""

from __future__ import annotations

import argparse
import json
import math
import re
from collections import Counter, defaultdict
from pathlib import Path

# clothbt/nodes/choose_grasp.py writes it
GRASP = re.compile(
    r"^grasp .* at \[(?P<gx>[-\d.e]+), (?P<gy>[-\d.e]+)\] from \[(?P<bx>[-\d.e]+), "
    r"(?P<by>[-\d.e]+), [-\d.e]+\], drag \[(?P<dx>[-\d.e]+), (?P<dy>[-\d.e]+)\].*"
    r"\(task cost (?P<cost>[\d.e-]+) -> (?P<predicted>[\d.e-]+) m\^2 predicted\)"
)
OUTCOMES = (
    ("features within", "within tolerance"),  # the controlled ones
    ("every feature of the scene within", "cloth spread"),
    ("limit of the arm", "at reach limit"),
    ("stagnated", "stagnated"),
)
KINDS = ("pull", "sideways", "push")


def kind_of(match: re.Match[str]) -> str:
    """pull / sideways / push: the drag against the direction from the grasp to the robot."""
    gx, gy, bx, by, dx, dy = (float(match[k]) for k in ("gx", "gy", "bx", "by", "dx", "dy"))
    to_robot = (bx - gx, by - gy)
    norm = math.hypot(*to_robot) * math.hypot(dx, dy)
    cosine = (to_robot[0] * dx + to_robot[1] * dy) / max(norm, 1e-12)
    return "pull" if cosine > 0.5 else "push" if cosine < -0.5 else "sideways"


def run_folder(results: Path, row: dict) -> Path:
    folder = Path(row["run_folder"])
    return folder if folder.is_absolute() else results.parent / folder


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="+", type=Path, help="results.jsonl of a sweep")
    args = parser.parse_args()
    outcomes: dict[tuple[str, str], Counter[str]] = defaultdict(Counter)
    gains: dict[tuple[str, str], list[tuple[float, float]]] = defaultdict(list)
    runs = 0
    for results in args.results:
        for line in results.read_text().splitlines():
            row = json.loads(line)
            summary = json.loads((run_folder(results, row) / "summary.json").read_text())
            runs += 1
            robot = str(row.get("robot"))
            pending: tuple[str, float, float] | None = None  # kind, cost, predicted
            for _, message in summary.get("events", []):
                match = GRASP.match(message)
                if match:
                    if pending is not None:
                        key = (robot, pending[0])
                        gains[key].append((pending[2] - pending[1],
                                           float(match["cost"]) - pending[1]))  # fmt: skip
                    pending = (kind_of(match), float(match["cost"]), float(match["predicted"]))
                    continue
                if message.startswith("unfold:") and "folded under;" in message:
                    pending = None  # a pass changes the cost too: no pair across it
                elif (
                    pending is not None
                    and message.startswith("deformation control ")
                    and ("SUCCESS" in message or "FAILURE" in message)
                ):
                    label = next((name for key, name in OUTCOMES if key in message), "other")
                    outcomes[(robot, pending[0])][label] += 1
    print(f"{runs} runs of {len(args.results)} sweep(s)\n")
    labels = [name for _, name in OUTCOMES] + ["other"]
    print("| robot | drag | grasps | " + " | ".join(labels) + " | pairs | predicted "
          "cost change (m^2) | realised | realised / predicted |")  # fmt: skip
    print("|---|---|---:|" + "---:|" * len(labels) + "---:|---:|---:|---:|")
    for robot in sorted({robot for robot, _ in outcomes} | {robot for robot, _ in gains}):
        for kind in KINDS:
            counts, pairs = outcomes.get((robot, kind), Counter()), gains.get((robot, kind), [])
            total = sum(counts.values())
            if not total and not pairs:
                continue
            predicted = sum(p for p, _ in pairs) / len(pairs) if pairs else float("nan")
            realised = sum(r for _, r in pairs) / len(pairs) if pairs else float("nan")
            ratio = realised / predicted if pairs and predicted else float("nan")
            cells = " | ".join(str(counts.get(label, 0)) for label in labels)
            print(f"| {robot} | {kind} | {total} | {cells} | {len(pairs)} | {predicted:+.4f} | "
                  f"{realised:+.4f} | {ratio:.2f} |")  # fmt: skip


if __name__ == "__main__":
    main()
