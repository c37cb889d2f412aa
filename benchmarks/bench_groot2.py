"""What the Groot2 publisher and the .btlog logger cost the tick loop: bench_bt.py's T2.

    python benchmarks/bench_groot2.py [--repeat 7]

T2 is bench_bt.py's balanced depth-4 fan-out-6 tree of Sequences (1,555 nodes), ticked
with tick_exactly_once() as bench_bt.py does, per node-tick. Rows: the bare tree; with a
Groot2Publisher serving (no client connected: the case issue 13 bounds at +5%); with a
Groot2 client connected (the tree is then observed); with a BtlogFileLogger. A second
bare tree shows how much two identical measurements differ. The configurations are
measured in turns (in a shuffled order each round), best of --repeat each, so that the
machine's other load spreads over all of them.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import random
import sys
import tempfile
import time
from pathlib import Path

import zmq

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_bt import factory, t2

from clothbt.bt import ManualClock
from clothbt.bt.loggers import BtlogFileLogger
from clothbt.groot2 import Groot2Publisher

PORT = 17667


def sample_ns(tree, nodes: int) -> float:
    tick = tree.tick_exactly_once
    ticks = max(200, 200_000 // nodes)
    gc.collect()  # what the previous configuration left behind is not this one's cost
    for _ in range(ticks // 10):
        tick()
    start = time.process_time_ns()
    for _ in range(ticks):
        tick()
    return (time.process_time_ns() - start) / (ticks * nodes)


@contextlib.contextmanager
def bare(tree):
    yield


@contextlib.contextmanager
def publisher_alone(tree):
    with Groot2Publisher(tree, PORT):
        time.sleep(0.05)  # the serving thread's start is not the steady cost measured
        yield


@contextlib.contextmanager
def publisher_with_client(tree):
    with Groot2Publisher(tree, PORT + 2) as publisher:
        context = zmq.Context()
        req = context.socket(zmq.REQ)
        req.connect(f"tcp://127.0.0.1:{PORT + 2}")
        while publisher.clients == 0:
            time.sleep(0.001)
        tree.tick_exactly_once()  # the observer attaches at the next tick
        try:
            yield
        finally:
            req.close(linger=0)
            context.term()


@contextlib.contextmanager
def btlog(tree):
    with tempfile.TemporaryDirectory() as folder, BtlogFileLogger(tree, Path(folder) / "t.btlog"):
        yield


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    xml, nodes = t2()
    rows = [
        ("T2 bare", bare),
        ("T2 bare, a second tree (the noise)", bare),
        ("T2 + Groot2Publisher, no client", publisher_alone),
        ("T2 + Groot2Publisher, client connected", publisher_with_client),
        ("T2 + BtlogFileLogger", btlog),
    ]
    # One tree for every configuration (a tree's memory layout alone moves the numbers by
    # up to 10 %), and a second one, bare, to show that.
    tree, other = (factory().create_tree_from_text(xml, clock=ManualClock()) for _ in "12")
    trees = {label: other if label.startswith("T2 bare, a second") else tree for label, _ in rows}
    best = {label: float("inf") for label, _ in rows}
    order = random.Random(0)
    for _ in range(args.repeat):
        for label, attach in order.sample(rows, len(rows)):
            with attach(trees[label]):
                best[label] = min(best[label], sample_ns(trees[label], nodes))
    base = best["T2 bare"]
    print(f"{'configuration (T2, 1,555 nodes)':<44} {'ns/node-tick':>12} {'vs bare':>9}")
    print("-" * 67)
    for label, _ in rows:
        print(f"{label:<44} {best[label]:>12.0f} {100 * (best[label] / base - 1):>+8.1f}%")


if __name__ == "__main__":
    main()
