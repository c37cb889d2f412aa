"""`clothbt run`: the command-line face of `clothbt.runner.run()`."""

from __future__ import annotations

import traceback
from enum import Enum
from pathlib import Path

import typer

from ..runner import (
    DEFAULT_TICK_TIMEOUT_S,
    MAX_SEED,
    RunOutcome,
    RunRequest,
    RunSetupError,
    summary_table,
)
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
    f"s one tick may take before the watchdog stops the run (default "
    f"{DEFAULT_TICK_TIMEOUT_S:g}; sim and none)."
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
    robot: Path = typer.Option(
        DEFAULT_ROBOT, "--robot", help="Robot YAML file (clothbt robots lists them)."
    ),
    scene: Path = typer.Option(
        DEFAULT_SCENE, "--scene", help="Scene YAML file (clothbt scenes lists them)."
    ),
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
    video: bool = typer.Option(
        False, "--video", help="Record overhead.mp4 (sim; H.264, with the overlay)."
    ),
    out: Path = typer.Option(None, "--out", help="Run folder (default runs/<time>-<tree>/)."),
    clock: ClockKind = typer.Option(
        ClockKind.wall, "--clock", help="--backend none: wall (real time) or sim (no waiting)."
    ),
    tick_timeout: float = typer.Option(None, "--tick-timeout", help=TICK_TIMEOUT_HELP),
    groot: int = typer.Option(None, "--groot", metavar="[PORT]", help=GROOT_HELP),
    groot_bind: str = typer.Option("127.0.0.1", "--groot-bind", help=GROOT_BIND_HELP),
    plugins: list[Path] = PluginsOption,
    quiet: bool = typer.Option(
        False, "--quiet", "-q", help="No progress display and no summary table."
    ),
    verbose: bool = typer.Option(
        False, "--verbose", "-v", help="Every step's duration, a progress line a second, "
        "the run's events, and tracebacks of internal errors.",
    ),
) -> None:  # fmt: skip
    """Run a tree: in simulation (default), on hardware, or with no robot at all."""
    from ..runner import run as run_tree
    from ._display import RichProgress

    if quiet and verbose:
        raise fail("--quiet and --verbose exclude each other")
    request = RunRequest(
        tree_file=tree, tree_id=tree_id, backend=backend.value, robot_file=robot,
        scene_file=scene, features=features.value, seed=seed, max_time_s=max_time,
        max_ticks=max_ticks, rate_hz=rate, dropout=dropout, noise_m=noise, gui=gui,
        video=video, out_dir=out, clock=clock.value, plugin_dirs=tuple(plugins or ()),
        tick_timeout_s=tick_timeout, groot_port=groot, groot_bind=groot_bind,
    )  # fmt: skip
    progress = None if quiet else RichProgress(verbose=verbose)
    try:
        outcome = run_tree(request, progress=progress)
    except RunSetupError as exc:
        if progress is not None:
            progress.close()
        if exc.folder is not None:
            typer.echo(f"run folder: {exc.folder}", err=True)
        raise fail(exc.message) from None
    except Exception as exc:  # a bug: one line, the traceback with --verbose
        if progress is not None:
            progress.close()
        if verbose:
            typer.echo(traceback.format_exc(), err=True)
        hint = "" if verbose else " (--verbose shows the traceback)"
        raise fail(f"internal error: {type(exc).__name__}: {exc}{hint}", code=1) from None
    report(outcome, quiet=quiet, verbose=verbose)


def report(outcome: RunOutcome, *, quiet: bool = False, verbose: bool = False) -> None:
    typer.echo(f"{outcome.status} after {outcome.ticks} ticks ({outcome.wall_time_s:.3f} s)")
    if not quiet:
        typer.echo(summary_table(outcome.summary))
    if verbose:
        for name in ("per_feature_error_m", "watchdog_trips", "plots"):
            if outcome.summary.get(name):
                typer.echo(f"  {name}: {outcome.summary[name]}")
        for when, message in outcome.summary.get("events", []):
            typer.echo(f"  event {when:8.2f} s  {message}")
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
