"""Loading node plugins: entry points of installed packages, and folders of modules.

An entry point in the group ``clothbt.nodes`` names either a node class (registered under
the entry point's name) or a function ``register(factory)`` that registers several. A
plugin folder holds modules that define ``register_nodes(factory)``, or else node classes,
which are registered under their class names. A plugin that fails to import is reported
and skipped; a duplicate node ID is an error naming both origins.
"""

from __future__ import annotations

import hashlib
import importlib.util
import inspect
import sys
import traceback
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING

from ._errors import RegistrationError
from ._node import TreeNode

if TYPE_CHECKING:
    from ._factory import BehaviorTreeFactory


@dataclass
class PluginFailure:
    source: str  # entry point "name = value" or a file path
    distribution: str | None
    error: str

    def __str__(self) -> str:
        dist = f" (distribution {self.distribution})" if self.distribution else ""
        return f"plugin {self.source}{dist} failed to load: {self.error}"


def _distribution_of(entry_point: metadata.EntryPoint) -> str | None:
    dist = getattr(entry_point, "dist", None)
    if dist is None:
        return None
    return f"{dist.metadata['Name']} {dist.version}"


def load_entry_points(factory: BehaviorTreeFactory, group: str) -> list[PluginFailure]:
    failures: list[PluginFailure] = []
    for entry_point in sorted(metadata.entry_points(group=group), key=lambda e: e.name):
        dist = _distribution_of(entry_point)
        origin = f"entry point '{entry_point.name}' ({dist or entry_point.value})"
        source = f"'{entry_point.name} = {entry_point.value}'"
        try:
            target = entry_point.load()
        except Exception as exc:
            failures.append(PluginFailure(source, dist, _one_line(exc)))
            continue
        _register_target(factory, target, entry_point.name, origin)
    factory.plugin_errors.extend(failures)
    return failures


def _register_target(factory: BehaviorTreeFactory, target, name: str, origin: str) -> None:
    previous = factory._origin
    factory._origin = origin
    try:
        if inspect.isclass(target) and issubclass(target, TreeNode):
            factory.register_node_type(target, name, origin=origin)
        elif callable(target):
            target(factory)
        else:
            raise RegistrationError(
                f"{origin} names {target!r}: expected a node class or a register(factory) function"
            )
    finally:
        factory._origin = previous


def load_directory(factory: BehaviorTreeFactory, directory: Path) -> list[PluginFailure]:
    if not directory.is_dir():
        raise RegistrationError(f"plugin folder {directory} does not exist")
    failures: list[PluginFailure] = []
    for path in sorted(directory.glob("*.py")):
        if path.name.startswith("_"):
            continue
        origin = f"plugin file {path}"
        digest = hashlib.sha1(str(path.resolve()).encode()).hexdigest()[:8]
        module_name = f"clothbt_plugin_{path.stem}_{digest}"
        try:
            spec = importlib.util.spec_from_file_location(module_name, path)
            if spec is None or spec.loader is None:
                raise ImportError(f"cannot import {path} as a module")
            module = importlib.util.module_from_spec(spec)
            sys.modules[module_name] = module
            spec.loader.exec_module(module)
        except Exception as exc:
            sys.modules.pop(module_name, None)
            failures.append(PluginFailure(str(path), None, _one_line(exc)))
            continue
        register = getattr(module, "register_nodes", None)
        if callable(register):
            _register_target(factory, register, path.stem, origin)
            continue
        for value in vars(module).values():
            if (
                inspect.isclass(value)
                and issubclass(value, TreeNode)
                and value.__module__ == module_name
                and not value.__name__.startswith("_")
            ):
                factory.register_node_type(value, origin=origin)
    factory.plugin_errors.extend(failures)
    return failures


def _one_line(exc: BaseException) -> str:
    last = traceback.extract_tb(exc.__traceback__)[-1:] if exc.__traceback__ else []
    where = f" ({last[0].filename}:{last[0].lineno})" if last else ""
    return f"{type(exc).__name__}: {exc}{where}"
