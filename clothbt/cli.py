"""The `clothbt` command line: run, validate, nodes, plot, schema."""

from __future__ import annotations

import json
import sys
from enum import Enum
from pathlib import Path

import typer

from .bt import BehaviorTreeError, BehaviorTreeFactory, ManualClock, WallClock

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="clothbt: behavior trees for mobile manipulation of large cloth.",
)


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


class NodesFormat(str, Enum):
    table = "table"
    xml = "xml"
    json = "json"


def _fail(message: str, code: int = 2) -> typer.Exit:
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code)


def make_factory(plugins: list[Path] | None) -> BehaviorTreeFactory:
    """The factory with built-ins, the cloth-task nodes, installed entry-point plugins and
    plugin folders."""
    from .nodes import register_task_nodes

    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    try:
        factory.load_entry_point_plugins()
        for folder in plugins or []:
            factory.load_plugin_directory(folder)
    except BehaviorTreeError as exc:
        raise _fail(str(exc)) from None
    for failure in factory.plugin_errors:
        typer.echo(f"warning: {failure}", err=True)
    return factory


PluginsOption = typer.Option(
    None, "--plugins", help="Folder of plugin modules to load (repeatable).",
    exists=False, file_okay=False,
)  # fmt: skip


@app.command()
def validate(
    trees: list[Path] = typer.Argument(..., help="Tree XML files to check."),
    plugins: list[Path] = PluginsOption,
    tree_id: str = typer.Option(
        None, "--tree", help="Check as `run --tree ID` would (default: main_tree_to_execute)."
    ),
    allow_include_outside: bool = typer.Option(
        False, "--allow-include-outside", help="Let <include> name files outside the tree's folder."
    ),
) -> None:
    """Check tree files as `clothbt run` would before its first tick: every problem, each
    as file:line: what is wrong; the fix."""
    from .bt import LoadLimits

    factory = make_factory(plugins)
    if allow_include_outside:
        factory.limits = LoadLimits(includes_outside_folder=True)
    failed = 0
    for path in trees:
        problems = factory.check_file(path, tree_id)
        for problem in problems:
            typer.echo(problem.describe(), err=True)
        if problems:
            failed += 1
        else:
            typer.echo(f"{path}: OK")
    raise typer.Exit(1 if failed else 0)


def _located(exc: BehaviorTreeError, path: Path) -> str:
    file = getattr(exc, "file", None) or str(path)
    line = getattr(exc, "line", None)
    message = getattr(exc, "message", None) or str(exc)
    return f"{file}:{line}: {message}" if line else f"{file}: {message}"


@app.command()
def nodes(
    format: NodesFormat = typer.Option(NodesFormat.table, "--format", help="Output format."),
    include_builtin: bool = typer.Option(
        True, "--builtin/--no-builtin", help="List the BT.CPP built-in nodes too."
    ),
    plugins: list[Path] = PluginsOption,
) -> None:
    """List every registered node with its kind, ports and origin."""
    factory = make_factory(plugins)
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


RATE_HELP = "Ticks per second (default: the camera rate; 100 Hz with --backend none)."
DROPOUT_HELP = "Ground-truth features: probability that a marker is missed in a frame."
DEFAULT_ROBOT = Path("robots/a1_gluon.yaml")
DEFAULT_SCENE = Path("scenes/large_cloth.yaml")


def _shipped(path: Path) -> Path:
    """A relative path that is not in the working directory is looked up in the project."""
    if path.is_absolute() or path.exists():
        return path
    candidate = Path(__file__).resolve().parents[1] / path
    return candidate if candidate.exists() else path


