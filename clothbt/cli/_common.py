"""What the command modules share: the app, the error exit, the plugins option."""

from __future__ import annotations

from pathlib import Path

import typer

from ..bt import BehaviorTreeFactory

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="clothbt: behavior trees for mobile manipulation of large cloth.",
)


def fail(message: str, code: int = 2) -> typer.Exit:
    """Print `error: message` on stderr; raise the returned Exit."""
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code)


def make_factory(plugins: list[Path] | None) -> BehaviorTreeFactory:
    """The factory with built-ins, the cloth-task nodes, installed entry-point plugins and
    plugin folders; plugin import failures are warnings."""
    from ..runner import RunSetupError, task_factory

    def warn(message: str) -> None:
        typer.echo(f"warning: {message}", err=True)

    try:
        return task_factory(plugins or [], warn)
    except RunSetupError as exc:
        raise fail(exc.message) from None


PluginsOption = typer.Option(
    None, "--plugins", help="Folder of plugin modules to load (repeatable).",
    exists=False, file_okay=False,
)  # fmt: skip
