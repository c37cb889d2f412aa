"""The run's inputs, read and checked before anything is built: the node factory (with
plugins), the tree, the robot and scene files. Every problem is a `RunSetupError`."""

from __future__ import annotations

import contextlib
import ctypes
import importlib
import os
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..bt import BehaviorTreeError, BehaviorTreeFactory, ManualClock
from ._errors import RunSetupError, capped

PROJECT_ROOT = Path(__file__).resolve().parents[2]


def shipped(path: Path) -> Path:
    """A relative path that is not in the working directory is looked up among the files
    clothbt ships (robots/, scenes/, trees/)."""
    try:
        if path.is_absolute() or path.exists():
            return path
        candidate = PROJECT_ROOT / path
        return candidate if candidate.exists() else path
    except OSError:  # a name too long for the file system: the loader reports it
        return path


def located(exc: BaseException, path: Path) -> str:
    """'file:line: message' for a tree error (BT.CPP's 'line N: what is wrong')."""
    file = getattr(exc, "file", None) or str(path)
    line = getattr(exc, "line", None)
    message = getattr(exc, "message", None) or str(exc)
    return f"{file}:{line}: {message}" if line else f"{file}: {message}"


def task_factory(
    plugin_dirs: Iterable[Path] = (), warn: Callable[[str], None] | None = None
) -> BehaviorTreeFactory:
    """The factory with built-ins, the cloth-task nodes, installed entry-point plugins and
    plugin folders. A plugin that fails to import is a warning; a folder that cannot be
    read or a clash of node IDs is a `RunSetupError`."""
    from ..nodes import register_task_nodes

    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    try:
        factory.load_entry_point_plugins()
        for folder in plugin_dirs:
            factory.load_plugin_directory(folder)
    except BehaviorTreeError as exc:
        raise RunSetupError(str(exc)) from None
    except (KeyboardInterrupt, RunSetupError):
        raise
    except BaseException as exc:  # SystemExit in a plugin's module code, too
        raise RunSetupError(f"loading plugins failed: {type(exc).__name__}: {exc}") from None
    for failure in factory.plugin_errors:
        if warn is not None:
            warn(str(failure))
    return factory


def load_tree(factory: BehaviorTreeFactory, path: Path, tree_id: str | None) -> str:
    """Register the tree file and build the chosen tree once (no robot: every node and port
    is checked before any world is built). Returns the ID of the tree that will run."""
    try:
        found, folder = path.is_file(), path.is_dir()
    except OSError as exc:
        raise RunSetupError(f"{capped(str(path), 200)}: cannot read the tree file: "
                            f"{exc.strerror or exc}") from None  # fmt: skip
    if not found:
        what = "a folder, not a tree file" if folder else "file not found"
        raise RunSetupError(f"{path}: {what}")
    try:
        factory.register_behavior_tree_from_file(path)
        checked = factory.create_tree(tree_id, clock=ManualClock())
    except BehaviorTreeError as exc:
        message = located(exc, path)
        if tree_id is not None and "is not registered" in message:
            message += " (--tree)"
        raise RunSetupError(message) from None
    except (RecursionError, MemoryError) as exc:
        raise RunSetupError(
            f"{path}: the tree is too deeply nested or too large to build ({type(exc).__name__})"
        ) from None
    return checked.tree_id


@dataclass
class RobotAndScene:
    robot: Any  # clothbt.config.RobotConfig
    scene: Any  # clothbt.config.SceneConfig


def load_robot_and_scene(robot_file: Path, scene_file: Path) -> RobotAndScene:
    """Both files validated, and every link and joint name of the robot file checked
    against its URDFs (a private PyBullet client: no world is built for this)."""
    from ..config import ConfigError, load_robot, load_scene

    try:
        files = RobotAndScene(load_robot(shipped(robot_file)), load_scene(shipped(scene_file)))
        _quiet_import("pybullet")  # it prints its build time on stdout when first imported
        from ..adapters.sim import check_robot_urdfs

        check_robot_urdfs(files.robot)
    except ConfigError as exc:
        raise RunSetupError(str(exc)) from None
    return files


def _quiet_import(module: str) -> None:
    """Import `module` with the process's stdout and stderr (file descriptors 1 and 2)
    sent to /dev/null: PyBullet prints its build time from C when first imported."""
    if module in sys.modules:
        return
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    try:
        saved = [(fd, os.dup(fd)) for fd in (1, 2)]
        devnull = os.open(os.devnull, os.O_WRONLY)
    except OSError:  # no such descriptors to silence
        importlib.import_module(module)
        return
    try:
        for fd, _ in saved:
            os.dup2(devnull, fd)
        importlib.import_module(module)
    finally:
        with contextlib.suppress(Exception):  # C stdio may buffer what it printed
            ctypes.CDLL(None).fflush(None)
        for fd, copy in saved:
            os.dup2(copy, fd)
            os.close(copy)
        os.close(devnull)
