"""KeepRunningUntilFailure: RUNNING while the child succeeds; FAILURE when it fails.

A SKIPPED child leaves it RUNNING (BT.CPP keep_running_until_failure_node.h: the SKIPPED
case falls through to `return status()`, which tick() had just set to RUNNING); the child
is not reset then.
"""

from __future__ import annotations

from .._node import DecoratorNode
from .._status import FAILURE, RUNNING, SUCCESS, NodeStatus


class KeepRunningUntilFailure(DecoratorNode):
    def tick(self) -> NodeStatus:
        if self._observer is None:  # set_status(RUNNING) without the call
            self._status = RUNNING
        else:
            self.set_status(RUNNING)
        status = self.child.execute_tick()
        if status is FAILURE:
            self.reset_child()
            return FAILURE
        if status is SUCCESS:
            self.reset_child()
        return RUNNING
