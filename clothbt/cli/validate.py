"""`clothbt validate`: check tree files without running them."""

from __future__ import annotations

from pathlib import Path

import typer

from ..bt import BehaviorTreeError, ManualClock
from ..runner import located
from ._common import PluginsOption, app, make_factory


@app.command()
def validate(
    trees: list[Path] = typer.Argument(..., help="Tree XML files to check."),
    plugins: list[Path] = PluginsOption,
) -> None:
    """Check tree files against the registered nodes; print file:line for each problem."""
    factory = make_factory(plugins)
    failed = 0
    for path in trees:
        try:
            if not path.is_file():
                raise BehaviorTreeError(f"{path}: file not found")
            factory.clear_registered_behavior_trees()
            tree_ids = factory.register_behavior_tree_from_file(path)
            own = [t for t in tree_ids]
            for tree_id in own:
                factory.create_tree(tree_id, clock=ManualClock())
        except BehaviorTreeError as exc:
            failed += 1
            typer.echo(located(exc, path), err=True)
        else:
            typer.echo(f"{path}: OK ({len(own)} tree{'s' if len(own) != 1 else ''})")
    raise typer.Exit(1 if failed else 0)
