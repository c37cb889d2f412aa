"""What ReactiveSequence and ReactiveFallback share: re-tick every child from the first
one at every tick, so that earlier children (conditions) can interrupt a RUNNING later one.

`_decisive` stops the node (FAILURE for the sequence, SUCCESS for the fallback);
`_exhausted` is returned when every child was ticked without a decision.
"""

from __future__ import annotations

from typing import ClassVar

from .._errors import LogicError
from .._node import ControlNode, TreeNode
from .._status import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, NodeStatus


class ReactiveControl(ControlNode):
    _decisive: ClassVar[NodeStatus]
    _exhausted: ClassVar[NodeStatus]
    # As in BT.CPP, a second child returning RUNNING is tolerated unless this is set.
    throw_if_multiple_running: ClassVar[bool] = False

    def __init__(self, name, config):
        super().__init__(name, config)
        self._running_child = -1

    def tick(self) -> NodeStatus:
        if self._status is IDLE:
            self._running_child = -1
        if self._observer is None:
            self._status = RUNNING
        else:
            self.set_status(RUNNING)
        decisive = self._decisive
        go_on = self._exhausted
        all_skipped = True
        children = self.children
        for index, child in enumerate(children):
            if child._plain:  # child.execute_tick(), inlined (see TreeNode._plain)
                try:
                    status = child.tick()
                except Exception as exc:
                    child._raise_tick_error(exc)
                if status is go_on:
                    # Done for this tick: BT.CPP sets it SUCCESS, then halts it to IDLE
                    # before the tick ends (RUNNING sibling, decision, or the end). With
                    # no observer on a plain node, nothing sees the step between.
                    child._status = IDLE
                    all_skipped = False
                    continue
                if status is SUCCESS or status is FAILURE or (status is RUNNING and child._may_run):
                    child._status = status
                else:
                    status = child._unusual_status(status)
            else:
                status = child.execute_tick()
            if status is RUNNING:
                # Every other child is halted (reset), as BT.CPP's haltChild(i) for i != index.
                for other in children:
                    if other is not child and other._status is not IDLE:
                        if other._status is RUNNING or other._observer is not None:
                            _halt(other)
                        else:
                            other._status = IDLE
                if self._running_child == -1:
                    self._running_child = index
                elif self.throw_if_multiple_running and self._running_child != index:
                    raise LogicError(
                        f"{self.registration_id} '{self.path}': only a single child can "
                        "return RUNNING"
                    )
                return RUNNING
            if status is decisive:
                self.reset_children()
                return status
            if status is SKIPPED:
                if child._status is not IDLE:  # so that it can be skipped again
                    _halt(child)
            else:
                all_skipped = False
        self.reset_children()
        return SKIPPED if all_skipped else self._exhausted

    def halt(self) -> None:
        self._running_child = -1
        super().halt()


def _halt(child: TreeNode) -> None:
    """BT.CPP haltChild: haltNode() if RUNNING, then IDLE."""
    if child._status is RUNNING:
        child.halt_node()
    child.reset_status()
