"""Precondition: tick the child only if the script `if` is true; otherwise return `else`."""

from __future__ import annotations

from .._node import DecoratorNode
from .._ports import InputPort
from .._status import FAILURE, SUCCESS, NodeStatus


class Precondition(DecoratorNode):
    """The condition is checked only until the child has started.

    As in BT.CPP (script_precondition.h), the "child started" flag is cleared only when the
    child completes: PreconditionNode does not override halt(), so after a halt the next
    tick goes straight to the child without checking `if` again.
    """

    @classmethod
    def provided_ports(cls):
        return [
            InputPort("if", str, script=True, description="Condition (a script) to check"),
            InputPort("else", NodeStatus, FAILURE, "Return status if condition is false"),
        ]

    def __init__(self, name, config):
        super().__init__(name, config)
        self._child_running = False
        self._env = None

    def tick(self) -> NodeStatus:
        else_status = self.get_input("else")
        if not self._child_running:
            if self._env is None:
                self._env = self.config.context.script_environment(self._blackboard)
            if not self.get_script("if").evaluate_condition(self._env):
                return else_status
            self._child_running = True
        status = self.child.execute_tick()
        if status is SUCCESS or status is FAILURE:
            self.reset_child()
            self._child_running = False
        return status
