"""A folded-over corner: detecting it from what the camera sees, and how to lay it back.

Seen from above, a corner folded over the cloth shows as
- a feature that should be in view and is not (its marker faces down), and
- a perceived region smaller than the spread cloth, its outline cut across the corner by
  a straight fold line.

The corner's unfolded place is predicted from the visible features: the rigid transform
from the cloth frame (rest positions of the features) to the world that best fits them,
weighted towards the features nearest the missing one. The fold line is the part of the
outline nearest that predicted corner, fitted by a line; the folded corner itself (the
flap's tip, lying on the cloth) is the predicted corner mirrored in the fold line, and the
flap is the triangle of the tip and the two points where the fold line crosses the
corner's edges. To lay it back the robot grasps the flap (its top layer) and carries the
grasped point over the fold line to its mirror image, lifted on the way, so that the flap
turns over about the line: the further from the line it grasps, the more of the flap it
turns; `flap_grasp` picks the point furthest from the line that one standing stop reaches
together with its mirror image. A flap grasped short of its tip is laid back in part: the
fold is then smaller and nearer its corner, and the next pass grasps further (measured on
the simulated cloth: two passes of 7 cm lay back a 30 cm fold); an end left folded that
lacks less than a fold must is looked for at its corner alone (`find_fold(only=...)`, with
a smaller `min_missing_fraction`), and grasped at its tip. When no stop reaches far
enough into the flap, `pull_fold_into_reach` drags the cloth, flap and all, towards a stop
first: the shortest drag of any cloth point in reach that the follow model predicts brings
a flap point 8 cm from the line into reach, where some other stop can pull the cloth back
after (a short arm on a deep table: hard-s2 with the Husky).
"""

from __future__ import annotations

from collections.abc import Callable, Collection
from dataclasses import dataclass

import numpy as np

from .follow import FollowModel
from .polygon import contains, distance_to_boundary, sample_inside
from .stops import StandingStop


@dataclass(frozen=True)
class FoldPlan:
    """feature: the hidden feature the fold covers; corner_xy: (2,) m, where the corner lies
    unfolded; fold_point_xy, fold_direction_xy: the fold line (a point on it and a unit
    direction); tip_xy: (2,) m, the folded corner as it lies now; flap_xy: (3, 2) m, the
    flap (the tip and the fold line's ends on the corner's edges); grasp_xy: (2,) m, a
    grasp a little inside the tip; place_xy: (2,) m, where to lay that point (its mirror
    image); lift: m, how high to carry it; flap_area: m^2 of the flap; missing_area: m^2 the
    perceived region lacks."""

    feature: int
    corner_xy: np.ndarray
    fold_point_xy: np.ndarray
    fold_direction_xy: np.ndarray
    tip_xy: np.ndarray
    flap_xy: np.ndarray
    grasp_xy: np.ndarray
    place_xy: np.ndarray
    lift: float
    flap_area: float
    missing_area: float

    def laid_back(self, points_xy: np.ndarray) -> np.ndarray:
        """Where points of the flap (..., 2) belong once it is laid back (their mirrors)."""
        return mirror(points_xy, self.fold_point_xy, self.fold_direction_xy)

    def line_distance(self, points_xy: np.ndarray) -> np.ndarray:
        """m, distance of points (..., 2) from the fold line."""
        rel = np.asarray(points_xy, dtype=float) - self.fold_point_xy
        normal = np.array([-self.fold_direction_xy[1], self.fold_direction_xy[0]])
        return np.abs(rel @ normal)


def lift_for(distance: float) -> float:
    """m to carry a grasped point `distance` m over the fold line (a third of the way:
    the flap turns over instead of being dragged), at least 5 cm."""
    return max(0.05, distance / 3.0)


