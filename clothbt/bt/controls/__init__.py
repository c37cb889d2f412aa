"""Built-in control nodes (one file each, as in BehaviorTree.CPP's src/controls)."""

from .._node import TreeNode
from .fallback import AsyncFallback, Fallback
from .if_then_else import IfThenElse
from .parallel import Parallel
from .parallel_all import ParallelAll
from .reactive_fallback import ReactiveFallback
from .reactive_sequence import ReactiveSequence
from .sequence import AsyncSequence, Sequence
from .sequence_with_memory import SequenceWithMemory
from .switch import SWITCH_NODES
from .try_catch import TryCatch
from .while_do_else import WhileDoElse

BUILTIN_CONTROLS: list[type[TreeNode]] = [
    Sequence, AsyncSequence, SequenceWithMemory, ReactiveSequence,
    Fallback, AsyncFallback, ReactiveFallback,
    Parallel, ParallelAll, IfThenElse, WhileDoElse, TryCatch, *SWITCH_NODES,
]  # fmt: skip

__all__ = ["BUILTIN_CONTROLS"]
