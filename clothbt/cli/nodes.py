"""`clothbt nodes`: every registered node with its kind, ports and origin."""

from __future__ import annotations

import json
from enum import Enum
from pathlib import Path

import typer

from ._common import PluginsOption, app, make_factory


class NodesFormat(str, Enum):
    table = "table"
    xml = "xml"
    json = "json"


@app.command()
def nodes(
    format: NodesFormat = typer.Option(NodesFormat.table, "--format", help="Output format."),
    builtin: bool = typer.Option(
        None,
        "--builtin/--no-builtin",
        help="List the BT.CPP built-in nodes too (default: yes, but not in the xml model, "
        "which Groot2 reads as BT.CPP writes it: without the built-ins it knows).",
    ),
    plugins: list[Path] = PluginsOption,
) -> None:
    """List every registered node with its kind, ports and origin."""
    factory = make_factory(plugins)
    include_builtin = builtin if builtin is not None else format is not NodesFormat.xml
    if format is NodesFormat.xml:
        typer.echo(factory.tree_nodes_model_xml(include_builtin=include_builtin), nl=False)
        return
    manifests = sorted(factory.manifests.values(), key=lambda m: (m.builtin, m.id))
    if not include_builtin:
        manifests = [m for m in manifests if not m.builtin]
    if format is NodesFormat.json:
        data = [
            {
                "id": m.id, "kind": m.type.value, "origin": m.origin, "description": m.description,
                "ports": [
                    {"name": p.name, "direction": p.direction.value.replace("_port", ""),
                     "type": p.type_name, "default": p.default_as_text(),
                     "description": p.description}
                    for p in m.ports.values()
                ],
            }
            for m in manifests
        ]  # fmt: skip
        typer.echo(json.dumps(data, indent=2))
        return
    width = max(len(m.id) for m in manifests)
    typer.echo(f"{'ID':<{width}}  {'KIND':<9}  {'ORIGIN':<24}  PORTS")
    for m in manifests:
        ports = ", ".join(
            f"{p.name}:{p.type_name}" + ("" if p.direction.value == "input_port"
                                          else f" ({p.direction.value.replace('_port', '')})")
            for p in m.ports.values()
        )  # fmt: skip
        typer.echo(f"{m.id:<{width}}  {m.type.value:<9}  {m.origin:<24}  {ports or '-'}")
