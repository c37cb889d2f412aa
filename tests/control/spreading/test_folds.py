"""Finding a folded-over corner from the perceived outline and the visible features."""

from __future__ import annotations

import math

import numpy as np
import pytest

from clothbt.control.spreading.folds import find_fold, mirror, rigid_fit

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
