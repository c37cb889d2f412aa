"""ClothObservation's geometry, FakeClothSensor, and the ClothSensor contract: the fake
passes it, and the usual mistakes (clockwise outline, millimetres, a blocking call, an
area that is not the outline's) are each caught by their clause."""

from __future__ import annotations

import time

import numpy as np
import pytest

from clothbt.adapters import ClothObservation, ClothSensor
from clothbt.bt import ManualClock
from clothbt.testing import ClothSensorContract, FakeClothSensor, check_cloth_sensor

TABLE = np.array([[-0.8, -0.4], [0.8, -0.4], [0.8, 0.4], [-0.8, 0.4]])
CLOTH = np.array([[-0.5, -0.25], [0.5, -0.25], [0.5, 0.25], [-0.5, 0.25]])


def test_contains_and_sample_follow_the_outline():
    # an L shape: the notch (x > 0, y > 0) is outside
    outline = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], float) - 1.0
    observation = ClothObservation(1.5, outline, 3.0)
    inside = observation.contains(np.array([[-0.5, -0.5], [0.5, -0.5], [-0.5, 0.5], [0.5, 0.5]]))
    assert inside.tolist() == [True, True, True, False]
    samples = observation.sample(0.1)
    assert len(samples) == pytest.approx(300, abs=10)  # 3 m^2 at 0.1 m spacing
    assert observation.contains(samples).all()
    with pytest.raises(ValueError, match="spacing_m"):
        observation.sample(0.0)
    nothing = ClothObservation.nothing(2.0)
    assert not nothing.seen and nothing.area_m2 == 0.0 and nothing.timestamp == 2.0
    assert nothing.sample(0.1).shape == (0, 2)
    assert not nothing.contains(np.zeros((3, 2))).any()


def test_the_fake_reports_its_polygon_counter_clockwise_on_its_clock():
    clock = ManualClock()
    sensor = FakeClothSensor(clock, CLOTH[::-1])  # given clockwise
    clock.advance(0.7)
    observation = sensor.cloth()
    assert isinstance(sensor, ClothSensor)
    assert observation.timestamp == pytest.approx(0.7)
    np.testing.assert_allclose(observation.outline_xy, CLOTH)
    assert observation.area_m2 == pytest.approx(0.5)
    sensor.hide()
    assert not sensor.cloth().seen
    spread = FakeClothSensor.rectangle(clock, (0.1, 0.0), (1.0, 0.5), yaw=np.pi / 2)
    assert spread.cloth().contains(np.array([[0.1, 0.45], [0.6, 0.0]])).tolist() == [True, False]


def _contract(factory, **options) -> ClothSensorContract:
    return ClothSensorContract(factory, table_corners_xy=TABLE, expected_area_m2=0.5, **options)


@pytest.mark.parametrize("clause", ClothSensorContract.CLAUSES)
def test_the_fake_passes_every_clause(clause):
    clock = ManualClock()

    def silent():
        sensor = FakeClothSensor(clock, CLOTH)
        sensor.disconnect()
        return sensor

    _contract(lambda: FakeClothSensor(clock, CLOTH), make_unresponsive=silent).check(clause)


class _Broken:
    """A cloth sensor with one mistake."""

    def __init__(self, outline, area=None, delay=0.0):
        self.outline, self.area, self.delay = np.asarray(outline, float), area, delay

    def cloth(self) -> ClothObservation:
        time.sleep(self.delay)
        x, y = self.outline[:, 0], self.outline[:, 1]
        enclosed = abs(0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))
        area = enclosed if self.area is None else self.area
        return ClothObservation(0.0, self.outline, area)


@pytest.mark.parametrize(
    ("broken", "clause", "words"),
    [
        (_Broken(CLOTH[::-1]), "outline_is_counter_clockwise_and_encloses_the_area", "clockwise"),
        (_Broken(CLOTH, area=0.2), "outline_is_counter_clockwise_and_encloses_the_area",
         "encloses"),
        (_Broken(CLOTH * 1000.0), "outline_lies_on_the_table", "beyond the table"),
        (_Broken(CLOTH * 0.5), "area_is_the_cloth_s", "the cloth's 0.5000"),
        (_Broken(CLOTH, delay=0.4), "call_does_not_block", "took"),
    ],
)  # fmt: skip
def test_each_mistake_is_caught_by_its_clause(broken, clause, words):
    report = _contract(lambda: broken, max_call_s=0.2).run([clause])
    assert report.outcome_of(clause) == "failed", str(report)
    assert words in report.failures[0].message


def test_check_raises_naming_the_broken_clauses():
    with pytest.raises(AssertionError, match="outline_lies_on_the_table"):
        check_cloth_sensor(lambda: _Broken(CLOTH * 1000.0), table_corners_xy=TABLE)
