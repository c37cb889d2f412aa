"""Progress bookkeeping: no regrasp of the same point without progress; giving up."""

from __future__ import annotations

import math

import numpy as np
import pytest

from clothbt.control.spreading.attempts import Attempt, GraspHistory, distinct_positions


def attempt(x, cost, **kw):
    return Attempt(np.array([x, 0.0]), np.zeros(2), cost, **kw)


def test_a_point_that_made_no_progress_is_blocked_until_the_cloth_changed():
    history = GraspHistory()
    history.start(attempt(0.5, 0.10))
    with pytest.raises(RuntimeError, match="judge"):
        history.start(attempt(0.6, 0.10))
    history.judge(0.098)  # 2 %: no progress
    assert history.blocked(np.array([0.53, 0.0]), 0.098)
    assert not history.blocked(np.array([0.60, 0.0]), 0.098)  # another point
    assert not history.blocked(np.array([0.53, 0.0]), 0.05)  # the cloth changed since


def test_a_point_that_made_progress_may_be_grasped_again():
    history = GraspHistory()
    history.start(attempt(0.5, 0.10))
    history.judge(0.05)
    assert not history.blocked(np.array([0.5, 0.0]), 0.05)


def test_from_the_stop_that_failed_the_cloth_around_it_is_blocked_too():
    history = GraspHistory()
    history.start(attempt(0.5, 0.10))  # from the stop at the origin
    history.judge(0.098)  # no progress
    points = np.array([[0.53, 0.0], [0.70, 0.0], [0.80, 0.0]])
    from_there = history.blocked_from(np.array([0.05, 0.0]), points, 0.098)
    assert from_there.tolist() == [True, True, False]  # within 0.25 m of the grasp
    assert not history.blocked_from(np.array([0.5, 1.0]), points, 0.098).any()  # another stop
    assert not history.blocked_from(np.zeros(2), points, 0.05).any()  # the cloth changed


def test_stuck_after_patience_attempts_without_progress_unless_a_fold_was_undone():
    history = GraspHistory(patience=3)
    for k, cost in enumerate([0.100, 0.099, 0.097]):
        history.start(attempt(0.1 * k, cost))
        assert not history.stuck()
        history.judge(cost - 0.001)
    assert history.stuck()
    history.start(attempt(0.9, 0.096, kind="unfold", feature=4, hidden_before=1))
    history.judge(0.096, hidden_now=0)  # the hidden marker came to light: a new start
    assert not history.stuck()
    for k, cost in enumerate([0.100, 0.099, 0.097]):
        history.start(attempt(0.1 * k, cost))
        history.judge(cost - 0.001)
    assert history.stuck()
    assert history.unfold_attempts(4) == 1 and history.unfold_attempts(3) == 0


def test_distinct_standing_positions():
    poses = [(0.0, 0.0, 0.0), (0.05, 0.0, 0.05), (0.2, 0.0, 0.0), (0.0, 0.0, math.pi / 2),
             (0.21, 0.02, 0.0)]  # fmt: skip
    assert distinct_positions(poses) == 3
    assert distinct_positions([]) == 0
