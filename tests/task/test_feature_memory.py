"""The task's one feature memory: sightings, the held feature, predictions for hidden ones."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.adapters import FeatureFrame
from clothbt.task import FeatureMemory

FOLLOWS = np.eye(2) * 0.5  # a feature that moves half as far as the tcp


def frame(time_s: float, **xy: tuple[float, float] | None) -> FeatureFrame:
    """Features 1..3; a keyword f<id>=None hides one."""
    ids = np.array([1, 2, 3])
    xyz = np.full((3, 3), np.nan)
    visible = np.zeros(3, dtype=bool)
    for index, fid in enumerate(ids):
        seen = xy.get(f"f{fid}")
        if seen is not None:
            xyz[index] = (*seen, 0.3)
            visible[index] = True
    return FeatureFrame(ids, xyz, visible, time_s)


def test_sightings_keep_the_last_position_time_and_tcp():
    memory = FeatureMemory()
    memory.observe(frame(0.0, f1=(0.1, 0.2), f2=(0.3, 0.4)), np.array([0.0, -0.2, 0.4]))
    memory.observe(frame(1.0, f2=(0.35, 0.4)), np.array([0.05, -0.2]))
    first, second = memory.last_seen(1), memory.last_seen(2)
    assert first is not None and second is not None and memory.last_seen(3) is None
    assert first.xy == pytest.approx([0.1, 0.2]) and first.time == 0.0
    assert first.tcp_xy == pytest.approx([0.0, -0.2])
    assert second.xy == pytest.approx([0.35, 0.4]) and second.time == 1.0


def test_a_hidden_feature_moves_through_follows_from_its_sighting():
    memory = FeatureMemory()
    memory.observe(frame(0.0, f1=(0.1, 0.2)), np.array([0.0, 0.0]))
    predicted = memory.predicted_xy(1, np.array([0.1, 0.0]), 1.0, follows=FOLLOWS, max_age_s=5)
    assert predicted == pytest.approx([0.15, 0.2])
    too_old = memory.predicted_xy(1, np.array([0.1, 0.0]), 6.0, follows=FOLLOWS, max_age_s=5)
    assert too_old is None
    never = memory.predicted_xy(3, np.array([0.1, 0.0]), 1.0, follows=FOLLOWS, max_age_s=5)
    assert never is None


def test_features_seen_before_a_pull_move_only_from_its_start():
    """Before the grasp the tcp moved without the cloth: that motion does not count."""
    memory = FeatureMemory()
    memory.observe(frame(0.0, f1=(0.1, 0.2)), np.array([-0.3, 0.0]))  # tcp far away
    memory.start_pull(2.0, np.array([0.0, 0.0]))
    predicted = memory.predicted_xy(1, np.array([0.1, 0.0]), 3.0, follows=FOLLOWS, max_age_s=5)
    assert predicted == pytest.approx([0.15, 0.2])
    memory.observe(frame(3.0, f1=(0.15, 0.2)), np.array([0.1, 0.0]))  # seen during the pull
    predicted = memory.predicted_xy(1, np.array([0.2, 0.0]), 3.5, follows=FOLLOWS, max_age_s=5)
    assert predicted == pytest.approx([0.2, 0.2])


def test_the_held_feature_moves_with_the_gripper_and_is_reanchored_when_seen():
    memory = FeatureMemory()
    memory.hold(2, np.array([0.3, 0.4]), np.array([0.3, 0.37]))
    at = memory.predicted_xy(2, np.array([0.4, 0.37]), 100.0, follows=FOLLOWS, max_age_s=1)
    assert at == pytest.approx([0.4, 0.4])  # rigidly, and however long ago it was seen
    memory.observe(frame(1.0, f2=(0.42, 0.41)), np.array([0.4, 0.37]))
    held = memory.held
    assert held is not None and held.feature_xy == pytest.approx([0.42, 0.41])
    assert held.tcp_xy == pytest.approx([0.4, 0.37])
    memory.release()
    assert memory.held is None
