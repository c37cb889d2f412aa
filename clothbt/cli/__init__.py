"""The `clothbt` command line, one module per command or command group: run, validate,
nodes, plot, schema, scenes (a group: `clothbt scenes` lists, its subcommands make
scenes), robots."""

from __future__ import annotations

import sys

from ..sweep import sweep_command as _sweep_command
from . import nodes as _nodes  # noqa: F401  (each import registers its command)
from . import plot as _plot  # noqa: F401
from . import robots as _robots  # noqa: F401
from . import run as _run
from . import scenes as _scenes  # noqa: F401
from . import scenes_random as _scenes_random  # noqa: F401
from . import schema as _schema  # noqa: F401
from . import validate as _validate  # noqa: F401
from ._common import app, fail, make_factory

app.command("sweep")(_sweep_command)

__all__ = ["app", "fail", "main", "make_factory"]


def main() -> None:
    try:
        app(args=_run.with_groot_port(sys.argv[1:]))
    except KeyboardInterrupt:
        sys.exit(130)


if __name__ == "__main__":
    main()
