"""Planar polygon geometry for the perceived cloth region (pure numpy).

A polygon is an (n, 2) array of vertices in metres (world xy), closed implicitly (the last
vertex joins the first). Counter-clockwise polygons have positive signed area.
"""

from __future__ import annotations

import numpy as np


def signed_area(polygon_xy: np.ndarray) -> float:
    """m^2, positive for a counter-clockwise polygon (shoelace formula)."""
    p = np.asarray(polygon_xy, dtype=float)
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def counter_clockwise(polygon_xy: np.ndarray) -> np.ndarray:
    """The polygon with its vertices in counter-clockwise order."""
    p = np.asarray(polygon_xy, dtype=float)
    return p if signed_area(p) >= 0.0 else p[::-1].copy()


def contains(polygon_xy: np.ndarray, points_xy: np.ndarray) -> np.ndarray:
    """(m,) bool: which points lie inside the polygon (even-odd rule; any orientation)."""
    p = np.asarray(polygon_xy, dtype=float)
    q = np.asarray(points_xy, dtype=float).reshape(-1, 2)
    a, b = p, np.roll(p, -1, axis=0)
    qx, qy = q[:, 0:1], q[:, 1:2]  # (m, 1) against (n,) edges
    straddles = (a[:, 1] > qy) != (b[:, 1] > qy)
    dy = np.where(b[:, 1] == a[:, 1], 1.0, b[:, 1] - a[:, 1])
    x_cross = a[:, 0] + (qy - a[:, 1]) * (b[:, 0] - a[:, 0]) / dy
    crossings = np.count_nonzero(straddles & (qx < x_cross), axis=1)
    return crossings % 2 == 1


def distance_to_boundary(polygon_xy: np.ndarray, points_xy: np.ndarray) -> np.ndarray:
    """(m,) m, distance from each point to the nearest edge of the polygon."""
    p = np.asarray(polygon_xy, dtype=float)
    q = np.asarray(points_xy, dtype=float).reshape(-1, 2)
    a, b = p, np.roll(p, -1, axis=0)
    edge = b - a  # (n, 2)
    length2 = np.maximum(np.einsum("nd,nd->n", edge, edge), 1e-18)
    rel = q[:, None, :] - a[None, :, :]  # (m, n, 2)
    t = np.clip(np.einsum("mnd,nd->mn", rel, edge) / length2, 0.0, 1.0)
    nearest = a[None, :, :] + t[..., None] * edge[None, :, :]
    return np.min(np.linalg.norm(q[:, None, :] - nearest, axis=2), axis=1)


def sample_inside(polygon_xy: np.ndarray, spacing_m: float) -> np.ndarray:
    """(m, 2) m: the points of a square grid of `spacing_m` that lie inside the polygon
    (the grid is aligned to multiples of the spacing, so samples are stable as the
    outline changes a little)."""
    if not spacing_m > 0.0:
        raise ValueError(f"spacing must be > 0 m, got {spacing_m}")
    p = np.asarray(polygon_xy, dtype=float)
    low = np.floor(p.min(axis=0) / spacing_m) * spacing_m
    high = p.max(axis=0)
    xs = np.arange(low[0], high[0] + spacing_m, spacing_m)
    ys = np.arange(low[1], high[1] + spacing_m, spacing_m)
    grid = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
    return grid[contains(p, grid)]
