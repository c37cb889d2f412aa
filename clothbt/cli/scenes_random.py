"""`clothbt scenes random --seed N [--difficulty normal|hard] --out FILE`."""

from __future__ import annotations

from enum import Enum
from pathlib import Path

import typer

from ._common import fail
from .scenes import scenes_app


class Difficulty(str, Enum):
    normal = "normal"
    hard = "hard"


@scenes_app.command("random")
def random_scene(
    seed: int = typer.Option(..., "--seed", min=0, help="Same seed, same scene."),
    difficulty: Difficulty = typer.Option(Difficulty.normal, "--difficulty",
                                          help="normal or hard (tablecloths, folds)."),
    out: Path = typer.Option(..., "--out", dir_okay=False, help="Scene file to write."),
) -> None:  # fmt: skip
    """Write a random scene: table, cloth, displacements, features, camera, robot starts."""
    from ..scenegen import generate_scene, scene_yaml

    if out.exists() and out.is_dir():
        raise fail(f"--out {out}: is a folder; give a file name such as scene.yaml")
    if not out.parent.is_dir():
        raise fail(f"--out {out}: folder {out.parent} does not exist; create it first")
    scene = generate_scene(seed, difficulty.value)
    header = (
        f"clothbt scenes random --seed {seed} --difficulty {difficulty.value}\n"
        f"{scene['description']}\nUnits: m, s, rad. World frame: z up, origin on the ground."
    )
    try:
        out.write_text(scene_yaml(scene, header), encoding="utf-8")
    except OSError as exc:
        raise fail(f"--out {out}: cannot write it ({exc.strerror})") from None
    kinds = ", ".join(p["kind"] for p in scene["cloth"]["initial"])
    typer.echo(
        f"wrote {out}: {scene['cloth']['size'][0]:.2f} x {scene['cloth']['size'][1]:.2f} m cloth "
        f"on a {scene['table']['size'][0]:.2f} x {scene['table']['size'][1]:.2f} m table, "
        f"{len(scene['features'])} features, {kinds}"
    )
