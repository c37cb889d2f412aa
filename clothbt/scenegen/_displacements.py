"""The scene's initial deformation: slides and swings of a cloth end, folded corners.

Each displacement is one entry of the scene's `cloth.initial` (the hidden helper's move,
`clothbt.config.Perturbation`) plus a rigid prediction of where it takes points of the
spread cloth, which the generator uses to keep the cloth on the table and to place the
features (the simulation then decides where they really are).

Cloth frame: origin at the spread cloth's centre, x along its length; `end` 0 is the
u = 0 end (x = -length / 2), `end` 1 the u = 1 end.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._frames import rotation


@dataclass(frozen=True)
class Displacement:
    """`entry`: the scene's perturbation (moves in the world frame); the rest, in the cloth
    frame, predicts it: points within `radius` of `grasp_xy` turn by `turn` about it and
    move by `move_xy`; for a fold, points on the corner's side of the fold line are
    mirrored across it."""

    kind: str
    entry: dict
    grasp_xy: np.ndarray
    radius: float
    move_xy: np.ndarray = field(default_factory=lambda: np.zeros(2))
    turn: float = 0.0
    fold_line: tuple[np.ndarray, np.ndarray] | None = None  # two points on it
    corner_xy: np.ndarray | None = None

    @property
    def held_travel(self) -> float:
        """m, the farthest a held point travels (the move plus the turn at the radius):
        cloth dragged along, outside the held part, travels less."""
        if self.fold_line is not None:
            return 0.0  # one corner vertex is held: the rest is barely dragged
        return float(np.linalg.norm(self.move_xy)) + self.radius * abs(self.turn)

    def predict(self, points_xy: np.ndarray) -> np.ndarray:
        """(n, 2) cloth-frame points after this displacement (rigid prediction)."""
        points = np.array(points_xy, dtype=float)
        if self.fold_line is not None:
            in_flap = self.in_flap(points)
            points[in_flap] = _mirror(points[in_flap], *self.fold_line)
            return points
        held = np.linalg.norm(points - self.grasp_xy, axis=1) <= self.radius
        turned = (points[held] - self.grasp_xy) @ rotation(self.turn).T + self.grasp_xy
        points[held] = turned + self.move_xy
        return points

    def in_flap(self, points_xy: np.ndarray) -> np.ndarray:
        """For a fold: which cloth-frame points lie on the corner's side of the fold line."""
        if self.fold_line is None or self.corner_xy is None:
            return np.zeros(len(points_xy), dtype=bool)
        a, b = self.fold_line
        return _side(points_xy, a, b) * _side(self.corner_xy[None], a, b)[0] > 0.0


def _side(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = b - a
    return d[0] * (points[:, 1] - a[1]) - d[1] * (points[:, 0] - a[0])


def _mirror(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = (b - a) / np.linalg.norm(b - a)
    offset = points - a
    along = offset @ d
    return a + 2.0 * np.outer(along, d) - offset


def _entry(kind: str, grasp_uv, move_world, **extra) -> dict:
    entry = {"kind": kind, "grasp": [float(grasp_uv[0]), float(grasp_uv[1])],
             "move": [round(float(move_world[0]), 4), round(float(move_world[1]), 4)]}  # fmt: skip
    entry.update(extra)
    return entry


def slide(
    rng: np.random.Generator, end: int, size: np.ndarray, yaw: float, scale: float = 1.0
) -> Displacement:
    """The whole `end` dragged sideways along the table by 10-22 cm (either way), and by up
    to 4 cm outwards or 6 cm inwards (pushed further in, the cloth bunches into folds that
    hide markers); `scale` shrinks the move."""
    length, width = size
    inward = 1.0 if end == 0 else -1.0
    grasp = np.array([(end - 0.5) * length, 0.0])
    radius = float(rng.uniform(0.45, 0.55)) * width
    move = scale * np.array(
        [inward * rng.uniform(-0.04, 0.06), rng.choice([-1, 1]) * rng.uniform(0.1, 0.22)]
    )
    world = rotation(yaw) @ move
    entry = _entry("slide", (end, 0.5), world, radius=round(radius, 4), duration=2.0)
    return Displacement("slide", entry, grasp, radius, move_xy=move)


def swing(
    rng: np.random.Generator, end: int, size: np.ndarray, yaw: float, scale: float = 1.0
) -> Displacement:
    """The `end` turned by 0.3-0.6 rad about its middle (either way), moved sideways by
    5-15 cm and outwards by up to 5 cm, the rest of the cloth dragged along (held still,
    the cloth between would bunch up); `scale` shrinks the turn and the move."""
    length, width = size
    inward = 1.0 if end == 0 else -1.0
    grasp = np.array([(end - 0.5) * length, 0.0])
    radius = float(rng.uniform(0.4, 0.5)) * width
    turn = scale * float(rng.choice([-1, 1]) * rng.uniform(0.3, 0.6))
    move = scale * np.array(
        [-inward * rng.uniform(0.0, 0.05), rng.choice([-1, 1]) * rng.uniform(0.05, 0.15)]
    )
    world = rotation(yaw) @ move
    entry = _entry(
        "swing", (end, 0.5), world, radius=round(radius, 4), turn=round(turn, 4), duration=3.0
    )
    return Displacement("swing", entry, grasp, radius, move_xy=move, turn=turn)


def fold(
    corner_uv: tuple[int, int], legs: tuple[float, float], size: np.ndarray, yaw: float
) -> Displacement:
    """The corner at `corner_uv` lifted and laid over the cloth across the line joining the
    points `legs` (m, along x and y) from it: the flap's markers then face down."""
    cu, cv = corner_uv
    corner = (np.array([cu, cv], float) - 0.5) * size
    inward = np.array([1.0 if cu == 0 else -1.0, 1.0 if cv == 0 else -1.0])
    a = corner + np.array([inward[0] * legs[0], 0.0])
    b = corner + np.array([0.0, inward[1] * legs[1]])
    move = _mirror(corner[None], a, b)[0] - corner
    distance = float(np.linalg.norm(move))
    world = rotation(yaw) @ move
    entry = _entry(
        "fold", (cu, cv), world, lift=round(max(0.1, 0.5 * distance), 4), radius=0.03,
        duration=2.5,
    )  # fmt: skip
    return Displacement("fold", entry, corner, 0.03, move_xy=move, fold_line=(a, b),
                        corner_xy=corner)  # fmt: skip


def fold_cells_covering(
    rng: np.random.Generator, offset_xy: np.ndarray, half_extent: float,
    cell: np.ndarray, grid: tuple[int, int],
) -> int | None:  # fmt: skip
    """How many cells (k) along each edge a corner fold spans so that its flap holds a
    marker `half_extent` m wide around the point `offset_xy` (m from the corner along x and
    y), its crease running along the diamond mesh's diagonals (so the fold holds flat):
    the crease joins the vertices k cells from the corner along both edges and stays in
    the corner's quadrant (k < n / 2 both ways). None when no such fold fits."""
    k_max = min(math.ceil(grid[0] / 2) - 1, math.ceil(grid[1] / 2) - 1)
    need = np.sum((np.asarray(offset_xy) + half_extent) / cell)  # share of the flap used, x k
    k_min = max(2, math.floor(1.15 * need) + 1)
    if k_min > k_max:
        return None
    return int(rng.integers(k_min, k_max + 1))
