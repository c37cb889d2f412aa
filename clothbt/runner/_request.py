"""What a run is asked to do: `RunRequest`, and its checks (every bad value is a
`RunSetupError` naming the option and the range it must be in)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from ._errors import RunSetupError

BACKENDS = ("sim", "hardware", "none")
FEATURE_SOURCES = ("camera", "ground_truth")
CLOCKS = ("wall", "sim")

MAX_SEED = 2**32 - 1
RATE_HZ_RANGE = (0.01, 10_000.0)  # Hz: slower stalls the run, faster is not a real rate
MAX_TIME_S = 1e6  # s: about 11.5 days
MAX_NOISE_M = 1.0  # m of feature noise std: beyond it nothing is measured any more
MAX_TICK_TIMEOUT_S = 86_400.0
DEFAULT_TICK_TIMEOUT_S = 30.0  # s a single tick may take before the watchdog stops the run


@dataclass(frozen=True)
class RunRequest:
    """Everything `clothbt.runner.run()` needs; the CLI's `clothbt run` options, one to one.

    Relative robot and scene paths that do not exist in the working directory are looked
    up among the files clothbt ships (`robots/`, `scenes/`).
    """

    tree_file: Path
    tree_id: str | None = None  # --tree ID; None: main_tree_to_execute
    backend: str = "sim"  # "sim" | "hardware" | "none"
    robot_file: Path = Path("robots/a1_gluon.yaml")
    scene_file: Path = Path("scenes/large_cloth.yaml")
    features: str = "camera"  # "camera" | "ground_truth" (sim)
    seed: int | None = None  # None: the scene's seed
    max_time_s: float | None = None
    max_ticks: int | None = None
    rate_hz: float | None = None
    dropout: float = 0.0
    noise_m: float = 0.0
    gui: bool = False
    video: bool = False
    out_dir: Path | None = None  # None: runs/<timestamp>-<tree>/
    clock: str = "wall"  # backend "none": "wall" | "sim"
    plugin_dirs: tuple[Path, ...] = ()
    groot_port: int | None = None  # --groot [PORT]: serve Groot2 on PORT (PUB on PORT+1)
    groot_bind: str = "127.0.0.1"
    tick_timeout_s: float | None = None  # per-tick watchdog; None: DEFAULT_TICK_TIMEOUT_S

    @property
    def effective_tick_timeout_s(self) -> float:
        return DEFAULT_TICK_TIMEOUT_S if self.tick_timeout_s is None else self.tick_timeout_s


def check_request(request: RunRequest) -> None:
    """Raise `RunSetupError` for the first option outside its range."""
    _one_of("--backend", request.backend, BACKENDS)
    _one_of("--features", request.features, FEATURE_SOURCES)
    _one_of("--clock", request.clock, CLOCKS)
    if request.tree_id is not None and not request.tree_id.strip():
        raise RunSetupError("--tree: the tree ID is empty; give the ID of a <BehaviorTree>")
    if request.seed is not None:
        _integer("--seed", request.seed, 0, MAX_SEED)
    if request.max_ticks is not None:
        _integer("--max-ticks", request.max_ticks, 1, None)
    if request.max_time_s is not None:
        _number("--max-time", request.max_time_s, 0.0, MAX_TIME_S, "s", low_open=True)
    if request.rate_hz is not None:
        _number("--rate", request.rate_hz, *RATE_HZ_RANGE, "Hz")
    _number("--dropout", request.dropout, 0.0, 0.99, "")
    _number("--noise", request.noise_m, 0.0, MAX_NOISE_M, "m")
    if request.tick_timeout_s is not None:
        _number("--tick-timeout", request.tick_timeout_s, 0.0, MAX_TICK_TIMEOUT_S, "s",
                low_open=True)  # fmt: skip
    if request.groot_port is not None:
        _integer("--groot", request.groot_port, 1, 65534)
    if request.backend != "sim":
        for flag, given in (("--gui", request.gui), ("--video", request.video)):
            if given:
                raise RunSetupError(f"{flag} needs --backend sim (got --backend {request.backend})")


def _one_of(option: str, value: str, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise RunSetupError(f"{option}: expected one of {', '.join(allowed)} (got {value!r})")


def _integer(option: str, value: object, low: int, high: int | None) -> None:
    if isinstance(value, bool) or not isinstance(value, int):
        raise RunSetupError(f"{option}: expected a whole number (got {value!r})")
    if value < low or (high is not None and value > high):
        bound = f"between {low} and {high}" if high is not None else f">= {low}"
        raise RunSetupError(f"{option}: must be {bound} (got {value})")


def _number(
    option: str, value: object, low: float, high: float, unit: str, *, low_open: bool = False
) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise RunSetupError(f"{option}: expected a number (got {value!r})")
    unit = f" {unit}" if unit else ""
    if not math.isfinite(value):
        raise RunSetupError(f"{option}: must be a finite number (got {value})")
    too_low = value <= low if low_open else value < low
    if too_low or value > high:
        opening = "(" if low_open else "["
        bounds = f"{opening}{low:g}, {high:g}]{unit}"
        raise RunSetupError(f"{option}: must be in {bounds} (got {value:g})")
