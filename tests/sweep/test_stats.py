"""Wilson intervals and quantiles against values worked out from the formulas."""

from __future__ import annotations

import math

import pytest

from clothbt.sweep import quantile, wilson_interval
from clothbt.sweep._stats import failure_counts, success_rate


@pytest.mark.parametrize(
    ("k", "n", "low", "high"),
    [
        (0, 10, 0.0, 0.27753),
        (5, 10, 0.23659, 0.76341),
        (10, 10, 0.72247, 1.0),
        (2, 4, 0.15004, 0.84996),
        (1, 1, 0.20654, 1.0),
        (37, 100, 0.28182, 0.46779),
    ],
)
def test_wilson_interval(k, n, low, high):
    got = wilson_interval(k, n)
    assert got == pytest.approx((low, high), abs=1e-5)


def test_wilson_interval_is_inside_the_unit_interval_and_contains_the_rate():
    for n in range(1, 60):
        for k in range(n + 1):
            low, high = wilson_interval(k, n)
            assert 0.0 <= low <= k / n <= high <= 1.0
    assert wilson_interval(0, 0) == (0.0, 1.0)  # no runs: nothing known


def test_quantile_interpolates_like_numpy():
    values = [7.0, 1.0, 3.0, 10.0, 4.0]
    assert quantile(values, 0.5) == 4.0
    assert quantile(values, 0.9) == pytest.approx(8.8)
    assert quantile([2.0], 0.9) == 2.0 and quantile([], 0.5) is None


def test_success_rate_and_failure_reasons_grouped_across_numbers():
    records = [
        {"success": True, "status": "SUCCESS"},
        {
            "success": False,
            "status": "TIMEOUT",
            "error_kind": None,
            "failure_reason": "the scene's max_time of 40.0 s was reached",
        },
        {
            "success": False,
            "status": "TIMEOUT",
            "error_kind": None,
            "failure_reason": "the scene's max_time of 60 s was reached",
        },
    ]
    rate = success_rate(records)
    assert rate["runs"] == 3 and rate["successes"] == 1 and math.isclose(rate["rate"], 0.3333)
    assert failure_counts(records) == [
        {
            "status": "TIMEOUT",
            "error_kind": None,
            "count": 2,
            "reason": "the scene's max_time of N s was reached",
        }
    ]
