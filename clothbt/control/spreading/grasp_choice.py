"""Where to stand and where to grasp next: any reachable point of the perceived cloth,
ranked by how much a drag from there is predicted to bring the lagging features home.

For every standing stop and every candidate grasp point it reaches (points sampled in the
cloth's perceived region, and the features themselves), and for a fan of drag directions,
the follow model predicts each feature's motion for a drag of length m; m is the
least-squares best length for the stacked feature errors, bounded by the arm's reach and
the table's edge. The gain is the drop of the task cost (the squared excess of each
feature's error over `aim`, summed), and the score is the gain per second of the time the
action takes (walking there if the stop changes, grasping, dragging). A feature beyond
reach from every stop is thereby handled like any other: the best grasp is the reachable
point whose drag brings it nearest its target (and into reach: pull-to-reach).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..table import TableTop
from .follow import FollowModel
from .polygon import contains, distance_to_boundary, sample_inside
from .stops import StandingStop


@dataclass(frozen=True)
class ClothState:
    """What the planner knows of the cloth now.

    feature_ids: (k,) scene feature ids; feature_xy: (k, 2) m, world, NaN where unknown;
    target_xy: (k, 2) m; outline_xy: (n, 2) m, the perceived cloth region (closed polygon);
    tolerance: m, per feature.
    """

    feature_ids: tuple[int, ...]
    feature_xy: np.ndarray
    target_xy: np.ndarray
    outline_xy: np.ndarray
    tolerance: float

    @property
    def known(self) -> np.ndarray:
        return np.all(np.isfinite(self.feature_xy), axis=1)

    def errors(self) -> np.ndarray:
        """(k,) m, distance of each feature to its target (NaN where unknown)."""
        return np.linalg.norm(self.feature_xy - self.target_xy, axis=1)


@dataclass(frozen=True)
class PlannerSettings:
    """aim: fraction of the tolerance the plan drives errors below (margin for the spring
    back on release and the camera's noise). Candidate grasp points: every `spacing` m in
    the cloth region, at least `edge_margin` m inside the table top and `cloth_margin` m
    inside the outline, `reach_margin` m inside the arm's reach. Times (s) and speeds (m/s)
    estimate how long an action takes. `min_gain`: m^2, smaller predicted gains are not
    worth a grasp (1e-5: a feature 3 mm nearer, at the end). `control_weight`: a feature
    whose follow weight is at least this is regulated by the deformation controller."""

    aim: float = 0.5
    spacing: float = 0.04
    edge_margin: float = 0.03
    cloth_margin: float = 0.02
    reach_margin: float = 0.04
    directions: int = 24
    grasp_time: float = 10.0
    walk_overhead: float = 4.0
    walk_speed: float = 0.25
    drag_speed: float = 0.04
    min_gain: float = 1e-5
    control_weight: float = 0.25
    max_drag: float = 0.6


def planner_settings_for_base(base: Any, **overrides: Any) -> PlannerSettings:
    """PlannerSettings whose walking times fit the robot's base (`base` duck typed as
    `clothbt.config.BaseConfig`, via the MPC's settings): a walk runs at three quarters of
    the MPC's cruise speed (it accelerates, slows down, rounds corners) after an overhead
    of 3 s, plus, for a base that cannot strafe, two quarter turns at the cruise yaw rate
    and the straight final approach."""
    from ..mpc import mpc_settings_for_base

    mpc = mpc_settings_for_base(base)
    overhead = 3.0
    if mpc.heading_follows_path:
        overhead += math.pi / mpc.cruise_yaw_rate + mpc.approach_distance / mpc.cruise_speed
    fields = {"walk_speed": 0.75 * mpc.cruise_speed, "walk_overhead": overhead, **overrides}
    return dataclasses.replace(PlannerSettings(), **fields)


@dataclass(frozen=True)
class GraspPlan:
    """stop: where to stand; grasp_xy: (2,) m, where to grasp; drag_xy: (2,) m, the drag the
    model rates best; controlled: ids of the features to regulate from this grasp (follow
    weight >= control_weight, or the lagging feature); weights: their follow weights (the
    deformation Jacobian prior); cost, predicted_cost: m^2 before and after; seconds: the
    estimated duration; at_feature: the feature the grasp point is on, or None."""

    stop: StandingStop
    grasp_xy: np.ndarray
    drag_xy: np.ndarray
    controlled: tuple[int, ...]
    weights: tuple[float, ...]
    cost: float
    predicted_cost: float
    seconds: float
    at_feature: int | None = None
    lagging: tuple[int, ...] = field(default_factory=tuple)

    @property
    def gain(self) -> float:
        return self.cost - self.predicted_cost


def task_cost(errors: np.ndarray, aim_m: float) -> float:
    """m^2: sum over features of the squared excess of the error (m) over `aim_m`."""
    excess = np.maximum(np.asarray(errors, dtype=float) - aim_m, 0.0)
    return float(np.sum(excess * excess))


def candidate_points(
    state: ClothState, table: TableTop, settings: PlannerSettings
) -> tuple[np.ndarray, np.ndarray]:
    """(m, 2) m grasp candidates and (m,) the feature index each is on (-1: none): the known
    features on the table top, then grid samples of the cloth region."""
    known = np.flatnonzero(state.known)
    feature_points = state.feature_xy[known]
    on_table = table.contains_xy(feature_points, grow=-settings.edge_margin)
    samples = sample_inside(state.outline_xy, settings.spacing)
    if len(samples):
        inside = table.contains_xy(samples, grow=-settings.edge_margin)
        inside &= distance_to_boundary(state.outline_xy, samples) >= settings.cloth_margin
        samples = samples[inside]
    points = np.vstack([feature_points[on_table], samples.reshape(-1, 2)])
    labels = np.concatenate([known[on_table], -np.ones(len(samples), dtype=int)])
    return points, labels


@dataclass(frozen=True)
class GraspDecision:
    """The chosen grasp, or None and why there is none (a sentence for the run's events)."""

    plan: GraspPlan | None
    reason: str = ""


def plan_grasp(
    state: ClothState,
    stops: Sequence[StandingStop],
    table: TableTop,
    *,
    current_xy: np.ndarray,
    walking_distance: Callable[[np.ndarray, np.ndarray], float],
    model: FollowModel | None = None,
    settings: PlannerSettings | None = None,
    blocked: Callable[[np.ndarray], bool] | None = None,
    blocked_from: Callable[[StandingStop, np.ndarray], np.ndarray] | None = None,
) -> GraspDecision:
    """The best grasp action, or none (with the reason) when no reachable grasp is
    predicted to gain `min_gain`. `current_xy`: (2,) m, the base now;
    `walking_distance(a, b)`: m between two base positions; `blocked(grasp_xy)`: True for
    grasp points not to try again; `blocked_from(stop, points)`: (m,) bool, points not to
    try again from that stop."""
    model = model or FollowModel()
    settings = settings or PlannerSettings()
    known = state.known
    errors = state.errors()
    aim = settings.aim * state.tolerance
    cost = task_cost(errors[known], aim)
    hidden = [int(f) for f, k in zip(state.feature_ids, known, strict=True) if not k]
    if cost <= 0.0:
        why = f"features {hidden} are not seen" if hidden else "every feature is home"
        return GraspDecision(None, f"no seen feature is off its target ({why})")
    feature_xy = state.feature_xy[known]
    error_xy = (state.target_xy - state.feature_xy)[known]  # (k, 2) where each must go
    points, labels = candidate_points(state, table, settings)
    if not len(points):
        return GraspDecision(None, "no part of the perceived cloth lies on the table top")
    reachable = np.zeros(len(points), dtype=bool)
    for stop in stops:
        reachable |= stop.reaches(points, settings.reach_margin)
    if not reachable.any():
        gap = min(
            float(np.min(np.linalg.norm(points - stop.arm_base_xy, axis=1))) - stop.reach_xy
            for stop in stops
        )  # fmt: skip
        return GraspDecision(
            None,
            f"no part of the cloth is within the arm's reach from any standing pose around "
            f"the table (the nearest lies {gap + settings.reach_margin:.2f} m beyond it)",
        )
    if blocked is not None:
        keep = np.array([not blocked(p) for p in points], dtype=bool)
        if not (keep & reachable).any():
            return GraspDecision(
                None, "every reachable grasp point was tried without progress since"
            )
        points, labels = points[keep], labels[keep]
    angles = 2.0 * math.pi * np.arange(settings.directions) / settings.directions
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=1)  # (u, 2)
    weights = _weights(model, feature_xy, points, directions)  # (p, u, k)
    # least-squares drag length along each direction: m = sum w (e . u) / sum w^2
    along = error_xy @ directions.T  # (k, u)
    numerator = np.einsum("puk,ku->pu", weights, along)
    denominator = np.maximum(np.einsum("puk,puk->pu", weights, weights), 1e-12)
    best_length = np.maximum(numerator / denominator, 0.0)
    best: tuple[float, GraspPlan] | None = None
    known_index = np.flatnonzero(known)
    for stop in stops:
        reach = stop.reaches(points, settings.reach_margin)
        if blocked_from is not None and np.any(reach):
            reach &= ~blocked_from(stop, points)
        if not np.any(reach):
            continue
        index = np.flatnonzero(reach)
        limit = _drag_limits(points[index], directions, stop, table, settings)  # (q, u)
        length = np.minimum(best_length[index], limit)
        moved = weights[index] * length[..., None]  # (q, u, k) metres along u
        after = error_xy[None, None] - moved[..., None] * directions[None, :, None, :]
        after_errors = np.linalg.norm(after, axis=-1)
        excess = np.maximum(after_errors - aim, 0.0)
        predicted = np.sum(excess * excess, axis=-1)  # (q, u)
        gain = cost - predicted
        walk = walking_distance(np.asarray(current_xy, float), stop.xy)
        walk_time = 0.0 if walk < 0.05 else settings.walk_overhead + walk / settings.walk_speed
        seconds = walk_time + settings.grasp_time + length / settings.drag_speed
        score = gain / seconds
        flat = int(np.argmax(score))
        q, u = np.unravel_index(flat, score.shape)
        if gain[q, u] < settings.min_gain:
            continue
        if best is not None and score[q, u] <= best[0]:
            continue
        grasp = points[index[q]]
        w = weights[index[q], u]
        lagging = tuple(int(state.feature_ids[known_index[i]]) for i in np.flatnonzero(
            np.linalg.norm(error_xy, axis=1) > aim))  # fmt: skip
        chosen = [i for i in range(len(w)) if w[i] >= settings.control_weight]
        if not chosen:
            chosen = [int(np.argmax(w))]
        label = labels[index[q]]
        plan = GraspPlan(
            stop=stop,
            grasp_xy=grasp.copy(),
            drag_xy=directions[u] * length[q, u],
            controlled=tuple(int(state.feature_ids[known_index[i]]) for i in chosen),
            weights=tuple(float(w[i]) for i in chosen),
            cost=cost,
            predicted_cost=float(predicted[q, u]),
            seconds=float(seconds[q, u]),
            at_feature=None if label < 0 else int(state.feature_ids[label]),
            lagging=lagging,
        )
        best = (float(score[q, u]), plan)
    if best is None:
        off = {
            int(state.feature_ids[i]): round(float(errors[i]), 3)
            for i in np.flatnonzero(known)
            if errors[i] > aim
        }  # fmt: skip
        unseen = f"; features {hidden} are not seen" if hidden else ""
        return GraspDecision(
            None,
            f"no reachable grasp is predicted to bring the lagging features {off} (m off) "
            f"closer to their targets{unseen}",
        )
    return GraspDecision(best[1])


def _weights(
    model: FollowModel, feature_xy: np.ndarray, points: np.ndarray, directions: np.ndarray
) -> np.ndarray:
    """(p, u, k) follow weight of feature k for a drag of grasp point p along direction u."""
    return model.weights_fan(feature_xy, points, directions)


def _drag_limits(
    points: np.ndarray,
    directions: np.ndarray,
    stop: StandingStop,
    table: TableTop,
    settings: PlannerSettings,
) -> np.ndarray:
    """(q, u) m: how far each grasp point can be dragged along each direction staying in
    the arm's reach (less the margin) and on the table top (less the edge margin)."""
    radius = stop.reach_xy - settings.reach_margin
    rel = points - stop.arm_base_xy  # (q, 2)
    # |rel + t u| = radius: t = -b + sqrt(b^2 - c), b = rel . u, c = |rel|^2 - radius^2
    b = rel @ directions.T  # (q, u)
    c = np.sum(rel * rel, axis=1)[:, None] - radius * radius
    in_reach = np.maximum(-b + np.sqrt(np.maximum(b * b - c, 0.0)), 0.0)
    # the table rectangle shrunk by the edge margin, in the table frame
    local = table.points_in_table(points)  # (q, 2)
    local_dirs = directions @ table.rotation_table_to_world  # (u, 2)
    half = table.half_size_xy - settings.edge_margin
    limits = np.full(b.shape, settings.max_drag)
    for axis in range(2):
        d = local_dirs[:, axis][None, :]
        x = local[:, axis][:, None]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(
                d > 1e-9, (half[axis] - x) / d, np.where(d < -1e-9, (-half[axis] - x) / d, np.inf)
            )
        limits = np.minimum(limits, np.maximum(t, 0.0))
    return np.minimum(limits, in_reach)


def inside_cloth(state: ClothState, points_xy: np.ndarray) -> np.ndarray:
    """(m,) bool: points within the perceived cloth region."""
    return contains(state.outline_xy, points_xy)
