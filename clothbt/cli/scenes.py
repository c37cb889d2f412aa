"""`clothbt scenes`: the group of scene commands (`pipeline` owns the group and its
listing; this minimal group only carries `scenes random` until it lands)."""

from __future__ import annotations

import typer

from ._common import app

scenes_app = typer.Typer(no_args_is_help=True, help="Make scenes.")
app.add_typer(scenes_app, name="scenes")
