"""Built-in decorator nodes (one file each, as in BehaviorTree.CPP's decorators)."""

from .._node import TreeNode
from .delay import Delay
from .entry_updated import SkipUnlessUpdated, WaitValueUpdate
from .force_failure import ForceFailure
from .force_success import ForceSuccess
from .inverter import Inverter
from .keep_running_until_failure import KeepRunningUntilFailure
from .loop import LOOP_NODES
from .precondition import Precondition
from .repeat import Repeat
from .retry import RetryUntilSuccessful
from .run_once import RunOnce
from .subtree import SubTreeNode
from .timeout import Timeout

BUILTIN_DECORATORS: list[type[TreeNode]] = [
    Inverter, ForceSuccess, ForceFailure, Repeat, RetryUntilSuccessful,
    KeepRunningUntilFailure, Timeout, Delay, RunOnce, Precondition,
    SkipUnlessUpdated, WaitValueUpdate, *LOOP_NODES,
]  # fmt: skip

__all__ = ["BUILTIN_DECORATORS", "SubTreeNode"]
