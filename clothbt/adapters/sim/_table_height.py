"""The table height a simulated robot perceives: the true one plus a depth sensor's noise."""

from __future__ import annotations

import math

import numpy as np


class NoisyTableHeight:
    """Implements `clothbt.adapters.TableHeightSensor`: `height` (m, world) plus zero-mean
    Gaussian noise of std `noise_std` (m) per measurement, drawn from `rng` (the run's seeded
    generator: same seed, same run). The scene's `simulation.table_height_noise` sets the
    std: a grasp can then close above the cloth and miss, as a real one can."""

    def __init__(self, height: float, noise_std: float, rng: np.random.Generator):
        if not math.isfinite(height) or not (math.isfinite(noise_std) and noise_std >= 0.0):
            raise ValueError(
                f"need a finite height and a noise std >= 0 (m), got {height}, {noise_std}"
            )
        self.height = float(height)
        self.noise_std = float(noise_std)
        self._rng = rng

    def table_height(self) -> float:
        return self.height + float(self._rng.normal(0.0, self.noise_std))
