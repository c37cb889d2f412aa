"""Repeat: tick a succeeding child up to `num_cycles` times."""

from __future__ import annotations

from .._node import DecoratorNode
from .._ports import InputPort
from .._status import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, NodeStatus


class Repeat(DecoratorNode):
    """FAILURE as soon as the child fails; SUCCESS after `num_cycles` successes (-1: forever).

    After each synchronous success it returns RUNNING and emits a wake-up, as BT.CPP does,
    so that the tree stays interruptible: tick_once completes, tick_exactly_once does not.
    """

    @classmethod
    def provided_ports(cls):
        return [
            InputPort("num_cycles", int, description="Repeat a successful child up to N times. "
                      "Use -1 to create an infinite loop."),
        ]  # fmt: skip

    def __init__(self, name, config):
        super().__init__(name, config)
        self._count = 0

    def tick(self) -> NodeStatus:
        cycles = self.get_input("num_cycles")
        loop = self._count < cycles or cycles == -1
        if self._observer is None:  # set_status(RUNNING) without the call
            self._status = RUNNING
        else:
            self.set_status(RUNNING)
        while loop:
            previous = self.child._status
            status = self.child.execute_tick()
            if status is SUCCESS:
                self._count += 1
                loop = self._count < cycles or cycles == -1
                self.reset_child()
                if previous is IDLE and loop:
                    self.emit_wake_up_signal()
                    return RUNNING
            elif status is FAILURE:
                self._count = 0
                self.reset_child()
                return FAILURE
            elif status is RUNNING:
                return RUNNING
            else:  # SKIPPED: skip too, keep the count; reset so it can be skipped again
                self.reset_child()  # (BT.CPP repeat_node.cpp; halts a child left RUNNING)
                return SKIPPED
        self._count = 0
        return SUCCESS

    def halt(self) -> None:
        self._count = 0
        super().halt()
