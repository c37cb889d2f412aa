"""Observers of a tree's execution, kept apart from the engine's logic (as py_trees does).

with SqliteLogger(tree, "run.db"), TreeObserver(tree) as stats:
    tree.tick_while_running()
"""

from .base import StatusChangeLogger
from .btlog import BtlogFileLogger
from .console import ConsoleLogger
from .jsonl import JsonlFileLogger
from .sqlite import SqliteLogger
from .statistics import NodeStatistics, TreeObserver

__all__ = [
    "BtlogFileLogger", "ConsoleLogger", "JsonlFileLogger", "NodeStatistics", "SqliteLogger",
    "StatusChangeLogger", "TreeObserver",
]  # fmt: skip
