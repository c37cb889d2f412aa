"""Online Broyden estimate of the deformation Jacobian (the paper's eq. 6)."""

from __future__ import annotations

import numpy as np


def identity_per_feature(n_task: int, n_input: int, feature_dim: int | None = None) -> np.ndarray:
    """Initial deformation Jacobian "each feature moves like the gripper".

    The task vector stacks k = n_task / feature_dim features of `feature_dim` coordinates
    (default: feature_dim = n_input). Each feature gets the block eye(feature_dim, n_input):
    a gripper motion along an input axis moves every feature by the same amount along the
    same axis. Examples: 2-D features and 2-D input (the paper's planar spreading): k stacked
    2x2 identities; 3-D features and 3-D input: k stacked 3x3 identities; 3-D features and a
    planar 2-D input: blocks [[1, 0], [0, 1], [0, 0]] (height does not follow).
    """
    feature_dim = n_input if feature_dim is None else feature_dim
    if feature_dim <= 0 or n_task % feature_dim != 0:
        raise ValueError(
            f"n_task={n_task} is not a whole number of features of dimension {feature_dim}; "
            "pass feature_dim (coordinates per feature) or J0 explicitly"
        )
    return np.tile(np.eye(feature_dim, n_input), (n_task // feature_dim, 1))


class BroydenJacobian:
    """Estimate J of dy = J dx from observed (dx, dy) pairs, model free.

    Update (eq. 6): J <- J + alpha (dy - J dx) dx^T / (dx^T dx), applied only when
    ||dx|| >= min_step: below that the measured dy is dominated by sensor noise and dividing
    by dx^T dx would amplify it. dx is the end-effector displacement (m), dy the task change
    (units of the task, here m), so J is dimensionless for position features.

    Fed per control step with `observe(x, y)` (the end effector and the task vector now), it
    accumulates small steps: the update comes once the end effector has moved `min_step`
    from where the last one left it. `interrupt()` after a gap in the measurements. Rows of
    y that were not measured (`observe(x, y, measured)`: a hidden feature predicted through
    J itself) keep their J rows: learning from them feeds J back into J, and such rows grew
    without bound over a long occlusion (1e10 after 30 s, seen in a sweep).

    `alpha` in (0, 1] trades update speed (1 = the new J reproduces the last step exactly)
    against noise rejection. `J0=None` starts from `identity_per_feature` (see there).
    """

    def __init__(
        self,
        n_task: int,
        n_input: int,
        alpha: float = 0.1,
        J0: np.ndarray | None = None,
        min_step: float = 1e-3,
        *,
        feature_dim: int | None = None,
    ) -> None:
        if not 0.0 < alpha <= 1.0:
            raise ValueError(f"alpha must be in (0, 1], got {alpha}")
        if min_step < 0.0:
            raise ValueError(f"min_step must be >= 0 (m), got {min_step}")
        self.n_task = int(n_task)
        self.n_input = int(n_input)
        self.alpha = float(alpha)
        self.min_step = float(min_step)
        if J0 is None:
            initial = identity_per_feature(self.n_task, self.n_input, feature_dim)
        else:
            initial = np.array(J0, dtype=float)
            if initial.shape != (self.n_task, self.n_input):
                raise ValueError(
                    f"J0 has shape {initial.shape}, expected (n_task, n_input) = "
                    f"{(self.n_task, self.n_input)}"
                )
        self._initial = initial.copy()
        self.J = initial
        self.n_updates = 0
        self.n_skipped = 0
        # (x, y, measured rows) where the last update left off
        self._reference: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    def observe(self, x: np.ndarray, y: np.ndarray, measured: np.ndarray | None = None) -> bool:
        """The end effector is at `x` (n_input) and the task at `y` (n_task): update J with
        the step from the reference once it is at least `min_step` long (then the reference
        moves here). `measured`: (n_task,) bool, the rows of y measured now (default all);
        a row is learned from only when measured at both ends of the step. True when J was
        updated."""
        x = np.array(x, dtype=float).reshape(self.n_input)
        y = np.array(y, dtype=float).reshape(self.n_task)
        rows = (np.ones(self.n_task, dtype=bool) if measured is None
                else np.asarray(measured, dtype=bool).reshape(self.n_task))  # fmt: skip
        if self._reference is None:
            self._reference = (x, y, rows)
            return False
        x_ref, y_ref, rows_ref = self._reference
        dx = x - x_ref
        if float(dx @ dx) < self.min_step * self.min_step:
            return False
        updated = self.update(dx, y - y_ref, rows & rows_ref)
        self._reference = (x, y, rows)
        return updated

    def interrupt(self) -> None:
        """The measurements had a gap: the next `observe` starts a new reference."""
        self._reference = None

    def update(self, dx: np.ndarray, dy: np.ndarray, rows: np.ndarray | None = None) -> bool:
        """Fold in one observed step (only the task `rows` given, (n_task,) bool; default
        all); returns False (and leaves J unchanged) when skipped."""
        dx = np.asarray(dx, dtype=float).reshape(self.n_input)
        dy = np.asarray(dy, dtype=float).reshape(self.n_task)
        learn = np.ones(self.n_task, dtype=bool) if rows is None else np.asarray(rows, bool)
        step_squared = float(dx @ dx)
        if step_squared < self.min_step * self.min_step or step_squared == 0.0 or not learn.any():
            self.n_skipped += 1
            return False
        if not (np.all(np.isfinite(dx)) and np.all(np.isfinite(dy[learn]))):
            raise ValueError("Broyden update got non-finite dx or dy")
        residual = np.where(learn, dy - self.J @ dx, 0.0)
        self.J = self.J + (self.alpha / step_squared) * np.outer(residual, dx)
        self.n_updates += 1
        return True

    def reset(self) -> None:
        """Back to the initial estimate (e.g. after a new grasp)."""
        self.J = self._initial.copy()
        self.n_updates = 0
        self.n_skipped = 0
        self._reference = None
