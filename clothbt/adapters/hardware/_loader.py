"""Building the real robot from the adapter classes named in the robot file.

Everything that can be checked before touching a device is checked first, for all four
devices at once (import paths, Protocol methods, constructor options), so one run of
`clothbt run --backend hardware` lists every mistake in the `hardware:` section.
"""

from __future__ import annotations

import contextlib
import difflib
import importlib
import inspect
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from clothbt.adapters import Arm, Clock, FeatureSensor, Gripper, MobileBase
from clothbt.config import HardwareConfig

from ._errors import HardwareConfigError
from ._protocol_check import protocol_problems
from ._watchdog import SafetyWatchdog

# device key in the YAML -> (Protocol, robot-file section passed as `config`)
DEVICES: dict[str, tuple[type, str | None]] = {
    "base": (MobileBase, "base"),
    "arm": (Arm, "arm"),
    "gripper": (Gripper, "gripper"),
    "features": (FeatureSensor, None),
}
INJECTED = ("config", "robot", "scene", "clock")


@dataclass
class HardwareAdapters:
    """The robot's adapters for one run. `base` and `arm` are the watchdog's guarded
    proxies: every command goes through it. `close()` stops the robot, then closes each
    adapter that has a `close()` method."""

    base: MobileBase
    arm: Arm
    gripper: Gripper
    features: FeatureSensor
    clock: Clock
    watchdog: SafetyWatchdog
    devices: dict[str, Any] = field(default_factory=dict)  # the raw adapters, by key

    def close(self) -> None:
        self.watchdog.stop_thread()
        self.watchdog.stop_robot("adapters closed")
        for adapter in self.devices.values():
            closer = getattr(adapter, "close", None)
            if callable(closer):
                closer()

    def __enter__(self) -> HardwareAdapters:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def build_hardware_adapters(
    robot: Any,
    *,
    scene: Any = None,
    clock: Clock | None = None,
    start_watchdog: bool = True,
) -> HardwareAdapters:
    """Import, check and create the adapters named in `robot.hardware`.

    robot: a `clothbt.config.RobotConfig` with a `hardware:` section (`HardwareConfig`).
    scene: the SceneConfig, passed to constructors that take `scene`.
    clock: the run's clock (default: a wall clock), passed to constructors taking `clock`.
    start_watchdog: start the watchdog's background thread (the runner then calls
      `watchdog.kick()` every tick); False leaves checking to `watchdog.check()`.
    Raises `HardwareConfigError` naming the file, the field and the fix.
    """
    source = str(getattr(robot, "source_file", "") or "")
    hardware = getattr(robot, "hardware", None)
    if hardware is None:
        raise HardwareConfigError(
            [("hardware", "missing: --backend hardware needs a 'hardware:' section naming the "
              "base, arm, gripper and features adapters (see docs/hardware-adapters.md)")],
            source,
        )  # fmt: skip
    if not isinstance(hardware, HardwareConfig):
        hardware = HardwareConfig.model_validate(hardware)
    if clock is None:
        from clothbt.bt import WallClock

        clock = WallClock()
    injected = {"robot": robot, "scene": scene, "clock": clock}

    problems: list[tuple[str, str]] = []
    plans: dict[str, tuple[Callable[..., Any], dict[str, Any]]] = {}
    for key, (protocol, section) in DEVICES.items():
        where = f"hardware.{key}"
        path = getattr(hardware, key)
        try:
            factory = import_object(path)
        except LookupError as exc:
            problems.append((where, str(exc)))
            continue
        if inspect.isclass(factory):
            missing = protocol_problems(factory, protocol, is_class=True)
            problems += [(where, f"{path} {text}") for text in missing]
        options = dict(getattr(hardware.options, key))
        config = getattr(robot, section, None) if section else None
        kwargs, option_problems = _constructor_arguments(
            factory, path, options, {**injected, "config": config}, key
        )
        problems += option_problems
        plans[key] = (factory, kwargs)
    if problems:
        raise HardwareConfigError(problems, source)

    devices: dict[str, Any] = {}
    try:
        for key, (factory, kwargs) in plans.items():
            devices[key] = _create(factory, kwargs, key, getattr(hardware, key), source)
            protocol = DEVICES[key][0]
            missing = protocol_problems(devices[key], protocol)
            if missing:
                raise HardwareConfigError(
                    [(f"hardware.{key}", f"{getattr(hardware, key)} {t}") for t in missing], source
                )
    except BaseException:
        _close_quietly(devices)
        raise

    watchdog = SafetyWatchdog(
        devices["base"],
        devices["arm"],
        clock,
        tick_timeout_s=hardware.watchdog_timeout_s,
        command_timeout_s=hardware.command_timeout_s,
    )
    if start_watchdog:
        watchdog.start(hardware.watchdog_period_s)
    return HardwareAdapters(
        base=watchdog.base,
        arm=watchdog.arm,
        gripper=devices["gripper"],
        features=devices["features"],
        clock=clock,
        watchdog=watchdog,
        devices=devices,
    )


