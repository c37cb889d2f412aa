"""Where a cloth point given by its uv is, on the deformed triangle mesh.

Textures are interpolated linearly inside each triangle, so the point a marker centre is
drawn at moves with the barycentric combination of its triangle's vertices: this is the
ground truth the camera's estimates are compared with.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def uv_barycentric(
    vertex_uv: np.ndarray, triangles: np.ndarray, uv: Sequence[float]
) -> tuple[np.ndarray, np.ndarray]:
    """The 3 vertex indices of the triangle containing `uv` and their weights."""
    a, b, c = (vertex_uv[triangles[:, k]] for k in range(3))
    point = np.asarray(uv, dtype=float)
    v0, v1, v2 = b - a, c - a, point - a
    denominator = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        w1 = (v2[:, 0] * v1[:, 1] - v1[:, 0] * v2[:, 1]) / denominator
        w2 = (v0[:, 0] * v2[:, 1] - v2[:, 0] * v0[:, 1]) / denominator
    w0 = 1.0 - w1 - w2
    weights = np.column_stack([w0, w1, w2])
    inside = np.flatnonzero(np.all(weights >= -1e-9, axis=1))
    if inside.size == 0:
        raise ValueError(f"uv {tuple(point)} is outside the cloth mesh")
    best = inside[0]
    return triangles[best], weights[best]


def surface_points(
    vertex_uv: np.ndarray, triangles: np.ndarray, uvs: np.ndarray | Sequence[Sequence[float]]
) -> tuple[np.ndarray, np.ndarray]:
    """Precomputed (k, 3) indices and weights of `uvs`: positions are then
    ``(weights[..., None] * vertices[indices]).sum(axis=1)``."""
    pairs = [uv_barycentric(vertex_uv, triangles, uv) for uv in uvs]
    return np.array([i for i, _ in pairs]), np.array([w for _, w in pairs])


def interpolate(vertices: np.ndarray, indices: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """(k, 3) m, world positions of the precomputed surface points."""
    return np.einsum("kj,kjd->kd", weights, vertices[indices])
