"""The boundary between task nodes and robots: Protocols and the data they exchange.

`clothbt.adapters.sim` implements them with PyBullet (imported only on demand, so this
package stays free of PyBullet).
"""

from __future__ import annotations

from ._cloth import ClothObservation, ClothSensor
from ._errors import AdapterError
from ._protocols import (
    Arm,
    Clock,
    FeatureFrame,
    FeatureSensor,
    Gripper,
    MobileBase,
    SteppedClock,
    TableHeightSensor,
)
from ._table_height import KnownTableHeight

__all__ = [
    "AdapterError",
    "Arm",
    "Clock",
    "ClothObservation",
    "ClothSensor",
    "FeatureFrame",
    "FeatureSensor",
    "Gripper",
    "KnownTableHeight",
    "MobileBase",
    "SteppedClock",
    "TableHeightSensor",
]
