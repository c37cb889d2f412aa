"""Inverter: SUCCESS becomes FAILURE and FAILURE becomes SUCCESS."""

from __future__ import annotations

from .._node import DecoratorNode
from .._status import FAILURE, RUNNING, SUCCESS, NodeStatus


class Inverter(DecoratorNode):
    def tick(self) -> NodeStatus:
        if self._observer is None:  # set_status(RUNNING) without the call
            self._status = RUNNING
        else:
            self.set_status(RUNNING)
        status = self.child.execute_tick()
        if status is SUCCESS:
            self.reset_child()
            return FAILURE
        if status is FAILURE:
            self.reset_child()
            return SUCCESS
        return status
