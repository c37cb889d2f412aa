"""`clothbt schema`: the JSON schemas of robot and scene files."""

from __future__ import annotations

import json
from enum import Enum

import typer

from ._common import app


class SchemaKind(str, Enum):
    robot = "robot"
    scene = "scene"


@app.command()
def schema(kind: SchemaKind = typer.Argument(..., help="robot or scene")) -> None:
    """Print the JSON schema of robot or scene files (for editor completion)."""
    from ..config import robot_json_schema, scene_json_schema

    data = robot_json_schema() if kind is SchemaKind.robot else scene_json_schema()
    typer.echo(json.dumps(data, indent=2))
