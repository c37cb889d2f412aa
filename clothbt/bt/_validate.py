"""`check_file`: every problem of a tree file, as creating its tree would find them.

The same code paths as `create_tree_from_file` run with a list collecting the problems
instead of raising at the first one, so the first problem reported is the error that
`clothbt run` (which creates the tree) stops with, and `clothbt validate` shows the rest.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from ._blackboard import Blackboard
from ._builder import TreeDefinition, _local_size
from ._clock import ManualClock
from ._config import TreeContext
from ._documents import DocumentLoader
from ._errors import TreeLoadError

if TYPE_CHECKING:
    from ._factory import BehaviorTreeFactory


def check_file(
    factory: BehaviorTreeFactory, path: Path, tree_id: str | None = None
) -> list[TreeLoadError]:
    """Every problem of `path`: its documents, the tree it runs (its main tree, or
    `tree_id`), then the file's other trees. The factory's trees are left unchanged."""
    saved = (dict(factory._trees), dict(factory._subtree_models), factory._main)
    problems: list[TreeLoadError] = []
    factory.clear_registered_behavior_trees()  # the file alone, as `run` loads it
    try:
        registered = DocumentLoader(factory, problems).load_file(path)
        if problems and not registered:
            return _located(problems, path)
        chosen = factory._chosen_tree(tree_id, problems)
        # The tree run would create, then the file's trees it does not call (those it
        # calls were checked in place, with the values it passes).
        called = reachable(factory._trees, chosen) if chosen else set()
        own = [t for t in registered if factory._trees[t].file == str(path) and t not in called]
        for candidate in [*([chosen] if chosen else []), *own]:
            context = TreeContext(ManualClock(), factory._enums, None, factory.limits)
            builder = factory._builder(context, problems)
            if builder.measure(candidate):
                builder.build(candidate, Blackboard())
    finally:
        factory._trees, factory._subtree_models, factory._main = saved
    return _located(problems, path)


def reachable(trees: dict[str, TreeDefinition], tree_id: str) -> set[str]:
    """`tree_id` and every tree it calls, directly or not."""
    seen = {tree_id}
    pending = [tree_id]
    while pending:
        definition = trees.get(pending.pop())
        if definition is None:
            continue
        for callee, _ in _local_size(definition.element)[2]:
            if callee not in seen:
                seen.add(callee)
                pending.append(callee)
    return seen


def _located(problems: list[TreeLoadError], path: Path) -> list[TreeLoadError]:
    """Each problem once, in the order found, with the file filled in."""
    unique: dict[tuple, TreeLoadError] = {}
    for problem in problems:
        problem.located(file=str(path))
        unique.setdefault((problem.file, problem.line, problem.message), problem)
    return list(unique.values())
