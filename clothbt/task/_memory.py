"""The task's one memory of where each feature was last seen, and of the one held."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..adapters import FeatureFrame


@dataclass(frozen=True)
class Sighting:
    """Where a feature was seen: xy (m, world), the frame's time (s) and the tcp's xy (m,
    world) when the frame was read (None when the reader did not know it)."""

    xy: np.ndarray
    time: float
    tcp_xy: np.ndarray | None


@dataclass(frozen=True)
class HeldFeature:
    """The feature the gripper holds: where it was last measured, and the tcp then (m, world).

    Under fixed-point contact it moves with the gripper, so while the gripper hides it from
    the camera its position is `feature_xy + (tcp_xy_now - tcp_xy)`.
    """

    feature_id: int
    feature_xy: np.ndarray
    tcp_xy: np.ndarray

    def predicted_xy(self, tcp_xy: np.ndarray) -> np.ndarray:
        """(2,) m, where the held feature is with the tcp at `tcp_xy`."""
        moved: np.ndarray = self.feature_xy + (np.asarray(tcp_xy, float) - self.tcp_xy)
        return moved


class FeatureMemory:
    """Where each feature was last seen (across nodes), which one the gripper holds, and
    predictions for the hidden ones: the arm hides markers from the overhead camera, and a
    node that starts while one is hidden can still use where it was.

    Fed by `TaskContext.observe()` with every frame a node reads. Displacements of hidden
    features are counted from the tcp of their last sighting, or from where the tcp was when
    the current pull started (`start_pull`) if they were seen before it: the cloth follows
    the gripper only while it is held.
    """

    def __init__(self) -> None:
        self._seen: dict[int, Sighting] = {}
        self.held: HeldFeature | None = None
        self._pull: tuple[float, np.ndarray] | None = None  # (clock time s, tcp xy m)

    def observe(self, frame: FeatureFrame, tcp_xy: np.ndarray | None = None) -> None:
        """Remember every visible feature of `frame` (and re-anchor the held one)."""
        tcp = None if tcp_xy is None else np.array(tcp_xy[:2], dtype=float)
        for index in np.flatnonzero(frame.visible):
            feature_id = int(frame.ids[index])
            xy = frame.xyz[index, :2].copy()
            self._seen[feature_id] = Sighting(xy, float(frame.timestamp), tcp)
            held = self.held
            if held is not None and held.feature_id == feature_id and tcp is not None:
                self.held = HeldFeature(feature_id, xy.copy(), tcp.copy())

    def last_seen(self, feature_id: int) -> Sighting | None:
        """The last sighting of the feature, None if no frame saw it."""
        return self._seen.get(int(feature_id))

    def hold(self, feature_id: int, feature_xy: np.ndarray, tcp_xy: np.ndarray) -> None:
        """The gripper now holds `feature_id`, measured at `feature_xy` with the tcp at
        `tcp_xy` (m, world)."""
        self.held = HeldFeature(
            int(feature_id), np.array(feature_xy[:2], float), np.array(tcp_xy[:2], float)
        )

    def release(self) -> None:
        self.held = None

    def start_pull(self, time_s: float, tcp_xy: np.ndarray) -> None:
        """A pull on the held cloth starts now, with the tcp at `tcp_xy` (m, world): features
        seen before moved only from here on."""
        self._pull = (float(time_s), np.array(tcp_xy[:2], float))

    def predicted_xy(
        self, feature_id: int, tcp_xy: np.ndarray, now: float, *, follows: np.ndarray,
        max_age_s: float,
    ) -> np.ndarray | None:  # fmt: skip
        """(2,) m, where a hidden feature is now, with the tcp at `tcp_xy`, or None when it
        cannot be known.

        The held feature moves with the gripper. Another one moves from its last sighting by
        `follows` (2 x 2: how it follows the tcp, e.g. its rows of the deformation Jacobian)
        times the tcp's displacement, if it was seen within `max_age_s`.
        """
        tcp = np.asarray(tcp_xy, float)[:2]
        held = self.held
        if held is not None and held.feature_id == feature_id:
            return held.predicted_xy(tcp)
        seen = self._seen.get(int(feature_id))
        if seen is None or now - seen.time > max_age_s:
            return None
        reference = seen.tcp_xy
        pull = self._pull
        if pull is not None and (reference is None or seen.time < pull[0]):
            reference = pull[1]
        if reference is None:
            return np.array(seen.xy, dtype=float)
        predicted: np.ndarray = seen.xy + np.asarray(follows, float) @ (tcp - reference)
        return predicted
