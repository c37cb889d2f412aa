"""IfThenElse: the first child is the condition, the second the 'then', the third the 'else'."""

from __future__ import annotations

from .._node import ControlNode
from .._status import FAILURE, RUNNING, SKIPPED, SUCCESS, NodeStatus


class IfThenElse(ControlNode):
    """Ticks the condition once, then the chosen branch until it completes.

    Without an 'else' child a failing condition makes the node FAILURE and, as in BT.CPP
    (if_then_else_node.cpp returns before resetChildren()), the condition keeps its FAILURE
    status: ticked again, a stateful condition returns FAILURE without running again, and
    its pre-conditions are not checked. The condition is not re-evaluated while the branch
    is RUNNING (see WhileDoElse for that). A SKIPPED condition makes the node SKIPPED
    (BT.CPP throws a logic_error there).
    """

    children_range = (2, 3)

    def __init__(self, name, config):
        super().__init__(name, config)
        self._branch = 0

    def tick(self) -> NodeStatus:
        children = self.children
        self.set_status(RUNNING)
        if self._branch == 0:
            condition = children[0].execute_tick()
            if condition is RUNNING:
                return RUNNING
            if condition is SUCCESS:
                self._branch = 1
            elif condition is FAILURE:
                if len(children) == 3:
                    self._branch = 2
                else:
                    return FAILURE
            else:
                self.reset_children()
                return SKIPPED
        status = children[self._branch].execute_tick()
        if status is RUNNING:
            return RUNNING
        self.reset_children()
        self._branch = 0
        return status

    def halt(self) -> None:
        self._branch = 0
        super().halt()
