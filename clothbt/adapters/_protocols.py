"""What the task nodes may ask of a robot and its sensors. Implemented by `adapters.sim`
(PyBullet) and by hardware adapters; nodes never see which one they talk to.

Frames: the world frame has z up, its origin on the ground (in simulation, the PyBullet
world; on hardware, the motion-capture frame). The base frame is the mobile base's
planar pose: x forward, y left, z up. Units: m, s, rad.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class FeatureFrame:
    """One measurement of the cloth's feature points.

    ids: (n,) int, the feature ids of the scene, always all of them, in a fixed order.
    xyz: (n, 3) m in the world frame; rows of features not visible hold NaN.
    visible: (n,) bool, whether each feature was measured in this frame.
    timestamp: s, clock time of the measurement.
    """

    ids: np.ndarray
    xyz: np.ndarray
    visible: np.ndarray
    timestamp: float

    def xy_of(self, feature_id: int) -> np.ndarray:
        """(2,) m, world xy of one feature."""
        index = int(np.flatnonzero(self.ids == feature_id)[0])
        return self.xyz[index, :2]


@runtime_checkable
class MobileBase(Protocol):
    def pose(self) -> tuple[float, float, float]:
        """(x m, y m, yaw rad) of the base in the world frame."""
        ...

    def send_velocity(self, vx: float, vy: float, wz: float) -> None:
        """Track this twist, in the base frame (m/s forward, m/s left, rad/s), until the
        next command or stop(); the adapter clamps to the robot's limits."""
        ...

    def stop(self) -> None:
        """Command zero velocity."""
        ...

    def stand_up(self) -> None:
        """Start rising to the standing posture (immediate for wheeled bases)."""
        ...

    def is_standing(self) -> bool:
        """True once the standing posture is reached."""
        ...


@runtime_checkable
class Arm(Protocol):
    @property
    def joint_names(self) -> list[str]:
        """Controlled joints, in the order of every joint vector."""
        ...

    def joint_positions(self) -> np.ndarray:
        """(n,) rad."""
        ...

    def send_joint_velocities(self, dq: np.ndarray) -> None:
        """(n,) rad/s, held until the next command or stop(); clamped to the limits."""
        ...

    def stop(self) -> None:
        """Command zero joint velocity."""
        ...

    def home(self) -> None:
        """Start moving to the home angles (joint space, within speed limits)."""
        ...

    def is_home(self) -> bool:
        """True once every joint is at its home angle."""
        ...


@runtime_checkable
class Gripper(Protocol):
    def open(self) -> None:
        """Open the fingers and release anything held."""
        ...

    def close(self) -> None:
        """Close the fingers; whatever lies between them is held (fixed-point contact).
        Closing on nothing is not an error: see is_grasping()."""
        ...

    def is_closed(self) -> bool:
        """True when the fingers have finished closing."""
        ...

    def is_grasping(self) -> bool:
        """True when the closed fingers hold cloth (simulation: at least one vertex)."""
        ...


@runtime_checkable
class FeatureSensor(Protocol):
    def features(self) -> FeatureFrame:
        """The latest measurement (not blocking)."""
        ...


@runtime_checkable
class TableHeightSensor(Protocol):
    def table_height(self) -> float:
        """m, the height of the table top in the world frame as the robot perceives it now
        (each call a new measurement; not blocking)."""
        ...


@runtime_checkable
class Clock(Protocol):
    """Same contract as `clothbt.bt`'s clock, so one object serves the tree and nodes."""

    def now(self) -> float:
        """s since a fixed origin; never decreases."""
        ...

    def sleep(self, seconds: float) -> None:
        """Let `seconds` pass (a simulated clock steps the world instead of blocking)."""
        ...


@runtime_checkable
class SteppedClock(Clock, Protocol):
    """A simulation clock: time moves only by whole physics steps."""

    @property
    def dt(self) -> float:
        """s per step."""
        ...

    def step(self, steps: int = 1) -> None:
        """Advance the simulation by `steps` physics steps."""
        ...
