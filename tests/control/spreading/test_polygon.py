"""Polygon geometry of the perceived cloth region."""

from __future__ import annotations

import math

import numpy as np
import pytest

from clothbt.control.spreading.polygon import (
    contains,
    counter_clockwise,
    distance_to_boundary,
    sample_inside,
    signed_area,
)

SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
# an L: the unit square with its top-right quarter cut away
ELL = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.5], [0.5, 0.5], [0.5, 1.0], [0.0, 1.0]])


def test_area_is_signed_by_orientation():
    assert signed_area(SQUARE) == pytest.approx(1.0)
    assert signed_area(SQUARE[::-1]) == pytest.approx(-1.0)
    assert signed_area(ELL) == pytest.approx(0.75)
    np.testing.assert_array_equal(counter_clockwise(SQUARE[::-1]), SQUARE[::-1][::-1])


def test_contains_a_concave_outline_either_orientation():
    points = np.array([[0.25, 0.25], [0.75, 0.75], [0.25, 0.75], [0.75, 0.25], [1.5, 0.5]])
    expected = [True, False, True, True, False]
    assert contains(ELL, points).tolist() == expected
    assert contains(ELL[::-1], points).tolist() == expected


def test_distance_to_the_nearest_edge():
    d = distance_to_boundary(ELL, np.array([[0.25, 0.25], [0.75, 0.75], [0.5, 0.5]]))
    np.testing.assert_allclose(d, [0.25, math.hypot(0.25, 0.25) * 0 + 0.25, 0.0], atol=1e-12)


def test_samples_lie_inside_on_the_spacing_grid():
    angle = np.linspace(0.0, 2.0 * math.pi, 200, endpoint=False)
    disc = 0.3 * np.stack([np.cos(angle), np.sin(angle)], axis=1) + np.array([1.05, -0.4])
    samples = sample_inside(disc, 0.05)
    assert np.all(np.linalg.norm(samples - [1.05, -0.4], axis=1) <= 0.3 + 1e-9)
    # about area / spacing^2 of them, on multiples of the spacing
    assert abs(len(samples) - math.pi * 0.09 / 0.0025) < 10
    np.testing.assert_allclose(samples / 0.05, np.round(samples / 0.05), atol=1e-9)
    with pytest.raises(ValueError, match="spacing"):
        sample_inside(disc, 0.0)
