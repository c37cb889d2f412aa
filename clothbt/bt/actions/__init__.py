"""Built-in action nodes (one file each, as in BehaviorTree.CPP's actions)."""

from .._node import TreeNode
from .always import AlwaysFailure, AlwaysSuccess
from .script import Script
from .script_condition import ScriptCondition
from .set_blackboard import SetBlackboard
from .sleep import Sleep
from .unset_blackboard import UnsetBlackboard
from .was_entry_updated import WasEntryUpdated

BUILTIN_ACTIONS: list[type[TreeNode]] = [
    AlwaysSuccess, AlwaysFailure, Script, ScriptCondition, SetBlackboard, UnsetBlackboard,
    Sleep, WasEntryUpdated,
]  # fmt: skip

__all__ = ["BUILTIN_ACTIONS"]
