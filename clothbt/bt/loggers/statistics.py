"""TreeObserver: per-node counts of ticks, successes, failures, skips and transitions."""

from __future__ import annotations

from dataclasses import dataclass

from .._status import FAILURE, IDLE, SKIPPED, SUCCESS, NodeStatus


@dataclass
class NodeStatistics:
    tick_count: int = 0
    success_count: int = 0
    failure_count: int = 0
    skip_count: int = 0
    transitions_count: int = 0
    current_status: NodeStatus = IDLE
    last_result: NodeStatus = IDLE


class TreeObserver:
    """`statistics[path]` (or `by_uid[uid]`) gives a node's NodeStatistics."""

    def __init__(self, tree):
        self.tree = tree
        self.statistics: dict[str, NodeStatistics] = {n.path: NodeStatistics() for n in tree.nodes}
        self.by_uid = {n.uid: self.statistics[n.path] for n in tree.nodes}
        self._remove = [tree.add_tick_monitor(self._on_tick), tree.subscribe(self._on_transition)]

    def _on_tick(self, node, status: NodeStatus) -> None:
        stats = self.by_uid[node.uid]
        stats.tick_count += 1
        if status is SUCCESS:
            stats.success_count += 1
            stats.last_result = status
        elif status is FAILURE:
            stats.failure_count += 1
            stats.last_result = status
        elif status is SKIPPED:
            stats.skip_count += 1
            stats.last_result = status

    def _on_transition(self, timestamp, node, previous, status) -> None:
        stats = self.by_uid[node.uid]
        stats.transitions_count += 1
        stats.current_status = status

    def reset(self) -> None:
        for stats in self.statistics.values():
            stats.__dict__.update(NodeStatistics().__dict__)

    def close(self) -> None:
        for remove in self._remove:
            remove()

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()