def flap_grasp(
    plan: FoldPlan,
    stops: list[StandingStop],
    *,
    reach_margin: float = 0.02,
    spacing: float = 0.02,
    edge_inset: float = 0.0,
    place_allowed: Callable[[np.ndarray], np.ndarray] | None = None,
    grasp_allowed: Callable[[np.ndarray], np.ndarray] | None = None,
) -> tuple[StandingStop, np.ndarray, np.ndarray] | None:
    """(stop, grasp_xy, place_xy): the point of the flap furthest from the fold line that
    one stop reaches, with its mirror image, `reach_margin` inside the reach; None when no
    stop reaches any. Points within `edge_inset` of the flap's outline are left out, and
    those whose mirror image `place_allowed(points)` (-> bool per point) refuses (the table
    top: a corner that would unfold beyond it is no fold to lay back, and carrying the
    cloth there drags it off the table), and those `grasp_allowed(points)` refuses.

    The tip itself is the best grasp: the flap beyond a grasp hangs from it while it is
    carried and lands turned under, marker and all (folded_corner.yaml: grasped 3 cm short
    of the tip with a 5 cm reach margin, its last 10 cm stayed under; 2 cm short with
    2 cm, only the corner's last mesh cell did). Hence the small margin: the tcp only has
    to touch down there."""
    points = sample_inside(plan.flap_xy, spacing)
    if len(points):
        points = points[distance_to_boundary(plan.flap_xy, points) >= edge_inset]
    if edge_inset <= 0.0:  # the tip too: a small flap may have no sample inside
        points = np.vstack([plan.tip_xy[None], points.reshape(-1, 2)])
    places = plan.laid_back(points)
    if place_allowed is not None and len(points):
        keep = np.asarray(place_allowed(places), dtype=bool)
        points, places = points[keep], places[keep]
    if grasp_allowed is not None and len(points):
        keep = np.asarray(grasp_allowed(points), dtype=bool)
        points, places = points[keep], places[keep]
    if not len(points):
        return None
    height = plan.line_distance(points)
    best: tuple[float, StandingStop, int] | None = None
    for stop in stops:
        ok = stop.reaches(points, reach_margin) & stop.reaches(places, reach_margin)
        if not ok.any():
            continue
        index = int(np.argmax(np.where(ok, height, -np.inf)))
        if best is None or height[index] > best[0]:
            best = (float(height[index]), stop, index)
    if best is None:
        return None
    return best[1], points[best[2]].copy(), places[best[2]].copy()


