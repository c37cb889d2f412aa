"""Behavior-tree engine speed: ns per node-tick for four trees, ms per 1,000-node load.

    python benchmarks/bench_bt.py [--repeat 5]

T1 a Sequence of 100 AlwaysSuccess; T2 a balanced depth-4 fan-out-6 tree of Sequences
(1,555 nodes); T3 a ReactiveSequence of 9 AlwaysSuccess and a leaf that stays RUNNING;
T4 a Sequence of 50 Script nodes `x := x + 1`. A node-tick is one call of a node's
execute_tick(); the time per tick of the root is divided by the number of nodes ticked.
Times are CPU time of the process; every row is the best of --repeat runs (other load on
the machine only adds time). The plain-Python floor is measured in the same run, between
the samples of each row: a hand-written Sequence over 100 distinct trivial functions,
`if f() != 1: return 2`, per call; a row's ratio is the median, over its samples, of the
sample over the floor measured just before and after it.
Reference on the same 2-core machine: BehaviorTree.CPP 4.10 150-175 ns (T1-T3), 455 ns
(T4), 1.2 ms per 1,000-node load; py_trees 2.6 4.3-6.1 us per node-tick.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

from clothbt.bt import BehaviorTreeFactory, ManualClock, NodeStatus, StatefulActionNode

# CPU time of this process: a shared machine's other jobs slow it less than wall time.
CLOCK = time.process_time_ns


class StayRunning(StatefulActionNode):
    def on_start(self) -> NodeStatus:
        return NodeStatus.RUNNING

    def on_running(self) -> NodeStatus:
        return NodeStatus.RUNNING


def wrap(body: str) -> str:
    return f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>'


def t1() -> tuple[str, int]:
    return wrap("<Sequence>" + "<AlwaysSuccess/>" * 100 + "</Sequence>"), 101


def balanced(depth: int, fan_out: int) -> str:
    if depth == 0:
        return "<AlwaysSuccess/>"
    return "<Sequence>" + balanced(depth - 1, fan_out) * fan_out + "</Sequence>"


def t2() -> tuple[str, int]:
    return wrap(balanced(4, 6)), sum(6**d for d in range(5))


def t3() -> tuple[str, int]:
    body = "<ReactiveSequence>" + "<AlwaysSuccess/>" * 9 + "<StayRunning/></ReactiveSequence>"
    return wrap(body), 11


def t4() -> tuple[str, int]:
    return wrap("<Sequence>" + '<Script code="x := x + 1"/>' * 50 + "</Sequence>"), 51


def factory() -> BehaviorTreeFactory:
    f = BehaviorTreeFactory()
    f.register_node_type(StayRunning)
    return f


def make_floor() -> Callable[[], float]:
    """The plain-Python floor: a Sequence written by hand over 100 distinct trivial
    functions (`if f() != 1: return 2`); returns a sampler of ns per function call."""
    namespace: dict = {}
    exec("\n".join(f"def f{i}():\n    return 1" for i in range(100)), namespace)
    functions = [namespace[f"f{i}"] for i in range(100)]

    def sequence() -> int:
        for f in functions:
            if f() != 1:
                return 2
        return 1

    def sample(runs: int = 2000) -> float:
        start = CLOCK()
        for _ in range(runs):
            sequence()
        return (CLOCK() - start) / (runs * 100)

    return sample


def ns_per_node_tick(
    xml: str, nodes_per_tick: int, repeat: int, floor: Callable[[], float]
) -> tuple[float, float]:
    """(best ns per node-tick, median ratio to the floor sampled just before and after)."""
    tree = factory().create_tree_from_text(xml, clock=ManualClock())
    tree.root_blackboard["x"] = 0
    tick = tree.tick_exactly_once
    ticks = max(200, 200_000 // nodes_per_tick)
    for _ in range(ticks // 10):
        tick()
    samples = []
    ratios = []
    before = floor()
    for _ in range(repeat):
        start = CLOCK()
        for _ in range(ticks):
            tick()
        ns = (CLOCK() - start) / (ticks * nodes_per_tick)
        after = floor()  # interleaved: a busy spell on the machine hits both
        samples.append(ns)
        ratios.append(ns / min(before, after))
        before = after
    tree.halt_tree()
    return min(samples), statistics.median(ratios)


def load_ms_per_1000_nodes(repeat: int) -> float:
    """A Sequence of 100 Sequences of 9 AlwaysSuccess: 1,001 nodes."""
    group = "<Sequence>" + "<AlwaysSuccess/>" * 9 + "</Sequence>"
    xml = wrap("<Sequence>" + group * 100 + "</Sequence>")
    nodes = 1 + 100 * 10
    samples = []
    for _ in range(repeat):
        f = factory()
        start = CLOCK()
        f.create_tree_from_text(xml, clock=ManualClock())
        samples.append((CLOCK() - start) / 1e6 * 1000 / nodes)
    return min(samples)  # best of N, as the tick rows: the machine's noise only adds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    rows = [
        ("T1 Sequence of 100 AlwaysSuccess", *t1()),
        ("T2 depth-4 fan-out-6 Sequences (1,555 nodes)", *t2()),
        ("T3 ReactiveSequence, 9 AlwaysSuccess + RUNNING leaf", *t3()),
        ("T4 Sequence of 50 Script `x := x + 1`", *t4()),
    ]
    floor = make_floor()
    targets = {"T1": 5.0, "T2": 5.0, "T3": 5.0, "T4": 12.0}
    best_floor = min(floor() for _ in range(args.repeat))
    print(f"{'benchmark':<52} {'ns/node-tick':>12} {'x floor':>8} {'target':>7}")
    print("-" * 82)
    print(f"{'plain-Python floor (100 functions, per call)':<52} {best_floor:>12.0f} {1.0:>8.2f}")
    for label, xml, nodes in rows:
        ns, ratio = ns_per_node_tick(xml, nodes, args.repeat, floor)
        target = targets[label[:2]]
        print(f"{label:<52} {ns:>12.0f} {ratio:>8.2f} {target:>6.0f}x")
    load = load_ms_per_1000_nodes(args.repeat)
    print(f"{'load a 1,000-node XML (ms per 1,000 nodes)':<52} {load:>12.2f} {'':>8} "
          f"{'1.5 ms':>7}")  # fmt: skip


if __name__ == "__main__":
    main()
