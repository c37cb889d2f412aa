"""clothbt.bt: a BehaviorTree.CPP 4 compatible behavior-tree engine in Python.

Knows nothing about robots; importing it imports no robotics library.

    from clothbt.bt import BehaviorTreeFactory, NodeStatus, SyncActionNode, InputPort
"""

from ._blackboard import Blackboard, Entry
from ._clock import Clock, ManualClock, WallClock
from ._convert import register_string_converter
from ._errors import (
    BehaviorTreeError,
    BlackboardError,
    LogicError,
    NodeTickError,
    PortError,
    RegistrationError,
    ScriptError,
    ScriptRuntimeError,
    ScriptSyntaxError,
    TreeLoadError,
)
from ._factory import BehaviorTreeFactory
from ._limits import LoadLimits
from ._manifest import NodeManifest
from ._node import (
    ConditionNode,
    ControlNode,
    DecoratorNode,
    StatefulActionNode,
    SyncActionNode,
    TreeNode,
)
from ._ports import BidirectionalPort, InputPort, OutputPort, PortDirection, PortInfo
from ._status import NodeStatus, NodeType
from ._tree import Tree

__all__ = [
    "BehaviorTreeError", "BehaviorTreeFactory", "BidirectionalPort", "Blackboard",
    "BlackboardError", "Clock", "ConditionNode", "ControlNode", "DecoratorNode", "Entry",
    "InputPort", "LoadLimits", "LogicError", "ManualClock", "NodeManifest", "NodeStatus",
    "NodeTickError",
    "NodeType", "OutputPort", "PortDirection", "PortError", "PortInfo", "RegistrationError",
    "ScriptError", "ScriptRuntimeError", "ScriptSyntaxError", "StatefulActionNode",
    "SyncActionNode", "Tree", "TreeLoadError", "TreeNode", "WallClock",
    "register_string_converter",
]  # fmt: skip
