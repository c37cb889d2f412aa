"""Choosing where to stand and grasp: any reachable point of the cloth, ranked by the
follow model's predicted gain per second."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.control import TableTop
from clothbt.control.mpc import BaseKeepOut
from clothbt.control.spreading.follow import FollowModel
from clothbt.control.spreading.grasp_choice import ClothState, plan_grasp, task_cost
from clothbt.control.spreading.stops import stops_around_table, walking_distance

# a deep table: the middle band (|y| < ~0.2 m) is beyond reach from both long sides
TABLE = TableTop(centre_xy=(0.0, 0.0), yaw=0.0, size_xy=(2.4, 1.15), top_height=0.28)
KEEP_OUT = BaseKeepOut(TABLE, safe_distance=0.1, footprint_radius=0.25)
ARM_BASE = np.array([0.12, 0.0, 0.45])
STOPS = stops_around_table(KEEP_OUT, ARM_BASE, reach=0.62)
MODEL = FollowModel()
START = np.array([0.0, -0.95])  # the base, beside the -y side


def rectangle(cx, cy, sx, sy):
    return np.array([[cx - sx / 2, cy - sy / 2], [cx + sx / 2, cy - sy / 2],
                     [cx + sx / 2, cy + sy / 2], [cx - sx / 2, cy + sy / 2]])  # fmt: skip


def state(features, targets, outline, tolerance=0.03):
    return ClothState((1, 2, 3, 4), np.asarray(features, float), np.asarray(targets, float),
                      np.asarray(outline, float), tolerance)  # fmt: skip


def decide(s, **kw):
    return plan_grasp(s, STOPS, TABLE, current_xy=kw.pop("current_xy", START),
                      walking_distance=lambda a, b: walking_distance(KEEP_OUT, a, b),
                      model=MODEL, **kw)  # fmt: skip


def plan(s, **kw):
    return decide(s, **kw).plan


TARGETS = [[0.75, 0.3], [-0.75, 0.3], [-0.75, -0.3], [0.75, -0.3]]


def test_nothing_to_do_when_every_feature_is_home():
    s = state(TARGETS, TARGETS, rectangle(0, 0, 1.6, 0.7))
    decision = decide(s)
    assert decision.plan is None and "every feature is home" in decision.reason
    assert task_cost(np.array([0.01, 0.2]), 0.015) == pytest.approx(0.185**2)


def test_a_feature_beyond_every_reach_is_pulled_from_a_reachable_point():
    # the whole cloth slid 0.3 m towards -y: its far features lie in the middle, beyond
    # the reach of every stop, and only the near side reaches the cloth at all
    shifted = np.array(TARGETS) + np.array([0.0, -0.3])
    s = state(shifted, TARGETS, rectangle(0, -0.3, 1.6, 0.7))
    assert not any(stop.reaches(shifted[0:2]).any() for stop in STOPS)
    for current in (START, np.array([0.0, 0.95])):  # wherever the base stands
        chosen = plan(s, current_xy=current)
        assert chosen is not None
        assert chosen.stop.side == 3 and chosen.stop.reaches(chosen.grasp_xy[None])[0]
        assert s.outline_xy[:, 1].min() <= chosen.grasp_xy[1]  # on the cloth
        # the drag moves the cloth back towards +y: the features are predicted nearer home
        assert chosen.drag_xy[1] > 0.1
        assert chosen.predicted_cost < 0.85 * chosen.cost


def test_once_the_far_edge_is_in_reach_it_is_pulled_from_the_far_side():
    shifted = np.array(TARGETS) + np.array([0.0, -0.1])
    s = state(shifted, TARGETS, rectangle(0, -0.1, 1.6, 0.7))
    longer_arm = stops_around_table(KEEP_OUT, ARM_BASE, reach=0.75)
    chosen = plan_grasp(s, longer_arm, TABLE, current_xy=np.array([0.0, 0.95]),
                        walking_distance=lambda a, b: walking_distance(KEEP_OUT, a, b),
                        model=MODEL).plan  # fmt: skip
    assert chosen.stop.side == 1
    assert chosen.drag_xy[1] > 0.05
    assert chosen.predicted_cost < 0.5 * chosen.cost


def test_the_lagging_feature_is_grasped_where_it_lies_when_it_is_in_reach():
    features = np.array(TARGETS, float)
    features[2] = [-0.55, -0.25]  # feature 3 pushed 0.2 m inwards, within reach of the -y side
    s = state(features, TARGETS, rectangle(0.1, 0, 1.4, 0.7))
    chosen = plan(s)
    assert chosen.at_feature == 3 or np.linalg.norm(chosen.grasp_xy - features[2]) < 0.1
    assert chosen.drag_xy[0] < -0.1  # towards its target
    assert 3 in chosen.controlled


def test_the_stop_where_the_base_stands_is_preferred_when_it_serves():
    features = np.array(TARGETS, float)
    features[3] = [0.6, -0.25]
    s = state(features, TARGETS, rectangle(0, 0, 1.6, 0.7))
    here = min(STOPS, key=lambda stop: np.linalg.norm(stop.xy - [0.6, -0.95]))
    chosen = plan(s, current_xy=here.xy)
    assert np.linalg.norm(chosen.stop.xy - here.xy) < 1e-9


def test_blocked_points_are_not_chosen_again():
    features = np.array(TARGETS, float)
    features[2] = [-0.55, -0.25]
    s = state(features, TARGETS, rectangle(0.1, 0, 1.4, 0.7))
    first = plan(s)
    second = plan(s, blocked=lambda xy: np.linalg.norm(xy - first.grasp_xy) < 0.06)
    assert second is not None
    assert np.linalg.norm(second.grasp_xy - first.grasp_xy) >= 0.06
    decision = decide(s, blocked=lambda xy: True)
    assert decision.plan is None and "tried without progress" in decision.reason


def test_unknown_features_are_left_out_of_the_cost():
    features = np.array(TARGETS, float)
    features[0] = np.nan
    s = state(features, TARGETS, rectangle(0, 0, 1.6, 0.7))
    decision = decide(s)  # the known ones are home; the hidden one is not a drag's job
    assert decision.plan is None and "features [1] are not seen" in decision.reason


def test_a_cloth_beyond_every_reach_is_reported_with_the_gap():
    far_table = TableTop(centre_xy=(0.0, 0.0), yaw=0.0, size_xy=(4.0, 3.0), top_height=0.28)
    keep_out = BaseKeepOut(far_table, safe_distance=0.1, footprint_radius=0.25)
    stops = stops_around_table(keep_out, ARM_BASE, reach=0.62)
    targets = np.array(TARGETS) * 0.3
    s = state(targets + np.array([0.1, 0.0]), targets, rectangle(0.1, 0.0, 0.5, 0.2))
    decision = plan_grasp(
        s, stops, far_table, current_xy=np.array([0.0, -1.9]),
        walking_distance=lambda a, b: walking_distance(keep_out, a, b),
    )  # fmt: skip
    assert decision.plan is None
    assert "within the arm's reach from any standing pose" in decision.reason
    gap = float(decision.reason.split("nearest lies ")[1].split(" m")[0])
    # arm base 1.75 m from the centre line (table edge 1.5 + 0.37 - 0.12), cloth edge at 0.1
    assert gap == pytest.approx(1.75 - 0.1 - 0.596, abs=0.05)


def test_walking_times_fit_the_base():
    from clothbt.config import load_robot
    from clothbt.control.spreading import planner_settings_for_base

    root = __import__("pathlib").Path(__file__).resolve().parents[3] / "robots"
    legged = planner_settings_for_base(load_robot(root / "a1_gluon.yaml").base)
    wheeled = planner_settings_for_base(load_robot(root / "husky_xarm6.yaml").base)
    # the Husky cannot strafe: it turns to the path and back, and approaches straight
    assert wheeled.walk_overhead > legged.walk_overhead + 4.0
    assert legged.walk_speed == pytest.approx(0.75 * 0.75 * 0.4)


def test_giving_up_on_a_lagging_feature_names_the_unseen_ones_too():
    features = np.array(TARGETS, float)
    features[0] = np.nan  # under a fold or a crease
    features[1] += [0.0, 0.016]  # just over the aim (half the tolerance): too little to gain
    decision = decide(state(features, TARGETS, rectangle(0, 0, 1.6, 0.7)))
    assert decision.plan is None
    assert "lagging features {2: 0.016}" in decision.reason
    assert decision.reason.endswith("; features [1] are not seen")


def test_grasps_blocked_from_one_stop_are_taken_from_another_or_elsewhere():
    features = np.array(TARGETS, float)
    features[2] = [-0.55, -0.25]
    s = state(features, TARGETS, rectangle(0.1, 0, 1.4, 0.7))
    first = plan(s)

    def from_first_stop(stop, points):
        same = np.linalg.norm(stop.xy - first.stop.xy) < 0.1
        return same & (np.linalg.norm(points - first.grasp_xy, axis=1) < 0.25)

    second = plan(s, blocked_from=from_first_stop)
    assert second is not None
    moved_stop = np.linalg.norm(second.stop.xy - first.stop.xy) >= 0.1
    assert moved_stop or np.linalg.norm(second.grasp_xy - first.grasp_xy) >= 0.25
