"""`clothbt validate`: check tree files without running them."""

from __future__ import annotations

from pathlib import Path

import typer

from ._common import PluginsOption, app, fail, make_factory


@app.command()
def validate(
    trees: list[Path] = typer.Argument(
        ..., help="Tree XML files to check (BehaviorTree.CPP 4 format), e.g. trees/*.xml."
    ),
    plugins: list[Path] = PluginsOption,
    tree_id: str = typer.Option(
        None, "--tree", help="Check as `run --tree ID` would (default: main_tree_to_execute)."
    ),
    allow_include_outside: bool = typer.Option(
        False, "--allow-include-outside", help="Let <include> name files outside the tree's folder."
    ),
) -> None:
    """Check tree files as `clothbt run` would before its first tick: every problem, each
    as file:line: what is wrong; the fix."""
    from ..bt import LoadLimits

    for path in trees:
        if path.is_dir():
            raise fail(f"{path}: a folder; validate checks tree XML files, e.g. clothbt "
                       f"validate {path}/*.xml")  # fmt: skip
    factory = make_factory(plugins)
    if allow_include_outside:
        factory.limits = LoadLimits(includes_outside_folder=True)
    failed = 0
    for path in trees:
        problems = factory.check_file(path, tree_id)
        for problem in problems:
            typer.echo(problem.describe(), err=True)
        if problems:
            failed += 1
        else:
            typer.echo(f"{path}: OK")
    raise typer.Exit(1 if failed else 0)
