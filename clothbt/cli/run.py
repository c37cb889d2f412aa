"""`clothbt run`: the command-line face of `clothbt.runner.run()`."""

from __future__ import annotations

from enum import Enum
from pathlib import Path

import typer

from ..runner import MAX_SEED, RunOutcome, RunRequest, RunSetupError, TextProgress, summary_table
from ._common import PluginsOption, app, fail


class Backend(str, Enum):
    sim = "sim"
    hardware = "hardware"
    none = "none"


class FeatureSource(str, Enum):
    camera = "camera"
    ground_truth = "ground_truth"


class ClockKind(str, Enum):
    wall = "wall"
    sim = "sim"


RATE_HELP = "Ticks per second (default: the camera rate; 100 Hz with --backend none)."
DROPOUT_HELP = "Ground-truth features: probability that a marker is missed in a frame."
TICK_TIMEOUT_HELP = (
    "s one tick may take before the watchdog stops the run (default 30; sim and none)."
)
GROOT_HELP = (
    "Serve Groot2's monitor on PORT (default 1667; PUB on PORT+1) while the tree runs; "
    "put it after the tree file."
)
GROOT_BIND_HELP = (
    "Address the Groot2 sockets listen on (default 127.0.0.1: this machine only; "
    "0.0.0.0: every interface, see docs/groot2.md)."
)
GROOT_DEFAULT_PORT = 1667  # clothbt.groot2.DEFAULT_PORT (not imported here: it loads ZeroMQ)
DEFAULT_ROBOT = Path("robots/a1_gluon.yaml")
DEFAULT_SCENE = Path("scenes/large_cloth.yaml")


@app.command()
def run(
    tree: Path = typer.Argument(..., help="Tree XML file (BehaviorTree.CPP 4 format)."),
    tree_id: str = typer.Option(
        None, "--tree", help="ID of the BehaviorTree to run (default: main_tree_to_execute)."
    ),
    robot: Path = typer.Option(DEFAULT_ROBOT, "--robot", help="Robot YAML file."),
    scene: Path = typer.Option(DEFAULT_SCENE, "--scene", help="Scene YAML file."),
    backend: Backend = typer.Option(Backend.sim, "--backend", help="What the nodes drive."),
    features: FeatureSource = typer.Option(
        FeatureSource.camera, "--features", help="Where feature positions come from (sim)."
    ),
    seed: int = typer.Option(
        None, "--seed", min=0, max=MAX_SEED, help="Random seed (default: the scene's)."
    ),
    max_time: float = typer.Option(
        None, "--max-time", min=0.0, help="s of run time (default: the scene's max_time)."
    ),
    max_ticks: int = typer.Option(None, "--max-ticks", min=1, help="Stop after N root ticks."),
    rate: float = typer.Option(None, "--rate", help=RATE_HELP),
    dropout: float = typer.Option(0.0, "--dropout", min=0.0, max=0.99, help=DROPOUT_HELP),
    noise: float = typer.Option(
        0.0, "--noise", min=0.0, help="Ground-truth features: position noise std (m)."
    ),
    gui: bool = typer.Option(False, "--gui", help="Show the PyBullet window."),
    video: bool = typer.Option(False, "--video", help="Record overhead.mp4 (sim)."),
    out: Path = typer.Option(None, "--out", help="Run folder (default runs/<time>-<tree>/)."),
    clock: ClockKind = typer.Option(
        ClockKind.wall, "--clock", help="--backend none: wall (real time) or sim (no waiting)."
    ),
    tick_timeout: float = typer.Option(None, "--tick-timeout", help=TICK_TIMEOUT_HELP),
    groot: int = typer.Option(None, "--groot", metavar="[PORT]", help=GROOT_HELP),
    groot_bind: str = typer.Option("127.0.0.1", "--groot-bind", help=GROOT_BIND_HELP),
    plugins: list[Path] = PluginsOption,
) -> None:
    """Run a tree: in simulation (default), on hardware, or with no robot at all."""
    from ..runner import run as run_tree

    request = RunRequest(
        tree_file=tree, tree_id=tree_id, backend=backend.value, robot_file=robot,
        scene_file=scene, features=features.value, seed=seed, max_time_s=max_time,
        max_ticks=max_ticks, rate_hz=rate, dropout=dropout, noise_m=noise, gui=gui,
        video=video, out_dir=out, clock=clock.value, plugin_dirs=tuple(plugins or ()),
        tick_timeout_s=tick_timeout, groot_port=groot, groot_bind=groot_bind,
    )  # fmt: skip
    progress = TextProgress()
    try:
        outcome = run_tree(request, progress=progress)
    except RunSetupError as exc:
        progress.close()
        if exc.folder is not None:
            typer.echo(f"run folder: {exc.folder}", err=True)
        raise fail(exc.message) from None
    report(outcome)


def report(outcome: RunOutcome) -> None:
    typer.echo(f"{outcome.status} after {outcome.ticks} ticks ({outcome.wall_time_s:.3f} s)")
    if "sim_time_s" in outcome.summary or "run_time_s" in outcome.summary:
        typer.echo(summary_table(outcome.summary))
    if outcome.error:
        typer.echo(f"error: {outcome.error}", err=True)
    typer.echo(f"run folder: {outcome.folder}")
    raise typer.Exit(outcome.exit_code)


def with_groot_port(args: list[str]) -> list[str]:
    """`--groot` without a port means the default one (the parser needs a value)."""
    out = []
    for i, arg in enumerate(args):
        out.append(arg)
        if arg == "--groot" and (i + 1 == len(args) or not args[i + 1].isdigit()):
            out.append(str(GROOT_DEFAULT_PORT))
    return out
