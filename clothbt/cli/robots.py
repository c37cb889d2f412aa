"""`clothbt robots`: the robot files clothbt ships."""

from __future__ import annotations

from ._common import app
from ._shipped import list_shipped


@app.command()
def robots() -> None:
    """List the robot files that ship with clothbt (pass one to `clothbt run --robot`)."""
    from ..config import RobotConfig, load_robot

    def describe(robot: RobotConfig) -> tuple[str, ...]:
        hardware = "yes" if robot.hardware is not None else "no (sim only)"
        body = f"{robot.base.type} base, {len(robot.arm.joints)}-joint arm"
        return body, hardware, robot.description

    list_shipped("robots", ("ROBOT", "BODY", "HARDWARE", "WHAT"), load_robot, describe)