def rigid_fit(
    rest_xy: np.ndarray, world_xy: np.ndarray, weights: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """(R (2, 2), t (2,)) minimising sum w |R rest + t - world|^2 (weighted Kabsch, no
    reflection, no scale). Needs two or more points."""
    rest = np.asarray(rest_xy, dtype=float).reshape(-1, 2)
    world = np.asarray(world_xy, dtype=float).reshape(-1, 2)
    if len(rest) < 2:
        raise ValueError("a rigid fit needs at least two points")
    w = np.ones(len(rest)) if weights is None else np.asarray(weights, dtype=float)
    w = w / w.sum()
    mean_rest, mean_world = w @ rest, w @ world
    h = ((rest - mean_rest) * w[:, None]).T @ (world - mean_world)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    rotation = vt.T @ np.diag([1.0, d]) @ u.T
    return rotation, mean_world - rotation @ mean_rest


def mirror(points_xy: np.ndarray, line_point: np.ndarray, line_direction: np.ndarray) -> np.ndarray:
    """Points (..., 2) mirrored in the line through `line_point` along `line_direction`."""
    d = np.asarray(line_direction, dtype=float)
    d = d / np.linalg.norm(d)
    rel = np.asarray(points_xy, dtype=float) - line_point
    along = rel @ d
    return line_point + 2.0 * along[..., None] * d - rel


def find_fold(
    feature_ids: tuple[int, ...],
    visible: np.ndarray,
    feature_xy: np.ndarray,
    rest_xy: np.ndarray,
    cloth_size: tuple[float, float],
    outline_xy: np.ndarray,
    area_m2: float,
    *,
    min_missing_fraction: float = 0.015,
    grasp_inset: float = 0.05,
    line_band: float = 0.04,
    only: Collection[int] | None = None,
) -> FoldPlan | None:
    """The fold covering a hidden feature, or None when nothing looks folded.

    feature_xy: (k, 2) m, world, rows of hidden features ignored; rest_xy: (k, 2) m, each
    feature in the cloth frame (origin at the centre, x along `cloth_size[0]`); outline_xy /
    area_m2: the perceived region. Needs two visible features and a region at least
    `min_missing_fraction` of the cloth's area smaller than the spread cloth. `only`: the
    feature ids to look under (default: every hidden one).
    """
    visible = np.asarray(visible, dtype=bool)
    flat_area = float(cloth_size[0] * cloth_size[1])
    missing = flat_area - float(area_m2)
    hidden = np.flatnonzero(~visible)
    if not len(hidden) or missing < min_missing_fraction * flat_area or visible.sum() < 2:
        return None
    half = 0.5 * np.asarray(cloth_size, dtype=float)
    best: FoldPlan | None = None
    if only is not None:
        hidden = np.array([i for i in hidden if int(feature_ids[i]) in only], dtype=int)
    for index in hidden:
        # the cloth corner nearest the hidden feature, in the cloth frame
        corner_rest = np.sign(rest_xy[index]) * half
        corner_rest = np.where(corner_rest == 0.0, half, corner_rest)
        seen = np.flatnonzero(visible)
        distance = np.linalg.norm(rest_xy[seen] - rest_xy[index], axis=1)
        weights = 1.0 / np.maximum(distance, 0.05) ** 2
        rotation, translation = rigid_fit(rest_xy[seen], feature_xy[seen], weights)
        corner = rotation @ corner_rest + translation
        if contains(outline_xy, corner[None])[0]:
            continue  # the corner is where it should be: not folded over
        # the corner's two edges, as unit vectors into the cloth, in the world
        edges = [rotation @ np.array([-np.sign(corner_rest[0]), 0.0]),
                 rotation @ np.array([0.0, -np.sign(corner_rest[1])])]  # fmt: skip
        plan = _fold_at(int(feature_ids[index]), corner, edges, outline_xy, line_band,
                        grasp_inset, missing)  # fmt: skip
        if plan is not None and (best is None or plan.flap_area > best.flap_area):
            best = plan
    return best


def _fold_at(
    feature: int, corner: np.ndarray, edges: list[np.ndarray], outline: np.ndarray,
    band: float, inset: float, missing: float,
) -> FoldPlan | None:  # fmt: skip
    """The fold line: the outline within `band` of its nearest point to the corner."""
    nearest = float(distance_to_boundary(outline, corner[None])[0])
    dense = _densify(outline, 0.01)
    near = dense[np.linalg.norm(dense - corner, axis=1) <= nearest + band]
    if len(near) < 2:
        return None
    centre = near.mean(axis=0)
    _, _, vt = np.linalg.svd(near - centre)
    direction = vt[0]
    tip = mirror(corner, centre, direction)
    if not contains(outline, tip[None])[0]:
        return None  # the mirrored corner is not on the cloth: not a fold over it
    foot = centre + ((corner - centre) @ direction) * direction
    height = float(np.linalg.norm(corner - foot))  # corner's distance from the fold line
    towards_line = (foot - tip) / max(height, 1e-9)
    grasp = tip + min(inset, 0.5 * height) * towards_line
    place = mirror(grasp, centre, direction)
    ends = [_crossing(centre, direction, corner, edge) for edge in edges]
    if any(end is None for end in ends):
        return None
    flap = np.array([tip, *ends])
    (ax, ay), (bx, by) = flap[1] - flap[0], flap[2] - flap[0]
    flap_area = 0.5 * abs(float(ax * by - ay * bx))
    return FoldPlan(feature, corner, centre, direction, tip, flap, grasp, place,
                    lift=lift_for(float(np.linalg.norm(place - grasp))),
                    flap_area=flap_area, missing_area=missing)  # fmt: skip


def _crossing(
    point: np.ndarray, direction: np.ndarray, corner: np.ndarray, edge: np.ndarray
) -> np.ndarray | None:
    """Where the line (point, direction) crosses the cloth edge from `corner` along `edge`
    (a unit vector into the cloth); None if parallel."""
    matrix = np.column_stack([direction, -edge])
    if abs(np.linalg.det(matrix)) < 1e-9:
        return None
    _, s = np.linalg.solve(matrix, corner - point)
    return corner + s * edge


def _densify(polygon: np.ndarray, step: float) -> np.ndarray:
    """Points every `step` m along the closed polygon's edges."""
    points = []
    for a, b in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        points.append(a + (b - a) * (np.arange(n)[:, None] / n))
    return np.vstack(points)


def pull_fold_into_reach(
    plan: FoldPlan,
    stops: list[StandingStop],
    outline_xy: np.ndarray,
    inside_table: Callable[[np.ndarray], np.ndarray],
    *,
    model: FollowModel | None = None,
    reach_margin: float = 0.02,
    spacing: float = 0.03,
    want: float = 0.08,
    max_drag: float = 0.35,
) -> tuple[StandingStop, np.ndarray, np.ndarray] | None:
    """(stop, grasp_xy, drag_xy): the shortest drag of the cloth (not the flap) towards a
    stop's arm base after which that stop reaches a flap point `want` m from the fold line
    (or short of the tip) and where it is laid back, as the follow model predicts; None
    when no stop reaches them already and no drag of at most `max_drag` m is predicted to
    bring them into reach. The grasp is any cloth point the stop reaches (`reach_margin`
    inside, 2 cm inside the outline): the flap, lying on the cloth, slides with it. The
    drag keeps the perceived outline and the corner's unfolded place on the table top
    (`inside_table(points)` -> bool per point), and leaves cloth that some stop reaches to
    pull it back after (against the drag, within 60 degrees)."""
    model = model or FollowModel()
    tip_height = float(plan.line_distance(plan.tip_xy[None])[0])
    normal = (plan.tip_xy - plan.laid_back(plan.tip_xy)) / max(2.0 * tip_height, 1e-9)
    goal = plan.fold_point_xy + min(want, tip_height - 0.02) * normal
    needed = np.array([goal, plan.laid_back(goal)])  # the flap point and its place
    if any(stop.reaches(needed, reach_margin).all() for stop in stops):
        return None  # some stop reaches it already: no pull needed

    def graspable(points: np.ndarray) -> np.ndarray:
        """The points on the cloth under the flap, 2 cm or more inside its outline."""
        points = points[contains(outline_xy, points) & ~contains(plan.flap_xy, points)]
        return points[distance_to_boundary(outline_xy, points) >= 0.02]

    grid = graspable(sample_inside(outline_xy, spacing).reshape(-1, 2))
    best: tuple[float, StandingStop, np.ndarray, np.ndarray] | None = None
    for stop in stops:
        radius = stop.reach_xy - reach_margin
        # the grid, and the edge of the reach: the cloth reached may be a strip narrower
        # than the grid's spacing, and the furthest grasp there drags the flap best
        angles = np.linspace(0.0, 2.0 * np.pi, max(int(2.0 * np.pi * radius / 0.01), 8),
                             endpoint=False)  # fmt: skip
        circle = np.stack([np.cos(angles), np.sin(angles)], axis=1)
        rim = graspable(stop.arm_base_xy + (radius - 1e-3) * circle)
        samples = np.vstack([grid[stop.reaches(grid, reach_margin)], rim])
        for grasp in samples:
            to_base = stop.arm_base_xy - grasp
            direction = to_base / max(float(np.linalg.norm(to_base)), 1e-9)
            follow = model.weights(needed, grasp, direction)
            length = max(_drag_into_disc(p, w * direction, stop.arm_base_xy, radius)
                         for p, w in zip(needed, follow, strict=True))  # fmt: skip
            if length > max_drag or (best is not None and length >= best[0]):
                continue
            drag = length * direction
            moved = outline_xy + model.displacements(outline_xy, grasp, drag)
            corner = plan.corner_xy + model.displacements(plan.corner_xy[None], grasp, drag)
            if not inside_table(np.vstack([moved, corner])).all():
                continue  # the cloth, or the corner once laid back, would leave the table
            if not _pulled_back(moved, drag, stops, spacing):
                continue
            best = (length, stop, grasp.copy(), drag)
    return None if best is None else (best[1], best[2], best[3])


def _pulled_back(outline_xy: np.ndarray, drag_xy: np.ndarray, stops: list[StandingStop],
                 spacing: float, reach_margin: float = 0.04) -> bool:  # fmt: skip
    """Whether some stop reaches the cloth (`outline_xy`, 2 cm inside it, `reach_margin`
    inside the reach) to pull it back against `drag_xy`, within 60 degrees: pushing does
    not move cloth, so a pull that no later pull undoes leaves the cloth where it cannot
    be spread (a short arm on a deep table)."""
    points = sample_inside(outline_xy, spacing)
    if not len(points):
        return False
    points = points[distance_to_boundary(outline_xy, points) >= 0.02]
    back = -np.asarray(drag_xy, dtype=float) / max(float(np.linalg.norm(drag_xy)), 1e-9)
    for stop in stops:
        near = points[stop.reaches(points, reach_margin)]
        if not len(near):
            continue
        towards = stop.arm_base_xy - near
        cosine = towards @ back / np.maximum(np.linalg.norm(towards, axis=1), 1e-9)
        if np.any(cosine >= 0.5):
            return True
    return False


def _drag_into_disc(point: np.ndarray, velocity: np.ndarray, centre: np.ndarray,
                    radius: float) -> float:  # fmt: skip
    """The least s >= 0 with |point + s velocity - centre| <= radius (inf if none)."""
    p = np.asarray(point, dtype=float) - centre
    if float(p @ p) <= radius * radius:
        return 0.0
    a, b, c = float(velocity @ velocity), float(p @ velocity), float(p @ p) - radius * radius
    disc = b * b - a * c
    if a < 1e-12 or disc < 0.0 or b >= 0.0:
        return float("inf")
    return (-b - disc**0.5) / a
