"""Feature positions straight from the simulated mesh, optionally noisy and lossy."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from clothbt.adapters._protocols import FeatureFrame

if TYPE_CHECKING:
    from ._world import SimWorld


class GroundTruthFeatureSensor:
    """Implements `clothbt.adapters.FeatureSensor` from the world's ground truth.

    noise_std: m, standard deviation of Gaussian noise added to x, y and z.
    dropout: probability that a feature is reported not visible (xyz NaN) in a frame.
    A feature on a part of the cloth turned over (a folded corner: its marker faces down) is
    not visible, as the camera would not see it.
    rate_hz: measurement rate (the paper's camera: 30 Hz); between measurements the
      last frame is returned. None measures on every call.
    seed: noise and dropout draws; None uses the world's seed. Same seed, same frames.
    """

    def __init__(
        self,
        world: SimWorld,
        *,
        noise_std: float = 0.0,
        dropout: float = 0.0,
        rate_hz: float | None = None,
        seed: int | None = None,
    ):
        if noise_std < 0.0:
            raise ValueError(f"noise_std must be >= 0 m (got {noise_std})")
        if not 0.0 <= dropout < 1.0:
            raise ValueError(f"dropout must be in [0, 1) (got {dropout})")
        if rate_hz is not None and rate_hz <= 0.0:
            raise ValueError(f"rate_hz must be > 0 (got {rate_hz})")
        self._world = world
        self._noise_std = float(noise_std)
        self._dropout = float(dropout)
        self._period = None if rate_hz is None else 1.0 / rate_hz
        self._rng = np.random.default_rng(world.seed if seed is None else seed)
        self._last: FeatureFrame | None = None
        self._feature_cells: list[tuple[np.ndarray, float, float]] | None = None

    def features(self) -> FeatureFrame:
        now = self._world.time
        if (
            self._last is not None
            and self._period is not None
            and now - self._last.timestamp < self._period - 1e-9
        ):
            return self._last
        xyz = self._world.feature_positions()
        if self._noise_std > 0.0:
            xyz = xyz + self._rng.normal(0.0, self._noise_std, size=xyz.shape)
        visible = ~self._face_down()
        if self._dropout > 0.0:
            visible &= self._rng.random(len(xyz)) >= self._dropout
        xyz = np.where(visible[:, None], xyz, np.nan)
        self._last = FeatureFrame(
            ids=self._world.feature_ids, xyz=xyz, visible=visible, timestamp=now
        )
        return self._last

    def _face_down(self) -> np.ndarray:
        """(k,) bool: features whose marker faces down: the normal of the cloth's bilinear
        patch at the feature (the grid cell around its uv) points below the horizon, as on a
        folded-over corner. A single vertex flipped by a wrinkle beside it does not turn the
        patch (the camera still sees such a marker)."""
        if self._feature_cells is None:
            grid = self._world.cloth_grid
            cells = []
            for feature in self._world.scene_config.features:
                vertices, weights = grid.bilinear(feature.uv)
                # (tx, ty) inside the cell from its weights: w1 + w3 = tx, w2 + w3 = ty
                cells.append((vertices, weights[1] + weights[3], weights[2] + weights[3]))
            self._feature_cells = cells
        positions = self._world.cloth_vertices()
        down = np.zeros(len(self._feature_cells), dtype=bool)
        for row, (vertices, tx, ty) in enumerate(self._feature_cells):
            p00, p10, p01, p11 = positions[vertices]
            along_u = (1.0 - ty) * (p10 - p00) + ty * (p11 - p01)
            along_v = (1.0 - tx) * (p01 - p00) + tx * (p11 - p10)
            down[row] = along_u[0] * along_v[1] - along_u[1] * along_v[0] < 0.0
        return down
