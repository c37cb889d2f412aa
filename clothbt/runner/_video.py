"""`overhead.mp4`: the overhead camera's view with what a person wants to see drawn over
it (targets, the markers as perceived and where they really are, the base path, the
running node, time and error), encoded as H.264 (yuv420p, faststart) so browsers play it.

ffmpeg comes from the imageio-ffmpeg wheel (it ships the binary); frames are piped to it.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

# BGR colours (OpenCV)
TARGET = (0, 215, 255)  # amber cross: where a feature must go
MEASURED = (255, 160, 0)  # blue ring: where the feature sensor sees it
TRUTH = (60, 220, 60)  # green dot: where it is (simulation ground truth)
PATH = (230, 80, 230)  # magenta line: where the base went
TEXT = (255, 255, 255)
SHADOW = (0, 0, 0)


@dataclass
class OverlayState:
    """What one frame shows on top of the image. Positions in m, world frame."""

    time_s: float
    node: str
    error_m: float | None
    targets_xyz: dict[int, np.ndarray]  # feature id -> target on the table top
    measured_xyz: dict[int, np.ndarray] = field(default_factory=dict)
    truth_xyz: dict[int, np.ndarray] = field(default_factory=dict)
    base_path_xyz: list[np.ndarray] = field(default_factory=list)  # on the ground


def draw_overlay(image: np.ndarray, camera, state: OverlayState) -> np.ndarray:
    """`image` (BGR, camera.height x camera.width) with the overlay drawn in place.
    `camera` is a `clothbt.perception.PinholeCamera` (its `project` maps world points)."""

    def pixels(points: Iterable[np.ndarray]) -> list[tuple[int, int] | None]:
        stacked = [np.asarray(p, float) for p in points]
        if not stacked:
            return []
        uv, in_front = camera.project(np.asarray(stacked))
        found: list[tuple[int, int] | None] = []
        for (u, v), ok in zip(uv, in_front, strict=True):
            visible = ok and bool(np.isfinite(u) and np.isfinite(v))
            found.append((int(np.rint(u)), int(np.rint(v))) if visible else None)
        return found

    path = [p for p in pixels(state.base_path_xyz) if p is not None]
    if len(path) >= 2:
        cv2.polylines(image, [np.asarray(path, np.int32)], False, PATH, 2, cv2.LINE_AA)
    if path:
        cv2.circle(image, path[-1], 6, PATH, -1, cv2.LINE_AA)
    ids = sorted(state.targets_xyz)
    targets = dict(zip(ids, pixels(state.targets_xyz[i] for i in ids), strict=True))
    measured_ids = sorted(state.measured_xyz)
    measured = dict(zip(measured_ids, pixels(state.measured_xyz[i] for i in measured_ids),
                        strict=True))  # fmt: skip
    truth_ids = sorted(state.truth_xyz)
    truth = dict(zip(truth_ids, pixels(state.truth_xyz[i] for i in truth_ids), strict=True))
    for where in truth.values():
        if where is not None:
            cv2.circle(image, where, 4, TRUTH, -1, cv2.LINE_AA)
    for fid, where in measured.items():
        if where is None:
            continue
        cv2.circle(image, where, 9, MEASURED, 2, cv2.LINE_AA)
        goal = targets.get(fid)
        if goal is not None:
            cv2.line(image, where, goal, MEASURED, 1, cv2.LINE_AA)
    for fid, where in targets.items():
        if where is None:
            continue
        x, y = where
        cv2.line(image, (x - 7, y - 7), (x + 7, y + 7), TARGET, 2, cv2.LINE_AA)
        cv2.line(image, (x - 7, y + 7), (x + 7, y - 7), TARGET, 2, cv2.LINE_AA)
        _text(image, str(fid), (x + 9, y - 9), 0.5)
    error = "-" if state.error_m is None else f"{state.error_m:.3f} m"
    _text(image, f"t = {state.time_s:6.2f} s   error {error}", (10, 24), 0.6)
    _text(image, state.node or "-", (10, 50), 0.6)
    return image


def _text(image: np.ndarray, text: str, origin: tuple[int, int], scale: float) -> None:
    font = cv2.FONT_HERSHEY_SIMPLEX
    cv2.putText(image, text, origin, font, scale, SHADOW, 3, cv2.LINE_AA)
    cv2.putText(image, text, origin, font, scale, TEXT, 1, cv2.LINE_AA)


class H264Writer:
    """Frames (BGR, all of one size) to an H.264 mp4 that browsers play."""

    def __init__(self, path: Path, fps: float):
        self.path = Path(path)
        self.fps = float(fps)
        self._frames: Any = None  # ffmpeg's frame generator, started by the first frame
        self.count = 0

    def write(self, image: np.ndarray) -> None:
        if self._frames is None:
            import imageio_ffmpeg

            height, width = image.shape[:2]
            self._frames = imageio_ffmpeg.write_frames(
                str(self.path), (width, height), fps=self.fps, codec="libx264",
                pix_fmt_in="bgr24", pix_fmt_out="yuv420p", macro_block_size=2,
                ffmpeg_log_level="error", output_params=["-movflags", "+faststart"],
            )  # fmt: skip
            self._frames.send(None)  # start ffmpeg
        self._frames.send(np.ascontiguousarray(image[:, :, :3]).tobytes())
        self.count += 1

    def close(self) -> None:
        if self._frames is not None:
            self._frames.close()
            self._frames = None


class OverheadVideo:
    """Full frames of the scene's camera at `fps` of simulated time, with the overlay
    (the camera sensor itself renders only windows around the markers)."""

    def __init__(self, path: Path, session, fps: float = 10.0):
        from ..adapters.sim.camera import build_scene_renderer

        self.session = session
        self._renderer = build_scene_renderer(session.world, session.scene)
        self._camera = self._renderer.camera
        self._writer = H264Writer(path, fps)
        self._period = 1.0 / fps
        self._next = 0.0  # s, clock time of the next frame
        height = float(session.scene.table.height)
        self._targets = {int(k): np.array([v[0], v[1], height])
                         for k, v in session.task.targets.items()}  # fmt: skip
        self._path: list[np.ndarray] = []

    def capture(self, node: str, measured_xy: dict[int, np.ndarray], truth) -> None:
        """One tick: maybe a frame. `measured_xy`: the sensor's features (m, xy);
        `truth`: the world's GroundTruth."""
        now = self.session.clock.now()
        pose = self.session.task.base.pose()
        if not self._path or np.linalg.norm(self._path[-1][:2] - pose[:2]) > 0.005:
            self._path.append(np.array([pose[0], pose[1], 0.0]))
        if now < self._next - 1e-9:
            return
        self._next = now + self._period
        height = float(self.session.scene.table.height)
        state = OverlayState(
            time_s=now, node=node, error_m=float(truth.stacked_error),
            targets_xyz=self._targets,
            measured_xyz={k: np.array([v[0], v[1], height]) for k, v in measured_xy.items()},
            truth_xyz={int(f): np.asarray(xyz, float)
                       for f, xyz in zip(truth.feature_ids, truth.feature_xyz, strict=True)},
            base_path_xyz=self._path,
        )  # fmt: skip
        self._writer.write(draw_overlay(self._renderer.render(), self._camera, state))

    def close(self) -> None:
        self._writer.close()
