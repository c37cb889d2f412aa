"""RetryUntilSuccessful: tick a failing child again, up to `num_attempts` times."""

from __future__ import annotations

from .._node import DecoratorNode
from .._ports import InputPort
from .._status import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, NodeStatus


class RetryUntilSuccessful(DecoratorNode):
    """SUCCESS as soon as the child succeeds; FAILURE after `num_attempts` failures (-1: never).

    After each synchronous failure it returns RUNNING and emits a wake-up, as BT.CPP does.
    """

    @classmethod
    def provided_ports(cls):
        return [
            InputPort("num_attempts", int, description="Execute again a failing child up to N "
                      "times. Use -1 to create an infinite loop."),
        ]  # fmt: skip

    def __init__(self, name, config):
        super().__init__(name, config)
        self._tries = 0

    def tick(self) -> NodeStatus:
        attempts = self.get_input("num_attempts")
        loop = self._tries < attempts or attempts == -1
        if self._observer is None:  # set_status(RUNNING) without the call
            self._status = RUNNING
        else:
            self.set_status(RUNNING)
        while loop:
            previous = self.child._status
            status = self.child.execute_tick()
            if status is SUCCESS:
                self._tries = 0
                self.reset_child()
                return SUCCESS
            if status is FAILURE:
                self._tries += 1
                loop = self._tries < attempts or attempts == -1
                self.reset_child()
                if previous is IDLE and loop:
                    self.emit_wake_up_signal()
                    return RUNNING
            elif status is RUNNING:
                return RUNNING
            else:  # SKIPPED: reset so it can be skipped again (BT.CPP retry_node.cpp)
                self.reset_child()
                return SKIPPED
        self._tries = 0
        return FAILURE

    def halt(self) -> None:
        self._tries = 0
        super().halt()
