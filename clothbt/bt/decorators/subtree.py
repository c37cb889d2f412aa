"""SubTree: the node that stands for another BehaviorTree, with its own blackboard."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .._node import DecoratorNode
from .._status import FAILURE, RUNNING, SUCCESS, NodeStatus, NodeType

if TYPE_CHECKING:
    from .._blackboard import Blackboard


class SubTreeNode(DecoratorNode):
    """Its child is the root of the instantiated tree; `subtree_blackboard` is that tree's."""

    node_type = NodeType.SUBTREE
    # The called tree's blackboard, set by the builder with the node (None only before).
    subtree_blackboard: Blackboard
    children_range = (0, 0)  # in XML a SubTree has no children; the factory attaches the root

    def __init__(self, name, config):
        super().__init__(name, config)
        self.subtree_id = ""
        self.subtree_blackboard = None

    def tick(self) -> NodeStatus:
        if self._observer is None:  # set_status(RUNNING) without the call
            self._status = RUNNING
        else:
            self.set_status(RUNNING)
        status = self.child.execute_tick()
        if status is SUCCESS or status is FAILURE:
            self.reset_child()
        return status
