"""Load limits: what a tree file may ask of the loader before it is refused.

A tree file is input from anyone. These bounds turn every hostile file (a SubTree chain
thousands deep, SubTrees that multiply into millions of nodes, an <include> of /dev/zero,
a script that doubles a string until memory runs out) into a clear error at once. The
defaults are far above what a hand-written or Groot2 tree needs; a factory takes its own
(`BehaviorTreeFactory(limits=LoadLimits(max_nodes=...))`).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class LoadLimits:
    # Bytes of one tree file (the file given and each <include>d one). Only regular files
    # are read: devices (/dev/zero), FIFOs, sockets and folders are refused.
    max_file_bytes: int = 4 * 1024 * 1024
    # <include> elements followed in one load, and how deeply they nest.
    max_includes: int = 256
    max_include_depth: int = 32
    # Whether an <include> may name a file outside the folder (and its subfolders) of
    # the tree file that was loaded (the CLI's --allow-include-outside).
    includes_outside_folder: bool = False
    # Nodes of the created tree, every SubTree expanded (checked before building), and
    # how deeply nodes nest, SubTree levels included.
    max_nodes: int = 200_000
    max_depth: int = 200


DEFAULT_LIMITS = LoadLimits()

# Bounds that hold in every factory (values, not files):
MAX_JSON_NESTING = 100  # brackets of a json:... port value
MAX_SCRIPT_STRING = 1_000_000  # characters of a string a script builds with '..' or '+'
MAX_MESSAGE = 2_000  # characters of an error message (longer ones are cut, marked)


def capped(message: str, limit: int = MAX_MESSAGE) -> str:
    """`message` in at most about `limit` characters: its start and its end (where the fix
    is), with the number of characters left out between them."""
    if len(message) <= limit:
        return message
    tail = limit // 4
    head = max(limit - tail - 40, 0)
    left_out = len(message) - head - tail
    return f"{message[:head]} [... {left_out} characters ...] {message[-tail:]}"


def shown(text: str, limit: int = 80) -> str:
    """`text` quoted for a message, shortened in the middle when long."""
    if len(text) <= limit:
        return f"'{text}'"
    half = limit // 2
    return f"'{text[:half]}...{text[-half // 2 :]}' ({len(text)} characters)"
