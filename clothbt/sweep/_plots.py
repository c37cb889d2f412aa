"""DIR/success_by_parameter.png (success against each drawn parameter, Wilson 95 % bars)
and DIR/time_histogram.png."""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ._stats import quantile, wilson_interval

PARAMETERS = (
    ("cloth_area_m2", "cloth area (m$^2$)"),
    ("table_depth_m", "table depth (m)"),
    ("displacement", "displacement kind"),
)
MAX_BINS = 5


def _bins(values: list[Any]) -> list[tuple[str, Any]]:
    """(label, test) per bin: each value when there are few, else equal-count ranges."""
    distinct = sorted(set(values), key=lambda v: (isinstance(v, str), v))
    if len(distinct) <= MAX_BINS or isinstance(distinct[0], str):
        return [(f"{v:g}" if isinstance(v, float) else str(v), v) for v in distinct]
    cuts = (quantile(values, i / MAX_BINS) for i in range(MAX_BINS + 1))
    edges = sorted({cut for cut in cuts if cut is not None})
    return [
        (f"{lo:.2f}-{hi:.2f}", (lo, hi, i == len(edges) - 2))
        for i, (lo, hi) in enumerate(itertools.pairwise(edges))
    ]


def _in_bin(value: Any, test: Any) -> bool:
    if isinstance(test, tuple):
        lo, hi, last = test
        return lo <= value <= hi if last else lo <= value < hi
    return value == test


def plot_sweep(out_dir: Path, records: Sequence[dict[str, Any]]) -> list[Path]:
    if not records:
        return []
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    figure, axes = plt.subplots(1, len(PARAMETERS), figsize=(4.2 * len(PARAMETERS), 3.6))
    for axis, (key, label) in zip(axes, PARAMETERS, strict=True):
        rows = [r for r in records if (r.get("params") or {}).get(key) is not None]
        values = [r["params"][key] for r in rows]
        names, rates, low, high = [], [], [], []
        for name, test in _bins(values) if values else []:
            inside = [r for r in rows if _in_bin(r["params"][key], test)]
            k, n = sum(1 for r in inside if r.get("success")), len(inside)
            lo, hi = wilson_interval(k, n)
            names.append(f"{name}\n(n={n})")
            rates.append(k / n if n else 0.0)
            low.append(max(0.0, rates[-1] - lo))  # rounding can put the bound past the rate
            high.append(max(0.0, hi - rates[-1]))
        positions = range(len(names))
        axis.bar(positions, rates, color="#4c72b0", yerr=[low, high], capsize=4)
        axis.set_xticks(list(positions), names, fontsize=8)
        axis.set_ylim(0, 1.05)
        axis.set_xlabel(label)
        axis.set_ylabel("success rate")
    figure.suptitle("success against the drawn parameters (bars: Wilson 95 % interval)")
    figure.tight_layout()
    path = out_dir / "success_by_parameter.png"
    figure.savefig(path, dpi=100)
    plt.close(figure)
    written.append(path)

    figure, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    for axis, key, label in (
        (axes[0], "sim_time_s", "sim time (s)"),
        (axes[1], "wall_time_s", "wall time (s)"),
    ):
        for success, colour, name in ((True, "#55a868", "success"), (False, "#c44e52", "not")):
            data = [
                float(r[key])
                for r in records
                if bool(r.get("success")) is success and r.get(key) is not None
            ]
            if data:
                axis.hist(
                    data, bins=min(20, max(5, len(data))), color=colour, alpha=0.7, label=name
                )
        axis.set_xlabel(label)
        axis.set_ylabel("runs")
        if axis.get_legend_handles_labels()[0]:
            axis.legend(fontsize=8)
    figure.tight_layout()
    path = out_dir / "time_histogram.png"
    figure.savefig(path, dpi=100)
    plt.close(figure)
    written.append(path)
    return written
