"""How the cloth follows a grasped point: a directional diminishing-rigidity model.

Berenson's diminishing rigidity (IROS 2013; `deformation.diminishing_rigidity`) says a
point d metres from the grasp moves exp(-d / L) as far as the gripper. Measured on the
simulated cloth lying on a high-friction table, the length L depends strongly on where the
point lies relative to the drag (benchmarks/bench_follow_model.py):

- behind the grasp (the gripper pulls away from it) the cloth is in tension and slides as a
  whole: points a metre behind still follow at 0.5-0.7;
- beside the drag, the follow decays over about half a metre;
- ahead of the grasp (the gripper pushes towards it) the cloth buckles: it decays over a
  quarter of a metre.

So w(r, c) = exp(-r / L(c) - f(c) (r / R)^2), r the distance (m) to the grasp point and c
the cosine of the angle between the drag direction and the direction from the grasp to the
point; log L is interpolated linearly in c between `pull_length` (c = -1), `side_length`
(c = 0) and `push_length` (c = 1), and `range_length` R cuts the far cloth off, fully ahead
of the drag (f(1) = 1), a quarter as much behind it (f(-1) = 1/4). At the grasp point
itself w = 1 (fixed-point contact).

The defaults are shorter than a fit to the spread cloth: there the cloth behind a pull is
taut, but a deformed cloth (an end slid towards the middle, a bend) is slack between the
grasp and a far feature, which then does not follow until the slack is taken up (measured
in full runs: grasps at the middle of a 1.4 m cloth did not move its ends at all). A model
that trusts the far field picks distant grasps that then stagnate; this one prefers grasps
near the lagging features and pulls from afar only when nothing nearer is in reach. The
deformation controller's Broyden update corrects the prior online.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FollowModel:
    """Lengths in m (see the module docstring); `release_keep` is the fraction of a drag
    the cloth keeps once let go (the stretched cloth springs back a little)."""

    pull_length: float = 0.8
    side_length: float = 0.45
    push_length: float = 0.35
    range_length: float = 0.9
    release_keep: float = 0.85

    def __post_init__(self) -> None:
        for name in ("pull_length", "side_length", "push_length", "range_length"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"FollowModel.{name} must be > 0 m, got {getattr(self, name)}")

    def weights(
        self, points_xy: np.ndarray, grasp_xy: np.ndarray, direction_xy: np.ndarray
    ) -> np.ndarray:
        """(m,) fraction of a drag of the grasp point along `direction_xy` that each point
        (m, 2) follows, while the gripper holds the cloth."""
        points = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        offset = points - np.asarray(grasp_xy, dtype=float)
        r = np.linalg.norm(offset, axis=1)
        u = np.asarray(direction_xy, dtype=float)
        norm = float(np.linalg.norm(u))
        if norm < 1e-12:
            return self.weight_at(r, np.zeros_like(r))
        c = np.where(r > 1e-9, offset @ (u / norm) / np.maximum(r, 1e-9), 0.0)
        return self.weight_at(r, c)

    def weight_at(self, r: np.ndarray, c: np.ndarray) -> np.ndarray:
        """The follow weight at distance r (m) and cosine c (see the module docstring)."""
        length = np.exp(np.interp(c, [-1.0, 0.0, 1.0], self._log_lengths))
        cut = 0.25 + 0.375 * (1.0 + c)  # 1/4 behind the drag, 1 ahead of it
        return np.exp(-r / length - cut * (r / self.range_length) ** 2)

    def weights_fan(
        self, points_xy: np.ndarray, grasps_xy: np.ndarray, directions_xy: np.ndarray
    ) -> np.ndarray:
        """(g, u, m): `weights` for every grasp point (g, 2) and unit direction (u, 2)."""
        points = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        grasps = np.asarray(grasps_xy, dtype=float).reshape(-1, 2)
        directions = np.asarray(directions_xy, dtype=float).reshape(-1, 2)
        offset = points[None, :, :] - grasps[:, None, :]  # (g, m, 2)
        r = np.linalg.norm(offset, axis=2)  # (g, m)
        c = np.einsum("gmd,ud->gum", offset, directions) / np.maximum(r, 1e-9)[:, None, :]
        c = np.where(r[:, None, :] > 1e-9, c, 0.0)
        return self.weight_at(np.broadcast_to(r[:, None, :], c.shape), c)

    @property
    def _log_lengths(self) -> np.ndarray:
        return np.log([self.pull_length, self.side_length, self.push_length])

    def displacements(
        self, points_xy: np.ndarray, grasp_xy: np.ndarray, drag_xy: np.ndarray
    ) -> np.ndarray:
        """(m, 2) m: predicted motion of each point when the grasp point is dragged by
        `drag_xy` (m) and held there."""
        drag = np.asarray(drag_xy, dtype=float)
        return self.weights(points_xy, grasp_xy, drag)[:, None] * drag[None, :]

    def jacobian(self, points_xy: np.ndarray, grasp_xy: np.ndarray,
                 direction_xy: np.ndarray) -> np.ndarray:  # fmt: skip
        """(2m, 2) the deformation Jacobian prior d(points)/d(grasp) for drags along
        `direction_xy`: diag blocks w_i I (the rigidity prior with directional lengths)."""
        w = self.weights(points_xy, grasp_xy, direction_xy)
        return np.kron(w[:, None], np.eye(2))
