"""BroydenJacobian owns its step gate: small steps accumulate until the end effector has
moved min_step; a gap in the measurements starts over. And the stagnation detector."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.control import BroydenJacobian, StagnationDetector

TRUE_J = np.array([[0.5, 0.0], [0.0, 0.5]])


def test_small_steps_accumulate_into_one_update():
    jacobian = BroydenJacobian(2, 2, alpha=1.0, min_step=0.002)
    x = np.zeros(2)
    assert not jacobian.observe(x, TRUE_J @ x)  # the first sample is the reference
    for _ in range(3):  # 0.5 mm steps: below the gate
        x = x + np.array([0.0005, 0.0])
        assert not jacobian.observe(x, TRUE_J @ x)
    assert jacobian.n_updates == 0 and np.allclose(jacobian.J, np.eye(2))
    x = x + np.array([0.0005, 0.0])  # 2 mm from the reference
    assert jacobian.observe(x, TRUE_J @ x)
    assert jacobian.n_updates == 1
    assert jacobian.J[:, 0] == pytest.approx(TRUE_J[:, 0])  # alpha 1: the step reproduced


def test_an_interruption_starts_a_new_reference():
    jacobian = BroydenJacobian(2, 2, alpha=1.0, min_step=0.002)
    jacobian.observe(np.zeros(2), np.zeros(2))
    jacobian.interrupt()
    jacobian.observe(np.array([0.01, 0.0]), np.array([5.0, 5.0]))  # after the gap: reference
    assert jacobian.n_updates == 0
    jacobian.observe(np.array([0.013, 0.0]), np.array([5.0015, 5.0]))
    assert jacobian.n_updates == 1 and jacobian.J[0, 0] == pytest.approx(0.5)


def test_stagnation_needs_most_of_a_window_without_progress():
    detector = StagnationDetector(window_s=2.0, min_progress=0.003)
    times = np.arange(0.0, 1.8, 0.1)
    assert not any(detector.update(t, 0.1) for t in times)  # under 90 % of a window
    assert detector.update(1.8, 0.1)
    detector.reset()
    progress = [detector.update(t, 0.1 - 0.01 * t) for t in np.arange(0.0, 5.0, 0.1)]
    assert not any(progress)  # 2 cm per window: progress
    with pytest.raises(ValueError, match="window_s"):
        StagnationDetector(0.0, 0.003)


def _hidden_phase(jacobian, true_j, x, mask):
    """Feature B (rows 2-3) hidden and predicted through J itself, as DeformationControl
    predicts a hidden feature from its last sighting, while the gripper moves on."""
    seen_at, last = x.copy(), true_j[2:] @ x
    for k in range(100):  # 0.15 m
        x = x + 0.0015 * np.array([1.0, 0.3 * np.sin(k / 5)])
        y = np.concatenate([true_j[:2] @ x, last + jacobian.J[2:] @ (x - seen_at)])
        jacobian.observe(x, y, mask)
    return jacobian.J


def test_rows_predicted_through_j_teach_it_nothing():
    true_j = np.array([[1.0, 0.0], [0.0, 1.0], [0.4, 0.1], [0.1, 0.4]])
    jacobian = BroydenJacobian(4, 2, alpha=0.1, min_step=0.001)
    x = np.zeros(2)
    for k in range(300):  # both features seen: J learns every row
        x = x + 0.002 * np.array([np.cos(k / 10), np.sin(k / 10)])
        jacobian.observe(x, true_j @ x)
    learned = jacobian.J.copy()
    unmasked = BroydenJacobian(4, 2, alpha=0.1, min_step=0.001, J0=learned)
    unmasked.observe(x, true_j @ x)
    measured = np.array([True, True, False, False])
    masked = _hidden_phase(jacobian, true_j, x, measured)
    assert np.array_equal(masked[2:], learned[2:])  # B's rows kept what was measured
    assert np.abs(masked).max() < 2.0
    # learning from the predicted rows feeds J back into J: the rows run away
    assert np.abs(_hidden_phase(unmasked, true_j, x, None)[2:]).max() > 1e6