@app.command()
def run(
    tree: Path = typer.Argument(..., help="Tree XML file (BehaviorTree.CPP 4 format)."),
    robot: Path = typer.Option(DEFAULT_ROBOT, "--robot", help="Robot YAML file."),
    scene: Path = typer.Option(DEFAULT_SCENE, "--scene", help="Scene YAML file."),
    backend: Backend = typer.Option(Backend.sim, "--backend", help="What the nodes drive."),
    features: FeatureSource = typer.Option(
        FeatureSource.camera, "--features", help="Where feature positions come from (sim)."
    ),
    seed: int = typer.Option(None, "--seed", help="Random seed (default: the scene's)."),
    max_time: float = typer.Option(None, "--max-time", min=0.0, help="s of run time (sim)."),
    max_ticks: int = typer.Option(None, "--max-ticks", min=1, help="Stop after N ticks."),
    rate: float = typer.Option(None, "--rate", min=1e-3, help=RATE_HELP),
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
    plugins: list[Path] = PluginsOption,
) -> None:
    """Run a tree: in simulation (default), on hardware, or with no robot at all."""
    from .runner import RunFolder

    if not tree.is_file():
        raise _fail(f"{tree}: file not found")
    factory = make_factory(plugins)
    if backend is Backend.none:
        _run_without_robot(factory, tree, rate or 100.0, max_ticks, out, clock)
        return
    robot_config, scene_config = _load_configs(_shipped(robot), _shipped(scene))
    if max_time is not None:
        scene_config = scene_config.model_copy(update={"max_time": max_time})
    try:  # check the whole tree before building a world, so that a typo costs nothing
        factory.create_tree_from_file(tree, clock=ManualClock())
    except BehaviorTreeError as exc:
        raise _fail(_located(exc, tree)) from None
    folder = RunFolder(tree.stem, path=out)
    folder.file("tree.xml").write_text(tree.read_text(encoding="utf-8"), encoding="utf-8")
    _write_configs(folder, robot_config, scene_config)
    if backend is Backend.sim:
        from .runner import run_in_simulation

        outcome = run_in_simulation(
            factory, folder, robot_config, scene_config, features=features.value, seed=seed,
            gui=gui, video=video, dropout=dropout, noise_std=noise, rate=rate,
            max_ticks=max_ticks, extra_summary={"tree_file": str(tree)},
        )  # fmt: skip
    else:
        from .adapters.hardware import HardwareConfigError
        from .runner import run_on_hardware

        try:
            outcome = run_on_hardware(
                factory, folder, robot_config, scene_config, rate=rate, max_ticks=max_ticks,
                seed=seed, extra_summary={"tree_file": str(tree)},
            )  # fmt: skip
        except HardwareConfigError as exc:
            raise _fail(str(exc)) from None
    _report(outcome, folder)


def _run_without_robot(factory, tree: Path, rate: float, max_ticks, out, clock) -> None:
    from .runner import RunFolder, run_tree

    chosen_clock = ManualClock() if clock is ClockKind.sim else WallClock()
    try:
        created = factory.create_tree_from_file(tree, clock=chosen_clock)
    except BehaviorTreeError as exc:
        raise _fail(_located(exc, tree)) from None
    folder = RunFolder(tree.stem, path=out)
    folder.file("tree.xml").write_text(tree.read_text(encoding="utf-8"), encoding="utf-8")
    outcome = run_tree(
        created, folder, max_ticks=max_ticks, period_s=1.0 / rate,
        extra_summary={"tree_file": str(tree), "backend": "none", "clock": clock.value},
    )  # fmt: skip
    _report(outcome, folder)


def _load_configs(robot: Path, scene: Path):
    from .config import ConfigError, load_robot, load_scene

    try:
        return load_robot(robot), load_scene(scene)
    except ConfigError as exc:
        raise _fail(str(exc)) from None


def _write_configs(folder, robot_config, scene_config) -> None:
    import yaml

    for name, config in (("robot.yaml", robot_config), ("scene.yaml", scene_config)):
        data = config.model_dump(mode="json")
        folder.file(name).write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")


def _report(outcome, folder) -> None:
    from .runner import summary_table

    typer.echo(f"{outcome.status} after {outcome.ticks} ticks ({outcome.wall_time_s:.3f} s)")
    table = summary_table(outcome.summary)
    if "sim_time_s" in outcome.summary:
        typer.echo(table)
    if outcome.error:
        typer.echo(f"error: {outcome.error}", err=True)
    typer.echo(f"run folder: {folder.path}")
    raise typer.Exit(outcome.exit_code)


@app.command()
def plot(run_dir: Path = typer.Argument(..., help="A run folder written by clothbt run.")) -> None:
    """Redraw the plots of a run folder (feature error against time, top-down view)."""
    from .runner import plot_run

    if not (run_dir / "summary.json").is_file() and not (run_dir / "time_series.csv").is_file():
        raise _fail(f"{run_dir}: not a run folder (no summary.json or time_series.csv)")
    for path in plot_run(run_dir):
        typer.echo(f"wrote {path}")


class SchemaKind(str, Enum):
    robot = "robot"
    scene = "scene"


@app.command()
def schema(kind: SchemaKind = typer.Argument(..., help="robot or scene")) -> None:
    """Print the JSON schema of robot or scene files (for editor completion)."""
    from .config import robot_json_schema, scene_json_schema

    data = robot_json_schema() if kind is SchemaKind.robot else scene_json_schema()
    typer.echo(json.dumps(data, indent=2))


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        sys.exit(130)


if __name__ == "__main__":
    main()
