"""Behavior-tree engine speed: ns per node-tick for four trees, ms per 1,000-node load.

    python benchmarks/bench_bt.py [--repeat 5]

T1 a Sequence of 100 AlwaysSuccess; T2 a balanced depth-4 fan-out-6 tree of Sequences
(1,555 nodes); T3 a ReactiveSequence of 9 AlwaysSuccess and a leaf that stays RUNNING;
T4 a Sequence of 50 Script nodes `x := x + 1`. A node-tick is one call of a node's
execute_tick(); the time per tick of the root is divided by the number of nodes ticked.
Every row is the best of --repeat runs (other load on the machine only adds time). The
plain-Python floor is measured in the same run: a hand-written Sequence over 100 distinct
trivial functions, `if f() != 1: return 2`, per call; each row prints its ratio to it.
Reference on the same 2-core machine: BehaviorTree.CPP 4.10 150-175 ns (T1-T3), 455 ns
(T4), 1.2 ms per 1,000-node load; py_trees 2.6 4.3-6.1 us per node-tick.
"""

from __future__ import annotations

import argparse
import time

from clothbt.bt import BehaviorTreeFactory, ManualClock, NodeStatus, StatefulActionNode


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


def ns_per_node_tick(xml: str, nodes_per_tick: int, repeat: int) -> float:
    tree = factory().create_tree_from_text(xml, clock=ManualClock())
    tree.root_blackboard["x"] = 0
    tick = tree.tick_exactly_once
    ticks = max(200, 200_000 // nodes_per_tick)
    for _ in range(ticks // 10):
        tick()
    samples = []
    for _ in range(repeat):
        start = time.perf_counter_ns()
        for _ in range(ticks):
            tick()
        samples.append((time.perf_counter_ns() - start) / (ticks * nodes_per_tick))
    tree.halt_tree()
    return min(samples)


def floor_ns_per_call(repeat: int) -> float:
    """The plain-Python floor: a Sequence written by hand over 100 distinct trivial
    functions (`if f() != 1: return 2`), in ns per function call."""
    namespace: dict = {}
    exec("\n".join(f"def f{i}():\n    return 1" for i in range(100)), namespace)
    functions = [namespace[f"f{i}"] for i in range(100)]

    def sequence() -> int:
        for f in functions:
            if f() != 1:
                return 2
        return 1

    runs = 2000
    samples = []
    for _ in range(repeat):
        start = time.perf_counter_ns()
        for _ in range(runs):
            sequence()
        samples.append((time.perf_counter_ns() - start) / (runs * 100))
    return min(samples)


def load_ms_per_1000_nodes(repeat: int) -> float:
    """A Sequence of 100 Sequences of 9 AlwaysSuccess: 1,001 nodes."""
    group = "<Sequence>" + "<AlwaysSuccess/>" * 9 + "</Sequence>"
    xml = wrap("<Sequence>" + group * 100 + "</Sequence>")
    nodes = 1 + 100 * 10
    samples = []
    for _ in range(repeat):
        f = factory()
        start = time.perf_counter()
        f.create_tree_from_text(xml, clock=ManualClock())
        samples.append((time.perf_counter() - start) * 1000.0 * 1000 / nodes)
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
    floor = floor_ns_per_call(args.repeat)
    targets = {"T1": 5.0, "T2": 5.0, "T3": 5.0, "T4": 12.0}
    print(f"{'benchmark':<52} {'ns/node-tick':>12} {'x floor':>8} {'target':>7}")
    print("-" * 82)
    print(f"{'plain-Python floor (100 functions, per call)':<52} {floor:>12.0f} {1.0:>8.2f}")
    for label, xml, nodes in rows:
        ns = ns_per_node_tick(xml, nodes, args.repeat)
        target = targets[label[:2]]
        print(f"{label:<52} {ns:>12.0f} {ns / floor:>8.2f} {target:>6.0f}x")
    load = load_ms_per_1000_nodes(args.repeat)
    print(f"{'load a 1,000-node XML (ms per 1,000 nodes)':<52} {load:>12.2f} {'':>8} "
          f"{'1.5 ms':>7}")  # fmt: skip

if __name__ == "__main__":
    main()
