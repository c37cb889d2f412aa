"""Standing stops around the table and what the arm reaches from them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from clothbt.control import TableTop
from clothbt.control.mpc import BaseKeepOut
from clothbt.control.spreading.stops import (
    horizontal_reach,
    stops_around_table,
    walking_distance,
)

TABLE = TableTop(centre_xy=(0.4, -0.2), yaw=0.5, size_xy=(2.0, 1.0), top_height=0.3)
KEEP_OUT = BaseKeepOut(TABLE, safe_distance=0.1, footprint_radius=0.25)
ARM_BASE = np.array([0.12, 0.0, 0.45])  # m, in the base frame


def test_horizontal_reach_at_the_table_top():
    assert horizontal_reach(0.5, 0.6, 0.3) == pytest.approx(0.4)
    assert horizontal_reach(0.2, 0.6, 0.3) == 0.0


def test_stops_face_the_table_at_the_safe_distance_and_cover_each_side():
    stops = stops_around_table(KEEP_OUT, ARM_BASE, reach=0.6, spacing=0.2)
    assert {s.side for s in stops} == {0, 1, 2, 3}
    for stop in stops:
        clearance = float(KEEP_OUT.clearance(stop.xy))
        assert clearance == pytest.approx(0.02, abs=1e-9)
        # facing the table: a step forward gets closer to it
        ahead = stop.xy + 0.05 * np.array([math.cos(stop.pose[2]), math.sin(stop.pose[2])])
        assert TABLE.distance_outside_xy(ahead) < TABLE.distance_outside_xy(stop.xy)
        np.testing.assert_allclose(np.linalg.norm(stop.arm_base_xy - stop.xy), 0.12)
        assert stop.reach_xy == pytest.approx(math.sqrt(0.6**2 - 0.15**2))
    long_side = [s for s in stops if s.side == 1]
    assert len(long_side) == 11  # 2.0 m every 0.2 m, both ends included
    gaps = np.linalg.norm(np.diff([s.xy for s in long_side], axis=0), axis=1)
    np.testing.assert_allclose(gaps, 0.2, atol=1e-9)


def test_every_point_near_an_edge_is_reached_from_some_stop():
    stops = stops_around_table(KEEP_OUT, ARM_BASE, reach=0.6, spacing=0.15)
    local = np.array([[x, y] for x in np.linspace(-0.95, 0.95, 20) for y in (-0.45, 0.45)])
    points = local @ TABLE.rotation_table_to_world.T + np.asarray(TABLE.centre_xy)
    reached = np.zeros(len(points), dtype=bool)
    for stop in stops:
        reached |= stop.reaches(points)
    assert reached.all()
    centre = np.asarray(TABLE.centre_xy)[None]  # 0.5 m from the sides: beyond reach
    assert not any(stop.reaches(centre)[0] for stop in stops)


def test_walking_distance_goes_round_the_table_the_shorter_way():
    stops = stops_around_table(KEEP_OUT, ARM_BASE, reach=0.6, spacing=0.2)
    near = [s for s in stops if s.side == 3]
    far = [s for s in stops if s.side == 1]
    along = walking_distance(KEEP_OUT, near[0].xy, near[-1].xy)
    assert along == pytest.approx(np.linalg.norm(near[0].xy - near[-1].xy), abs=1e-6)
    # opposite mid-side stops: half the perimeter of the grown table minus nothing
    mid_near, mid_far = near[len(near) // 2], far[len(far) // 2]
    half = TABLE.half_size_xy + KEEP_OUT.margin + 0.02
    expected = 2.0 * half[1] + 2.0 * half[0]  # a short side plus half of each long side
    assert walking_distance(KEEP_OUT, mid_near.xy, mid_far.xy) == pytest.approx(expected, abs=1e-6)
    assert walking_distance(KEEP_OUT, mid_far.xy, mid_near.xy) == pytest.approx(expected, abs=1e-6)
