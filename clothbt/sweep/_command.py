"""`clothbt sweep`: the command line of the sweep (registered in clothbt.cli)."""

from __future__ import annotations

import shlex
import sys
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from ._plan import SweepSetupError
from ._sweep import DEFAULT_ROBOT, DEFAULT_TIMEOUT_S, SweepOptions, run_sweep


class Difficulty(str, Enum):
    normal = "normal"
    hard = "hard"


class Features(str, Enum):
    camera = "camera"
    ground_truth = "ground_truth"


TREE_HELP = (
    "Tree XML file. (Scene files after it are taken as --scenes: what a shell makes "
    "of an unquoted --scenes 'dir/*.yaml'.)"
)
SCENES_HELP = "Scene file or glob (quote it: 'scenes/*.yaml'); repeatable."
WORKERS_HELP = (
    "Runs at once: the local Ray's CPUs (default: this machine's cores); with "
    "--address, at most this many of the cluster's CPUs."
)
ADDRESS_HELP = (
    "An existing Ray cluster: auto (one started here with `ray start --head`) or "
    "ray://HOST:10001. Default: a local Ray for this sweep, shut down after."
)
OUT_HELP = "Sweep folder: runs/, results.jsonl, summary.json/.md, plots."
RANDOM_HELP = "N scenes from the scene generator instead of --scenes."
DIFFICULTY_HELP = "--random: scene difficulty."
SEED_HELP = "Sweep seed: each run's seed comes from it and the run id; --random scene seeds."
ROBOT_HELP = "Robot YAML file; repeatable (default robots/a1_gluon.yaml)."
FEATURES_HELP = "Where feature positions come from."
TIMEOUT_HELP = "Wall seconds a run may take; past it the run is stopped, an error."
PLUGINS_HELP = "Folder of plugin modules; repeatable."


def sweep(
    paths: Annotated[list[Path], typer.Argument(metavar="TREE", help=TREE_HELP)],
    out: Annotated[Path, typer.Option("--out", help=OUT_HELP)],
    scenes: Annotated[list[str] | None, typer.Option("--scenes", help=SCENES_HELP)] = None,
    random: Annotated[int | None, typer.Option("--random", min=1, help=RANDOM_HELP)] = None,
    difficulty: Annotated[Difficulty, typer.Option(help=DIFFICULTY_HELP)] = Difficulty.normal,
    seed: Annotated[int, typer.Option(min=0, help=SEED_HELP)] = 0,
    robots: Annotated[list[Path] | None, typer.Option("--robot", help=ROBOT_HELP)] = None,
    features: Annotated[Features, typer.Option(help=FEATURES_HELP)] = Features.camera,
    workers: Annotated[int | None, typer.Option(min=1, help=WORKERS_HELP)] = None,
    address: Annotated[str | None, typer.Option(help=ADDRESS_HELP)] = None,
    timeout: Annotated[float, typer.Option(min=1.0, help=TIMEOUT_HELP)] = DEFAULT_TIMEOUT_S,
    plugins: Annotated[list[Path] | None, typer.Option("--plugins", help=PLUGINS_HELP)] = None,
) -> None:
    """Run a tree on many scenes and robots, in parallel on Ray; resume by running it again."""

    tree, extra = paths[0], [str(p) for p in paths[1:]]
    if extra and not scenes:
        typer.echo(f"error: unexpected argument {extra[0]}: give scenes with --scenes", err=True)
        raise typer.Exit(2)
    options = SweepOptions(
        tree=tree,
        out_dir=out,
        scenes=[*(scenes or []), *extra],
        random=random,
        difficulty=difficulty.value,
        seed=seed,
        robots=robots or [DEFAULT_ROBOT],
        features=features.value,
        workers=workers,
        address=address,
        timeout_s=timeout,
        plugin_dirs=plugins or [],
    )
    try:
        outcome = run_sweep(options, sys.stdout, resume_hint=_command_line(options))
    except SweepSetupError as exc:
        typer.echo(f"error: {exc}", err=True)
        raise typer.Exit(2) from None
    raise typer.Exit(outcome.exit_code)


def _command_line(options: SweepOptions) -> str:
    """The command that resumes this sweep (globs quoted, as the user should type them;
    options at their defaults left out)."""
    words = ["clothbt", "sweep", str(options.tree)]
    if options.random is not None:
        words += ["--random", str(options.random), "--difficulty", options.difficulty]
    for pattern in options.scenes:
        words += ["--scenes", pattern]
    if options.seed:
        words += ["--seed", str(options.seed)]
    if options.robots != [DEFAULT_ROBOT]:
        for robot in options.robots:
            words += ["--robot", str(robot)]
    if options.features != "camera":
        words += ["--features", options.features]
    if options.timeout_s != DEFAULT_TIMEOUT_S:
        words += ["--timeout", f"{options.timeout_s:g}"]
    if options.workers:
        words += ["--workers", str(options.workers)]
    if options.address:
        words += ["--address", options.address]
    for folder in options.plugin_dirs:
        words += ["--plugins", str(folder)]
    return shlex.join([*words, "--out", str(options.out_dir)])
