"""Where the features (ArUco markers) sit on the cloth: one near each corner, more along
the long edges, and for hard scenes on the cloth's middle band."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._ranges import FEATURE_INSET, FEATURE_SPACING

CORNERS = ((0, 0), (1, 0), (1, 1), (0, 1))
MARKER_HALF_EXTENT = 0.04  # m: a 6 cm marker with its quiet zone, half of it


@dataclass(frozen=True)
class PlacedFeature:
    """`xy`: m in the cloth frame (spread cloth); `role`: corner, edge or interior;
    `corner`: the corner's uv for a corner feature."""

    xy: np.ndarray
    role: str
    corner: tuple[int, int] | None = None


def place_features(
    rng: np.random.Generator, size: np.ndarray, count: int, interior: int
) -> list[PlacedFeature] | None:
    """`count` features, `interior` of them on the middle band; None if they do not fit
    `FEATURE_SPACING` apart (the caller draws again)."""
    length, width = size
    placed = []
    for cu, cv in CORNERS:
        inset = rng.uniform(*FEATURE_INSET, 2)
        x = -length / 2 + inset[0] if cu == 0 else length / 2 - inset[0]
        y = -width / 2 + inset[1] if cv == 0 else width / 2 - inset[1]
        placed.append(PlacedFeature(np.array([x, y]), "corner", (cu, cv)))
    # the middle band: one on each half of the length, within 5 cm of the centre line
    halves = [(-0.25, -0.06), (0.06, 0.25)]
    for k in range(interior):
        low, high = halves[k % 2]
        xy = np.array([rng.uniform(low, high) * length, rng.uniform(-0.05, 0.05)])
        placed.append(PlacedFeature(xy, "interior"))
    for _ in range(count - len(placed)):
        side = float(rng.choice([-1.0, 1.0]))
        edge_inset = float(rng.uniform(*FEATURE_INSET))
        x = float(rng.uniform(-0.3, 0.3)) * length
        placed.append(PlacedFeature(np.array([x, side * (width / 2 - edge_inset)]), "edge"))
    points = np.array([f.xy for f in placed])
    gaps = np.linalg.norm(points[:, None] - points[None], axis=2) + np.eye(len(points)) * 1e9
    if gaps.min() < FEATURE_SPACING:
        return None
    return placed


def uv_of(feature: PlacedFeature, size: np.ndarray) -> list[float]:
    uv = feature.xy / size + 0.5
    return [round(float(uv[0]), 4), round(float(uv[1]), 4)]


def marker_square(centre_xy: np.ndarray, half: float = MARKER_HALF_EXTENT) -> np.ndarray:
    """(4, 2) corners of a marker's square (with its quiet zone) in the cloth frame."""
    return centre_xy + half * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float)
