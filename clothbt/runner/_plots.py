"""Plots of a run folder: feature error against time (the paper's Figs. 4-5) and a
top-down view of the base path with the cloth outline at start and end (Fig. 6).

Drawn from the files of the run folder only, so `clothbt plot RUN_DIR` can redraw them.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ._time_series import read_time_series


def pyplot():
    import matplotlib

    matplotlib.use("Agg")  # headless: files only
    import matplotlib.pyplot as plt

    return plt


def plot_run(folder: str | Path) -> list[Path]:
    """Draw every plot the folder's files allow; returns the files written."""
    folder = Path(folder)
    written = []
    series_path = folder / "time_series.csv"
    if series_path.is_file():
        series = read_time_series(series_path)
        if series.get("t"):
            written.append(plot_feature_error(series, folder / "feature_error.png",
                                              _tolerance(folder)))  # fmt: skip
            geometry_path = folder / "geometry.json"
            if geometry_path.is_file():
                geometry = json.loads(geometry_path.read_text())
                written.append(plot_top_down(series, geometry, folder / "top_down.png"))
    return written


def _tolerance(folder: Path) -> float | None:
    summary = folder / "summary.json"
    if summary.is_file():
        return json.loads(summary.read_text()).get("tolerance_m")
    return None


def plot_feature_error(series: dict[str, list], path: Path, tolerance: float | None) -> Path:
    plt = pyplot()
    t = np.asarray(series["t"])
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    top.plot(t, series["error"], label="measured", color="tab:blue")
    if "gt_error" in series:
        top.plot(t, series["gt_error"], label="ground truth", color="tab:orange", alpha=0.8)
    top.set_ylabel("stacked feature error (m)")
    top.legend(loc="upper right")
    top.grid(alpha=0.3)
    for name in series:
        if name.endswith("_error") and name.startswith("f"):
            bottom.plot(t, series[name], label=f"feature {name[1:-6]}")
    if tolerance:
        bottom.axhline(tolerance, color="grey", linestyle="--", label="tolerance")
    bottom.set_xlabel("time (s)")
    bottom.set_ylabel("feature error (m)")
    bottom.legend(loc="upper right", ncol=2, fontsize=8)
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot_top_down(series: dict[str, list], geometry: dict, path: Path) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 6))
    table = geometry.get("table_corners")
    if table:
        corners = np.asarray([*table, table[0]])
        ax.plot(corners[:, 0], corners[:, 1], color="saddlebrown", label="table")
    for key, style, label in (("cloth_start", "r--", "cloth at start"),
                              ("cloth_end", "g-", "cloth at end")):  # fmt: skip
        outline = geometry.get(key)
        if outline:
            ring = np.asarray([*outline, outline[0]])
            ax.plot(ring[:, 0], ring[:, 1], style, label=label)
    targets = geometry.get("targets", {})
    if targets:
        xy = np.asarray(list(targets.values()))
        ax.scatter(xy[:, 0], xy[:, 1], marker="x", color="black", label="targets", zorder=5)
    x = np.asarray(series["base_x"])
    y = np.asarray(series["base_y"])
    ax.plot(x, y, color="tab:blue", label="base path")
    stands = geometry.get("standing_positions", [])
    if stands:
        s = np.asarray(stands)
        ax.scatter(s[:, 0], s[:, 1], color="tab:purple", s=60, label="standing positions",
                   zorder=6)  # fmt: skip
        for pose in stands:
            ax.arrow(pose[0], pose[1], 0.1 * math.cos(pose[2]), 0.1 * math.sin(pose[2]),
                     head_width=0.03, color="tab:purple")  # fmt: skip
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
