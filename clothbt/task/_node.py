"""The mixin that gives a node its TaskContext, with a clear error when there is none."""

from __future__ import annotations

from typing import cast

from ..bt import BehaviorTreeError, TreeNode
from ._context import TaskContext


class NoRobotError(BehaviorTreeError):
    """A robot node was ticked in a tree run without a robot backend."""


class TaskNode:
    """Mix into a clothbt.bt node class (first): `self.task` is the run's TaskContext::

        class GripperHolds(TaskNode, ConditionNode): ...

    Constructing the node needs no robot (so `clothbt validate` works anywhere); ticking
    it does.
    """

    @property
    def task(self) -> TaskContext:
        node = cast(TreeNode, self)  # the mixin sits on a clothbt.bt node class
        services = node.services
        if not isinstance(services, TaskContext):
            raise NoRobotError(
                f"node '{node.path}' ({node.registration_id}) drives a robot; run the tree "
                "with a robot backend: clothbt run TREE --backend sim (or hardware)"
            )
        return services
