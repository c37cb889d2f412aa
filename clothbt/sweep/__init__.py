"""Sweeps: a tree on many scenes and robots, each run a Ray task (`clothbt sweep`).

Ray is imported only when a sweep runs (`clothbt run` does not pay its start-up).
"""

from ._command import sweep as sweep_command
from ._plan import BadScene, RunSpec, SweepSetupError, derive_seed
from ._stats import quantile, wilson_interval
from ._sweep import SweepOptions, SweepOutcome, run_sweep

__all__ = [
    "BadScene",
    "RunSpec",
    "SweepOptions",
    "SweepOutcome",
    "SweepSetupError",
    "derive_seed",
    "quantile",
    "run_sweep",
    "sweep_command",
    "wilson_interval",
]
