"""Finding a folded-over corner from the perceived outline and the visible features."""

from __future__ import annotations

import math

import numpy as np
import pytest

from clothbt.control import TableTop
from clothbt.control.mpc import BaseKeepOut
from clothbt.control.spreading.folds import (
    find_fold,
    flap_grasp,
    mirror,
    pull_fold_into_reach,
    rigid_fit,
)
from clothbt.control.spreading.follow import FollowModel
from clothbt.control.spreading.polygon import contains
from clothbt.control.spreading.stops import stops_around_table

SIZE = (2.2, 0.75)
UV = np.array([[0.96, 0.9], [0.04, 0.9], [0.04, 0.1], [0.96, 0.08]])
REST = (UV - 0.5) * np.array(SIZE)
IDS = (1, 2, 3, 4)


def pose(points, yaw, shift):
    c, s = math.cos(yaw), math.sin(yaw)
    return np.asarray(points) @ np.array([[c, -s], [s, c]]).T + np.asarray(shift)


def folded_outline(leg):
    """The spread cloth's rectangle with its (+x, -y) corner folded over along a 45-degree
    line `leg` m from the corner along both edges."""
    hx, hy = SIZE[0] / 2, SIZE[1] / 2
    return np.array([[-hx, -hy], [hx - leg, -hy], [hx, -hy + leg], [hx, hy], [-hx, hy]])


def test_rigid_fit_recovers_a_pose():
    rotation, translation = rigid_fit(REST, pose(REST, 0.7, (0.3, -0.2)))
    np.testing.assert_allclose(rotation @ REST[0] + translation, pose(REST, 0.7, (0.3, -0.2))[0])
    with pytest.raises(ValueError, match="two points"):
        rigid_fit(REST[:1], REST[:1])


def test_mirror_in_a_line():
    np.testing.assert_allclose(mirror(np.array([1.0, 1.0]), np.zeros(2), np.array([1.0, 0.0])),
                               [1.0, -1.0])  # fmt: skip


@pytest.mark.parametrize("yaw, shift", [(0.0, (0.0, 0.0)), (2.5, (0.4, -0.3))])
def test_a_folded_corner_is_found_and_laid_back_over_its_fold_line(yaw, shift):
    leg = 0.3
    outline = pose(folded_outline(leg), yaw, shift)
    features = pose(REST, yaw, shift)
    visible = np.array([True, True, True, False])
    area = SIZE[0] * SIZE[1] - 0.5 * leg * leg
    plan = find_fold(IDS, visible, features, REST, SIZE, outline, area)
    assert plan is not None and plan.feature == 4
    corner = pose(np.array([[SIZE[0] / 2, -SIZE[1] / 2]]), yaw, shift)[0]
    np.testing.assert_allclose(plan.corner_xy, corner, atol=1e-6)
    # the flap's tip lies on the cloth, the corner mirrored in the fold line
    tip = pose(np.array([[SIZE[0] / 2 - leg, -SIZE[1] / 2 + leg]]), yaw, shift)[0]
    np.testing.assert_allclose(plan.tip_xy, tip, atol=0.01)
    # grasped a little inside the tip, laid over the fold line towards the corner
    assert 0.02 < np.linalg.norm(plan.grasp_xy - plan.tip_xy) < 0.06
    assert np.linalg.norm(plan.place_xy - corner) < 0.06
    assert plan.flap_area == pytest.approx(0.5 * leg * leg, rel=0.1)
    assert plan.lift >= 0.05


def test_nothing_is_folded_when_every_feature_is_seen_or_the_region_is_whole():
    outline = folded_outline(0.3)
    area = SIZE[0] * SIZE[1] - 0.045
    all_seen = np.ones(4, dtype=bool)
    assert find_fold(IDS, all_seen, REST, REST, SIZE, outline, area) is None
    hidden = np.array([True, True, True, False])
    whole = folded_outline(0.0)[[0, 1, 3, 4]]
    assert find_fold(IDS, hidden, REST, REST, SIZE, whole, SIZE[0] * SIZE[1]) is None


def test_the_flap_is_grasped_as_far_from_the_fold_line_as_a_stop_reaches():
    leg = 0.3
    outline = folded_outline(leg)
    visible = np.array([True, True, True, False])
    area = SIZE[0] * SIZE[1] - 0.5 * leg * leg
    plan = find_fold(IDS, visible, REST, REST, SIZE, outline, area)
    hx, hy = SIZE[0] / 2, SIZE[1] / 2
    expected = [[hx - leg, -hy + leg], [hx - leg, -hy], [hx, -hy + leg]]
    np.testing.assert_allclose(plan.flap_xy, expected, atol=0.01)
    table = TableTop(centre_xy=(0.0, 0.0), yaw=0.0, size_xy=(2.6, 1.15), top_height=0.28)
    keep_out = BaseKeepOut(table, safe_distance=0.1, footprint_radius=0.25)
    arm_base = np.array([0.12, 0.0, 0.45])
    for reach, tip_reached in ((0.9, True), (0.62, False)):
        stops = stops_around_table(keep_out, arm_base, reach=reach)
        stop, grasp, place = flap_grasp(plan, stops)
        assert stop.reaches(np.array([grasp, place]), 0.02).all()
        np.testing.assert_allclose(place, plan.laid_back(grasp))
        height = float(plan.line_distance(grasp[None])[0])
        tip_height = float(plan.line_distance(plan.tip_xy[None])[0])
        # a long arm grasps the tip itself (nothing left to hang from the grasp and land
        # turned under); a short one as far out as it reaches
        assert np.array_equal(grasp, plan.tip_xy) == tip_reached
        assert (height > tip_height - 0.05) == tip_reached
        assert height > 0.03
    far = stops_around_table(keep_out, arm_base, reach=0.3)
    assert flap_grasp(plan, far) is None


