"""What the command modules share: the app, the error exit, the plugins option."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer
from typer.core import TyperGroup

from ..bt import BehaviorTreeFactory


def _bare(option: Any) -> Any:
    if option is not None and getattr(option, "is_flag", False) and option.metavar is None:
        option.metavar = ""  # typer >= 0.29 would show `--gui <bool>`
    return option


class FlagsAsFlags(TyperGroup):
    """A command group whose help shows on/off options as bare flags (`--gui`, not
    `--gui <bool>`), for every command registered on it."""

    def get_command(self, ctx: Any, name: str) -> Any:
        command = super().get_command(ctx, name)
        if command is not None:
            for param in command.params:
                _bare(param)
            _bare(command.get_help_option(ctx))
        return command

    def get_help_option(self, ctx: Any) -> Any:
        return _bare(super().get_help_option(ctx))

    def get_params(self, ctx: Any) -> list[Any]:
        return [_bare(param) for param in super().get_params(ctx)]


app = typer.Typer(
    cls=FlagsAsFlags,
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="clothbt: behavior trees for mobile manipulation of large cloth.",
)


def _print_version(value: bool) -> None:
    if value:
        from .. import __version__

        typer.echo(f"clothbt {__version__}")
        raise typer.Exit()


@app.callback()
def _options(
    version: bool = typer.Option(
        False, "--version", callback=_print_version, is_eager=True,
        help="Print the version and exit.",
    ),
) -> None:  # fmt: skip
    """clothbt: behavior trees for mobile manipulation of large cloth."""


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
    exists=False, file_okay=False, metavar="DIR",
)  # fmt: skip
