"""`clothbt robots`: the robot files clothbt ships."""

from __future__ import annotations

import typer

from ._common import app
from ._shipped import print_table, shipped_files, shown


@app.command()
def robots() -> None:
    """List the robot files that ship with clothbt (pass one to `clothbt run --robot`)."""
    from ..config import ConfigError, load_robot

    files = shipped_files("robots")
    if not files:
        typer.echo("no robots found (they ship in the repository's robots/ folder)")
        return
    rows = []
    for path in files:
        try:
            robot = load_robot(path)
        except ConfigError as exc:
            rows.append((shown(path), "-", "-", f"does not load: {exc}"))
            continue
        hardware = "yes" if robot.hardware is not None else "no (sim only)"
        rows.append((
            shown(path), f"{robot.base.type} base, {len(robot.arm.joints)}-joint arm",
            hardware, robot.description,
        ))  # fmt: skip
    print_table(("ROBOT", "BODY", "HARDWARE", "WHAT"), rows)
