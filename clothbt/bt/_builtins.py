"""Registration of every BehaviorTree.CPP 4 built-in node."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ._manifest import NodeManifest
from ._status import NodeType
from .actions import BUILTIN_ACTIONS
from .controls import BUILTIN_CONTROLS
from .decorators import BUILTIN_DECORATORS, SubTreeNode

if TYPE_CHECKING:
    from ._factory import BehaviorTreeFactory
    from ._node import TreeNode


def register_builtins(factory: BehaviorTreeFactory) -> None:
    node_classes: tuple[type[TreeNode], ...] = (*BUILTIN_CONTROLS, *BUILTIN_DECORATORS,
                                                *BUILTIN_ACTIONS)  # fmt: skip
    for node_class in node_classes:
        factory.register_node_type(node_class, origin="builtin")
    factory._add_manifest(
        NodeManifest("SubTree", NodeType.SUBTREE, {}, SubTreeNode,
                     "Instance of another BehaviorTree", "builtin", (0, 0), builtin=True)
    )  # fmt: skip
