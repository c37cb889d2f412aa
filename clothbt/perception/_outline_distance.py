"""How far apart two outlines (closed polygons) are: distances from points along one to
the other's boundary."""

from __future__ import annotations

import numpy as np


def resample_boundary(outline_xy: np.ndarray, spacing_m: float) -> np.ndarray:
    """(k, 2) points along the closed polygon `outline_xy`, at most `spacing_m` apart
    (every vertex included)."""
    outline = np.asarray(outline_xy, float).reshape(-1, 2)
    ends = np.roll(outline, -1, axis=0)
    points = []
    for a, b in zip(outline, ends, strict=True):
        count = max(1, int(np.ceil(np.linalg.norm(b - a) / spacing_m)))
        t = np.arange(count)[:, None] / count
        points.append(a + t * (b - a))
    return np.concatenate(points) if points else np.zeros((0, 2))


def distances_to_boundary(points_xy: np.ndarray, outline_xy: np.ndarray) -> np.ndarray:
    """(k,) m from each point to the nearest point of the closed polygon's boundary."""
    points = np.asarray(points_xy, float).reshape(-1, 1, 2)
    a = np.asarray(outline_xy, float).reshape(1, -1, 2)
    ab = np.roll(a, -1, axis=1) - a
    t = np.clip(np.sum((points - a) * ab, axis=2) / np.maximum(np.sum(ab * ab, axis=2), 1e-18),
                0.0, 1.0)  # fmt: skip
    nearest = a + t[:, :, None] * ab
    return np.min(np.linalg.norm(points - nearest, axis=2), axis=1)


def outline_errors(perceived_xy: np.ndarray, truth_xy: np.ndarray, spacing_m: float = 0.005):
    """(perceived -> truth, truth -> perceived) distances (m) of points along each outline
    to the other's boundary: their maxima bound how far the two boundaries are apart."""
    to_truth = distances_to_boundary(resample_boundary(perceived_xy, spacing_m), truth_xy)
    to_perceived = distances_to_boundary(resample_boundary(truth_xy, spacing_m), perceived_xy)
    return to_truth, to_perceived


def missing_from(expected_outline_xy: np.ndarray, contains, spacing_m: float = 0.02) -> np.ndarray:
    """(m, 2) points of the expected region (e.g. the spread cloth) on a grid `spacing_m`
    apart that `contains(points) -> bool mask` says are not covered: for a folded corner,
    the part of the spread cloth the fold took away."""
    outline = np.asarray(expected_outline_xy, float).reshape(-1, 2)
    low, high = outline.min(axis=0), outline.max(axis=0)
    xs = np.arange(low[0] + 0.5 * spacing_m, high[0], spacing_m)
    ys = np.arange(low[1] + 0.5 * spacing_m, high[1], spacing_m)
    grid = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
    inside = _inside(grid, outline)
    expected = grid[inside]
    return expected[~np.asarray(contains(expected), dtype=bool)]


def _inside(points: np.ndarray, outline: np.ndarray) -> np.ndarray:
    a, b = outline, np.roll(outline, -1, axis=0)
    px, py = points[:, 0:1], points[:, 1:2]
    straddles = (a[:, 1] > py) != (b[:, 1] > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing_x = a[:, 0] + (py - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return np.count_nonzero(straddles & (px < crossing_x), axis=1) % 2 == 1
