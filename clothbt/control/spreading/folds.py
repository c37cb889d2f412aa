"""A folded-over corner: detecting it from what the camera sees, and how to lay it back.

Seen from above, a corner folded over the cloth shows as
- a feature that should be in view and is not (its marker faces down), and
- a perceived region smaller than the spread cloth, its outline cut across the corner by
  a straight fold line.

The corner's unfolded place is predicted from the visible features: the rigid transform
from the cloth frame (rest positions of the features) to the world that best fits them,
weighted towards the features nearest the missing one. The fold line is the part of the
outline nearest that predicted corner, fitted by a line; the folded corner itself (the
flap's tip, lying on the cloth) is the predicted corner mirrored in the fold line. The plan
grasps the flap a little inside its tip and lays it back: the grasped point is carried over
the fold line to its mirror image, lifted on the way (the flap turns over about the line).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .polygon import contains, distance_to_boundary


@dataclass(frozen=True)
class FoldPlan:
    """feature: the hidden feature the fold covers; corner_xy: (2,) m, where the corner lies
    unfolded; fold_point_xy, fold_direction_xy: the fold line (a point on it and a unit
    direction); tip_xy: (2,) m, the folded corner as it lies now; grasp_xy: (2,) m, where to
    grasp the flap; place_xy: (2,) m, where to lay the grasped point (its mirror image);
    lift: m, how high to carry it; flap_area: m^2 of the folded triangle as predicted;
    missing_area: m^2 the perceived region lacks."""

    feature: int
    corner_xy: np.ndarray
    fold_point_xy: np.ndarray
    fold_direction_xy: np.ndarray
    tip_xy: np.ndarray
    grasp_xy: np.ndarray
    place_xy: np.ndarray
    lift: float
    flap_area: float
    missing_area: float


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
) -> FoldPlan | None:
    """The fold covering a hidden feature, or None when nothing looks folded.

    feature_xy: (k, 2) m, world, rows of hidden features ignored; rest_xy: (k, 2) m, each
    feature in the cloth frame (origin at the centre, x along `cloth_size[0]`); outline_xy /
    area_m2: the perceived region. Needs two visible features and a region at least
    `min_missing_fraction` of the cloth's area smaller than the spread cloth.
    """
    visible = np.asarray(visible, dtype=bool)
    flat_area = float(cloth_size[0] * cloth_size[1])
    missing = flat_area - float(area_m2)
    hidden = np.flatnonzero(~visible)
    if not len(hidden) or missing < min_missing_fraction * flat_area or visible.sum() < 2:
        return None
    half = 0.5 * np.asarray(cloth_size, dtype=float)
    best: FoldPlan | None = None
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
        plan = _fold_at(int(feature_ids[index]), corner, outline_xy, line_band, grasp_inset,
                        missing)  # fmt: skip
        if plan is not None and (best is None or plan.flap_area > best.flap_area):
            best = plan
    return best


def _fold_at(
    feature: int, corner: np.ndarray, outline: np.ndarray, band: float, inset: float,
    missing: float,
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
    # a corner folded at 45 degrees: the flap is a right isosceles triangle of height h
    flap_area = height * height
    return FoldPlan(feature, corner, centre, direction, tip, grasp, place,
                    lift=max(0.05, 0.3 * float(np.linalg.norm(place - grasp))),
                    flap_area=flap_area, missing_area=missing)  # fmt: skip


def _densify(polygon: np.ndarray, step: float) -> np.ndarray:
    """Points every `step` m along the closed polygon's edges."""
    points = []
    for a, b in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        points.append(a + (b - a) * (np.arange(n)[:, None] / n))
    return np.vstack(points)
