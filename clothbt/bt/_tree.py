"""A created tree: its nodes, its root blackboard, its clock, and the tick loop."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager
from typing import TYPE_CHECKING

from ._errors import BehaviorTreeError
from ._status import FAILURE, IDLE, RUNNING, SUCCESS, NodeStatus

if TYPE_CHECKING:
    from ._blackboard import Blackboard
    from ._clock import Clock
    from ._config import TreeContext
    from ._manifest import NodeManifest
    from ._node import TreeNode

# callback(timestamp_s, node, previous_status, new_status)
TransitionCallback = Callable[[float, "TreeNode", NodeStatus, NodeStatus], None]
# callback(node, status_returned_by_this_tick)
TickCallback = Callable[["TreeNode", NodeStatus], None]


class Tree:
    def __init__(
        self, root: TreeNode, nodes: list[TreeNode], blackboard: Blackboard,
        context: TreeContext, tree_id: str,
    ):  # fmt: skip
        self.root = root
        self.nodes = nodes
        self.root_blackboard = blackboard
        self.tree_id = tree_id
        self._context = context
        self._subscribers: list[TransitionCallback] = []
        self._notification_guard: Callable[[], AbstractContextManager[object]] | None = None
        self._monitors: list[TickCallback] = []
        self._by_path: dict[str, TreeNode] | None = None  # built by the first find()
        # Every node model registered when the tree was created (the factory's).
        self.manifests: dict[str, NodeManifest] = {}

    @property
    def clock(self) -> Clock:
        return self._context.clock

    # -- ticking -----------------------------------------------------------------------
    def tick_exactly_once(self) -> NodeStatus:
        """Tick the root once, even if a node asked to be woken up again at once."""
        context = self._context
        context.wake_up = False
        context.next_deadline = None
        root = self.root
        status = root.execute_tick()
        if status is SUCCESS or status is FAILURE:
            root.reset_status()
        return status

    def tick_once(self) -> NodeStatus:
        """Tick the root; tick again at once while a node emits a wake-up signal."""
        return self._tick_root(re_tick=True, while_running=False, sleep_time=0.0)

    def tick_while_running(self, sleep_time: float = 0.01) -> NodeStatus:
        """Tick until the root completes, sleeping `sleep_time` s (on the clock) in between.

        A sleep is cut short when a node asked to be woken at an earlier time (Sleep, Delay,
        Timeout deadlines), so simulated time advances no further than needed.
        """
        return self._tick_root(re_tick=True, while_running=True, sleep_time=sleep_time)

    def _tick_root(self, re_tick: bool, while_running: bool, sleep_time: float) -> NodeStatus:
        context = self._context
        root = self.root
        status = IDLE
        while status is IDLE or (while_running and status is RUNNING):
            context.wake_up = False
            context.next_deadline = None
            status = root.execute_tick()
            while re_tick and status is RUNNING and context.wake_up:
                context.wake_up = False
                status = root.execute_tick()
            if status is SUCCESS or status is FAILURE:
                root.reset_status()
            if while_running and status is RUNNING:
                self._sleep(sleep_time)
        return status

    def _sleep(self, sleep_time: float) -> None:
        clock = self._context.clock
        deadline = self._context.next_deadline
        if deadline is not None:
            sleep_time = min(sleep_time, max(deadline - clock.now(), 0.0))
        clock.sleep(sleep_time)

    def halt_tree(self) -> None:
        """Halt the tree as BT.CPP's Tree::haltTree() does, then reset it to IDLE.

        The root is halted (which halts every RUNNING node below it, each once), then
        haltNode() is called on every node, depth first, "just in case": a node's halt()
        finds nothing left to interrupt, but its _onHalted script runs again, whatever
        the node's status (the root's twice). StatefulActionNode.on_halted() still runs
        only for a node that was RUNNING.
        """
        self.root.halt_node()
        for node in self.nodes:
            node.halt_node()
        self.root.reset_status()

    # -- lookup ------------------------------------------------------------------------
    def find(self, name_or_path: str) -> TreeNode:
        """The node with this path, or the only node with this name."""
        if self._by_path is None:
            self._by_path = {node.path: node for node in self.nodes}
        node = self._by_path.get(name_or_path)
        if node is not None:
            return node
        matches = self.find_all(name_or_path)
        if len(matches) == 1:
            return matches[0]
        if not matches:
            raise BehaviorTreeError(f"no node named or at path '{name_or_path}' in the tree")
        paths = ", ".join(n.path for n in matches)
        raise BehaviorTreeError(f"{len(matches)} nodes are named '{name_or_path}': {paths}")

    def find_all(self, name: str) -> list[TreeNode]:
        return [node for node in self.nodes if node.name == name]

    def __iter__(self) -> Iterator[TreeNode]:
        return iter(self.nodes)

    # -- observers ---------------------------------------------------------------------
    def subscribe(self, callback: TransitionCallback) -> Callable[[], None]:
        """Call `callback(t, node, prev, new)` on every status transition. Returns an
        unsubscribe function. With no subscriber, ticking does no observer work at all."""
        return self._add(self._subscribers, callback)

    def set_notification_guard(
        self, guard: Callable[[], AbstractContextManager[object]] | None
    ) -> None:
        """Enter `guard()` around each transition's calls to the subscribers, so that they
        all see it or none does (a runner defers its signal handling there: a Ctrl-C
        between two loggers left one a transition short)."""
        self._notification_guard = guard
        self._install_observers()

    def add_tick_monitor(self, callback: TickCallback) -> Callable[[], None]:
        """Call `callback(node, status)` after every tick of every node (statistics)."""
        return self._add(self._monitors, callback)

    def _add(self, registry: list, callback: Callable) -> Callable[[], None]:
        registry.append(callback)
        self._install_observers()

        def remove() -> None:
            if callback in registry:
                registry.remove(callback)
                self._install_observers()

        return remove

    def _install_observers(self) -> None:
        subscribers = tuple(self._subscribers)
        monitors = tuple(self._monitors)
        clock = self._context.clock
        observer = monitor = None
        guard = self._notification_guard
        if subscribers and guard is None:

            def observer(node: TreeNode, prev: NodeStatus, new: NodeStatus) -> None:
                now = clock.now()
                for callback in subscribers:
                    callback(now, node, prev, new)

        elif subscribers and guard is not None:
            enter = guard

            def observer(node: TreeNode, prev: NodeStatus, new: NodeStatus) -> None:
                with enter():
                    now = clock.now()
                    for callback in subscribers:
                        callback(now, node, prev, new)

        if monitors:

            def monitor(node: TreeNode, status: NodeStatus) -> None:
                for callback in monitors:
                    callback(node, status)

        for node in self.nodes:
            node._set_observers(observer, monitor)
