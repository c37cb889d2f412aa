"""What Sequence and Fallback share: tick children in order until one decides.

A Sequence stops at the first FAILURE and succeeds when all children succeeded; a Fallback
stops at the first SUCCESS and fails when all failed. `_decisive` is the status that stops
it, `_exhausted` what it returns when every child was ticked.
"""

from __future__ import annotations

from typing import ClassVar

from .._node import ControlNode
from .._status import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, NodeStatus


class OrderedControl(ControlNode):
    _decisive: ClassVar[NodeStatus]
    _exhausted: ClassVar[NodeStatus]
    # Per-instance state; class-level starting values keep construction cheap.
    _index = 0
    _skipped = 0

    def tick(self) -> NodeStatus:
        children = self.children
        # In a new activation, a plain child (TreeNode._plain: no observer, no conditions)
        # that moves on is set IDLE at once, instead of go_on now and IDLE when this node
        # completes later in the same tick: nothing can look at it in between. Only if a
        # later child returns RUNNING (the activation goes on after this tick) do those
        # children get their go_on status, as BT.CPP leaves it.
        lazy = self._status is IDLE
        if lazy:  # a new activation (_index is 0 then)
            index = skipped = 0
        else:
            index = self._index
            skipped = self._skipped
        if self._observer is None:
            self._status = RUNNING
        else:
            self.set_status(RUNNING)
        go_on = self._exhausted  # the status that moves on to the next child
        lazy_end = 0  # children[:lazy_end] were set IDLE at once
        for child in children[index:] if index else children:
            if child._plain:  # child.execute_tick(), inlined (see TreeNode._plain)
                try:
                    status = child.tick()
                except Exception as exc:
                    child._raise_tick_error(exc)
                if status is go_on:
                    child._status = IDLE if lazy else go_on
                    index += 1
                    continue
                if status is SUCCESS or status is FAILURE or (status is RUNNING and child._may_run):
                    child._status = status
                else:
                    status = child._unusual_status(status)
            else:
                status = child.execute_tick()
            if lazy:  # from this child on, statuses are kept until the end
                lazy = False
                lazy_end = index
            if status is not go_on:
                if status is RUNNING:
                    for done in children[:lazy_end]:
                        done._status = go_on
                    self._index = index
                    self._skipped = skipped
                    return RUNNING
                if status is SKIPPED:
                    skipped += 1
                else:  # decisive
                    self._index = 0
                    self.reset_children()
                    return status
            index += 1
        self._index = 0
        if not lazy:
            # reset_children(), inlined: every child completed, so none is RUNNING
            for child in children:
                if child._status is not IDLE:
                    if child._observer is None:
                        child._status = IDLE
                    else:
                        child.reset_status()
        return SKIPPED if skipped == len(children) else go_on

    def halt(self) -> None:
        self._index = 0
        self._skipped = 0
        super().halt()


class AsyncOrderedControl(OrderedControl):
    """BT.CPP's AsyncSequence / AsyncFallback: after a child that completed in this very
    tick, return RUNNING with a wake-up, so the tree can react between children."""

    def tick(self) -> NodeStatus:
        children = self.children
        count = len(children)
        decisive = self._decisive
        if self._status is IDLE:
            self._skipped = 0
        self.set_status(RUNNING)
        index = self._index
        while index < count:
            child = children[index]
            previous = child._status
            status = child.execute_tick()
            if status is RUNNING:
                self._index = index
                return RUNNING
            if status is decisive:
                self.reset_children()
                self._index = 0
                return status
            index += 1
            if status is SKIPPED:
                self._skipped += 1
            elif previous is IDLE and index < count:
                self._index = index
                self.emit_wake_up_signal()
                return RUNNING
        all_skipped = self._skipped == count
        self.reset_children()
        self._index = 0
        self._skipped = 0
        return SKIPPED if all_skipped else self._exhausted