def test_the_end_of_a_flap_left_folded_is_found_at_its_corner_alone_and_grasped_at_its_tip():
    leg = 0.05  # one mesh cell of the shipped scenes: no sample of a 2 cm grid inside it
    outline = folded_outline(leg)
    visible = np.array([True, True, True, False])
    area = SIZE[0] * SIZE[1] - 0.5 * leg * leg
    # less than the 1.5 % a fold must lack to be looked for at first
    assert find_fold(IDS, visible, REST, REST, SIZE, outline, area) is None
    plan = find_fold(IDS, visible, REST, REST, SIZE, outline, area,
                     min_missing_fraction=0.0005, only=[4])  # fmt: skip
    assert plan is not None and plan.feature == 4
    assert find_fold(IDS, visible, REST, REST, SIZE, outline, area,
                     min_missing_fraction=0.0005, only=[1, 2]) is None  # fmt: skip
    table = TableTop(centre_xy=(0.0, 0.0), yaw=0.0, size_xy=(2.6, 1.15), top_height=0.28)
    keep_out = BaseKeepOut(table, safe_distance=0.1, footprint_radius=0.25)
    stops = stops_around_table(keep_out, np.array([0.12, 0.0, 0.45]), reach=0.62)
    stop, grasp, place = flap_grasp(plan, stops)
    assert stop.reaches(np.array([grasp, place]), 0.02).all()
    np.testing.assert_allclose(grasp, plan.tip_xy)
    np.testing.assert_allclose(place, plan.corner_xy, atol=0.01)


def test_no_flap_is_laid_back_beyond_the_table_top():
    # a cloth hanging over the table's +x edge looks like a fold to the camera: its corner
    # would unfold beyond the table, and carrying the cloth there drags it off
    outline = folded_outline(0.3)
    visible = np.array([True, True, True, False])
    plan = find_fold(IDS, visible, REST, REST, SIZE, outline, SIZE[0] * SIZE[1] - 0.045)
    stops = stops_around_table(
        BaseKeepOut(TableTop(centre_xy=(0.0, 0.0), yaw=0.0, size_xy=(2.6, 1.15),
                             top_height=0.28), safe_distance=0.1, footprint_radius=0.25),
        np.array([0.12, 0.0, 0.45]), reach=0.9,
    )  # fmt: skip
    short = TableTop(centre_xy=(-0.1, 0.0), yaw=0.0, size_xy=(2.2, 1.15), top_height=0.28)

    def on_short_table(points):
        return short.contains_xy(points, grow=-0.02)

    _, grasp, place = flap_grasp(plan, stops, place_allowed=on_short_table)
    assert on_short_table(place[None])[0]  # only the part of the flap that lands on it
    assert np.linalg.norm(grasp - plan.tip_xy) > 0.05
    nowhere = flap_grasp(plan, stops, place_allowed=lambda p: np.zeros(len(p), dtype=bool))
    assert nowhere is None


@pytest.mark.parametrize("reach", [0.64, 0.6])
def test_a_fold_beyond_reach_is_pulled_towards_a_stop_first(reach):
    leg = 0.3
    outline = folded_outline(leg)
    visible = np.array([True, True, True, False])
    plan = find_fold(IDS, visible, REST, REST, SIZE, outline, SIZE[0] * SIZE[1] - 0.045)
    table = TableTop(centre_xy=(0.0, 0.0), yaw=0.0, size_xy=(2.6, 1.15), top_height=0.28)
    keep_out = BaseKeepOut(table, safe_distance=0.1, footprint_radius=0.25)
    stops = stops_around_table(keep_out, np.array([0.12, 0.0, 0.45]), reach=reach)

    def on_table(points):
        return table.contains_xy(points, grow=-0.02)

    model = FollowModel()
    stop, grasp, drag = pull_fold_into_reach(plan, stops, outline, on_table, model=model)
    assert stop.reaches(np.array([grasp, grasp + drag]), 0.02).all()
    assert not contains(plan.flap_xy, grasp[None])[0]  # the cloth under, not the flap
    assert drag @ (stop.arm_base_xy - plan.tip_xy) > 0.0  # the flap comes nearer
    assert 0.02 < np.linalg.norm(drag) <= 0.35
    # as the model predicts it: the cloth stays on the table, and the stop then reaches a
    # flap point 8 cm from the fold line together with where it is laid back
    assert on_table(outline + model.displacements(outline, grasp, drag)).all()
    height = _height(plan, plan.tip_xy)
    normal = (plan.tip_xy - plan.laid_back(plan.tip_xy)) / (2.0 * height)
    flap_point = plan.fold_point_xy + 0.08 * normal
    needed = np.array([flap_point, plan.laid_back(flap_point)])
    assert not stop.reaches(needed, 0.02).all()
    assert stop.reaches(needed + model.displacements(needed, grasp, drag), 0.019).all()
    # no drag that would pull the cloth off a table cut at its near edge, nor one that no
    # stop could pull back (here, with the stops of one side only)
    one_side = [s for s in stops if s.side == stop.side]
    assert pull_fold_into_reach(plan, one_side, outline, on_table) is None
    assert pull_fold_into_reach(plan, stops, outline, lambda p: np.zeros(len(p), bool)) is None
    # a robot that reaches the flap already needs no pull
    long_arm = stops_around_table(keep_out, np.array([0.12, 0.0, 0.45]), reach=1.2)
    assert pull_fold_into_reach(plan, long_arm, outline, on_table) is None


def _height(plan, point):
    return float(plan.line_distance(np.asarray(point)[None])[0])