def import_object(path: str) -> Any:
    """The object named by 'package.module:Name' (Name may be dotted); LookupError with
    the fix otherwise."""
    module_name, _, qualname = path.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name and (module_name == exc.name or module_name.startswith(exc.name + ".")):
            raise LookupError(
                f"cannot import '{module_name}': no module named '{exc.name}'. Install the "
                f"package that provides it into this Python ({sys.executable} -m pip install "
                "-e PATH/TO/PACKAGE) or fix the path"
            ) from None
        raise LookupError(f"importing '{module_name}' failed: {_one_line(exc)}") from None
    except Exception as exc:
        raise LookupError(f"importing '{module_name}' raised {_one_line(exc)}") from None
    value: Any = module
    for part in qualname.split("."):
        if not hasattr(value, part):
            names = [n for n in dir(value) if not n.startswith("_")]
            close = difflib.get_close_matches(part, names, n=3)
            hint = f"; did you mean {', '.join(repr(c) for c in close)}?" if close else ""
            where = getattr(module, "__file__", module_name)
            raise LookupError(f"'{module_name}' ({where}) has no attribute '{part}'{hint}")
        value = getattr(value, part)
    if not callable(value):
        raise LookupError(f"'{path}' is a {type(value).__name__}, not a class or factory function")
    return value


def _constructor_arguments(
    factory: Callable[..., Any], path: str, options: dict[str, Any], injected: dict, key: str
) -> tuple[dict[str, Any], list[tuple[str, str]]]:
    problems = []
    for name in INJECTED:
        if name in options:
            problems.append(
                (f"hardware.options.{key}.{name}", "reserved: clothbt passes it itself; remove it")
            )
    try:
        signature = inspect.signature(factory)
    except (TypeError, ValueError):
        return options, problems
    parameters = signature.parameters
    takes_any = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters.values())
    kwargs = dict(options)
    for name in INJECTED:
        if name in parameters:
            kwargs[name] = injected[name]
    try:
        signature.bind(**kwargs)
    except TypeError as exc:
        shown = ", ".join(
            str(p) for p in parameters.values() if p.name not in INJECTED and p.name != "self"
        )
        given = ", ".join(sorted(options)) or "none"
        problems.append(
            (f"hardware.options.{key}", f"{path}({shown}) cannot take the options given "
             f"({given}): {exc}")
        )  # fmt: skip
    if not takes_any:
        unknown = [name for name in options if name not in parameters]
        if unknown and not problems:
            problems.append((f"hardware.options.{key}", f"{path} has no parameter {unknown}"))
    return kwargs, problems


def _create(factory: Callable[..., Any], kwargs: dict, key: str, path: str, source: str) -> Any:
    try:
        return factory(**kwargs)
    except Exception as exc:
        shown = {k: v for k, v in kwargs.items() if k not in INJECTED}
        raise HardwareConfigError(
            [(f"hardware.{key}", f"creating {path}({_kwargs_text(shown)}) raised {_one_line(exc)}: "
              "is the device on, reachable and configured as in hardware.options?")],
            source,
        ) from exc  # fmt: skip


def _kwargs_text(kwargs: dict[str, Any]) -> str:
    return ", ".join(f"{k}={v!r}" for k, v in kwargs.items())


def _one_line(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"


def _close_quietly(devices: dict[str, Any]) -> None:
    for adapter in devices.values():
        for name in ("stop", "close"):
            method = getattr(adapter, name, None)
            if callable(method):
                with contextlib.suppress(Exception):  # already failing: report the first error
                    method()
