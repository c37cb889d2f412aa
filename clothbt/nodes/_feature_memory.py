"""Where each feature was last seen, remembered across nodes."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..adapters import FeatureFrame, FeatureSensor


class RememberingFeatureSensor:
    """A FeatureSensor that passes frames through and remembers, per feature, the xy (m,
    world) and time (s) of its last sighting: the arm hides markers from the overhead
    camera, and a node that starts while one is hidden can still use where it was."""

    def __init__(self, sensor: FeatureSensor):
        self.sensor = sensor
        self._seen: dict[int, tuple[np.ndarray, float]] = {}

    def features(self) -> FeatureFrame:
        frame = self.sensor.features()
        for index in np.flatnonzero(frame.visible):
            self._seen[int(frame.ids[index])] = (frame.xyz[index, :2].copy(), frame.timestamp)
        return frame

    def last_seen(self, feature_id: int) -> tuple[np.ndarray, float] | None:
        """(xy m, time s) of the last frame that saw the feature, None if none did."""
        seen = self._seen.get(int(feature_id))
        return None if seen is None else (seen[0].copy(), seen[1])

    def __getattr__(self, name: str):
        return getattr(self.sensor, name)  # the rest of the adapter's interface
