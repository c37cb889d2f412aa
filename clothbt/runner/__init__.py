"""Running a tree: `run(RunRequest(...))` builds what the backend needs, ticks the tree,
and writes the run folder; `RunSetupError` is a user's mistake found before the first tick.

    from clothbt.runner import RunRequest, run
    outcome = run(RunRequest(Path("trees/hello.xml"), backend="none", clock="sim"))
    outcome.status, outcome.folder / "summary.json"
"""

from ._errors import RunSetupError
from ._inputs import located, task_factory
from ._plots import plot_run
from ._preload import preload
from ._progress import ProgressSink, SilentProgress, TextProgress, TickProgress, summary_table
from ._request import DEFAULT_TICK_TIMEOUT_S, MAX_SEED, RunRequest
from ._run import run
from ._run_folder import RunFolder, json_safe
from ._tick_loop import STATUS_MEANINGS, RunOutcome

__all__ = [
    "DEFAULT_TICK_TIMEOUT_S", "MAX_SEED", "STATUS_MEANINGS", "ProgressSink", "RunFolder",
    "RunOutcome", "RunRequest", "RunSetupError", "SilentProgress", "TextProgress",
    "TickProgress", "json_safe", "located", "plot_run", "preload", "run", "summary_table",
    "task_factory",
]  # fmt: skip
