"""`clothbt scenes`: the scene files clothbt ships; subcommands make new scenes.

The group is `scenes_app`. `clothbt scenes` alone lists the shipped scenes. Commands that
make scenes register on the group in their own module, imported in `clothbt/cli/__init__`:
`clothbt scenes random --seed N [--difficulty] --out FILE` (clothbt.scenegen) lives in
`clothbt/cli/scenes_random.py`.
"""

from __future__ import annotations

import typer

from ._common import FlagsAsFlags, app
from ._shipped import list_shipped

scenes_app = typer.Typer(
    cls=FlagsAsFlags,
    invoke_without_command=True,
    help="The scenes clothbt ships (alone: list them); subcommands make new ones.",
)
app.add_typer(scenes_app, name="scenes")


@scenes_app.callback()
def scenes(ctx: typer.Context) -> None:
    """List the scene files that ship with clothbt (pass one to `clothbt run --scene`)."""
    if ctx.invoked_subcommand is not None:
        return
    from ..config import SceneConfig, load_scene

    def describe(scene: SceneConfig) -> tuple[str, ...]:
        cloth, table = scene.cloth, scene.table
        grid = "x".join(map(str, cloth.resolution))
        return (
            f"{cloth.size[0]:g} x {cloth.size[1]:g} m ({grid})",
            f"{table.size[0]:g} x {table.size[1]:g} m",
            f"{len(scene.features)} features, {len(cloth.initial)} deformation(s), "
            f"max {scene.max_time:g} s: {scene.description}",
        )

    list_shipped("scenes", ("SCENE", "CLOTH", "TABLE", "WHAT"), load_scene, describe)
