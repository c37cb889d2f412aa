"""Stand-in for `clothbt.runner.run(RunRequest)` (INTERFACES.md section 2) until the
pipeline lands it: the same request, the same outcome, built on today's runner. The sweep
imports `RunRequest`, `RunSetupError` and `run` from here only; switching to the runner's
is a one-line change in `_worker.py`."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class RunRequest:
    tree_file: Path
    tree_id: str | None = None
    backend: str = "sim"
    robot_file: Path = Path("robots/a1_gluon.yaml")
    scene_file: Path = Path("scenes/large_cloth.yaml")
    features: str = "camera"
    seed: int | None = None
    max_time_s: float | None = None
    max_ticks: int | None = None
    rate_hz: float | None = None
    dropout: float = 0.0
    noise_m: float = 0.0
    gui: bool = False
    video: bool = False
    out_dir: Path | None = None
    clock: str = "wall"
    plugin_dirs: tuple[Path, ...] = ()
    groot_port: int | None = None
    groot_bind: str = "127.0.0.1"
    tick_timeout_s: float | None = None


class RunSetupError(Exception):
    """A user mistake found before the first tick (file, field or line, and the fix)."""


class _Silent:
    def update(self, *args: Any, **kwargs: Any) -> None:
        pass

    def close(self) -> None:
        pass


def run(request: RunRequest, *, progress: Any = None) -> Any:
    """One simulated run of `request` into `request.out_dir`; returns the RunOutcome."""
    import yaml

    from ..bt import BehaviorTreeError, BehaviorTreeFactory, ManualClock
    from ..config import ConfigError, load_robot, load_scene
    from ..nodes import register_task_nodes
    from ..runner import RunFolder, run_in_simulation

    if request.backend != "sim":
        raise RunSetupError(f"backend {request.backend!r}: the sweep runs simulations only")
    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    try:
        factory.load_entry_point_plugins()
        for folder in request.plugin_dirs:
            factory.load_plugin_directory(folder)
        factory.register_behavior_tree_from_file(request.tree_file)
        factory.create_tree(request.tree_id, clock=ManualClock())  # check before the world
    except BehaviorTreeError as exc:
        raise RunSetupError(f"{request.tree_file}: {exc}") from None
    try:
        robot, scene = load_robot(request.robot_file), load_scene(request.scene_file)
    except ConfigError as exc:
        raise RunSetupError(str(exc)) from None
    if request.max_time_s is not None:
        scene = scene.model_copy(update={"max_time": request.max_time_s})
    folder = RunFolder(request.tree_file.stem, path=request.out_dir)
    folder.file("tree.xml").write_text(
        request.tree_file.read_text(encoding="utf-8"), encoding="utf-8"
    )
    for name, config in (("robot.yaml", robot), ("scene.yaml", scene)):
        data = config.model_dump(mode="json")
        folder.file(name).write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    outcome = run_in_simulation(
        factory,
        folder,
        robot,
        scene,
        features=request.features,
        seed=request.seed,
        dropout=request.dropout,
        noise_std=request.noise_m,
        rate=request.rate_hz,
        max_ticks=request.max_ticks,
        tree_id=request.tree_id,
        extra_summary={"tree_file": str(request.tree_file)},
        progress=progress if progress is not None else _Silent(),
    )
    outcome.folder = folder.path
    return outcome
