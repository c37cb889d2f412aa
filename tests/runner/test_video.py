"""The run video: the overlay lands where the camera sees the world points, and the file
is H.264 in yuv420p (what browsers play)."""

from __future__ import annotations

import numpy as np
import pytest

from clothbt.perception import PinholeCamera
from clothbt.runner._video import (
    MEASURED,
    PATH,
    TARGET,
    TRUTH,
    H264Writer,
    OverlayState,
    draw_overlay,
)

CAMERA = PinholeCamera.from_fov(320, 240, 60.0, (0.0, 0.0, 1.5), (0.0, 0.0, 0.0))


def colour_near(image: np.ndarray, pixel: np.ndarray, colour: tuple[int, int, int]) -> bool:
    u, v = np.rint(pixel).astype(int)
    patch = image[v - 3 : v + 4, u - 3 : u + 4].reshape(-1, 3).astype(int)
    return bool(np.any(np.abs(patch - np.asarray(colour)).max(axis=1) <= 10))


def test_overlay_draws_targets_features_path_and_the_node():
    image = np.full((240, 320, 3), 128, np.uint8)
    target = np.array([0.2, 0.1, 0.28])
    measured = np.array([-0.1, 0.05, 0.28])
    truth = np.array([-0.12, -0.1, 0.28])
    path = [np.array([-0.4, -0.3, 0.0]), np.array([0.0, -0.35, 0.0]), np.array([0.3, -0.3, 0.0])]
    state = OverlayState(time_s=3.5, node="DeformationControl", error_m=0.25,
                         targets_xyz={1: target}, measured_xyz={2: measured},
                         truth_xyz={2: truth}, base_path_xyz=path)  # fmt: skip
    drawn = draw_overlay(image.copy(), CAMERA, state)
    pixels, _ = CAMERA.project(np.array([target, measured, truth, path[1]]))
    assert colour_near(drawn, pixels[0], TARGET)
    ring = pixels[1] + [9.0, 0.0]  # the ring around the measured feature (radius 9 px)
    assert colour_near(drawn, ring, MEASURED)
    assert colour_near(drawn, pixels[2], TRUTH)
    assert colour_near(drawn, pixels[3], PATH)
    text_rows = drawn[30:56, 10:200]  # the node's name, drawn in white
    assert np.any(np.all(text_rows == 255, axis=-1))
    assert np.array_equal(drawn[200:210, 300:310], image[200:210, 300:310])  # rest untouched


def test_points_behind_the_camera_are_not_drawn():
    image = np.full((240, 320, 3), 128, np.uint8)
    state = OverlayState(
        time_s=0.0, node="", error_m=None, targets_xyz={1: np.array([0.0, 0.0, 2.0])}
    )  # above the camera
    drawn = draw_overlay(image.copy(), CAMERA, state)
    assert np.array_equal(drawn[60:], image[60:])


def test_h264_yuv420p_that_browsers_play(tmp_path):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    path = tmp_path / "clip.mp4"
    writer = H264Writer(path, fps=10.0)
    for i in range(12):
        frame = np.zeros((240, 320, 3), np.uint8)
        frame[:, : 20 * (i + 1)] = (0, 0, 255)  # a red bar growing
        writer.write(frame)
    writer.close()
    frames = imageio_ffmpeg.read_frames(str(path))
    meta = next(frames)
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p")
    assert meta["size"] == (320, 240) and meta["fps"] == 10.0
    decoded = [np.frombuffer(f, np.uint8).reshape(240, 320, 3) for f in frames]
    assert len(decoded) == 12
    red = decoded[5][120, 50]  # RGB out of ffmpeg
    assert red[0] > 200 and red[1] < 60 and red[2] < 60
    head = path.read_bytes()[:4096]
    assert b"moov" in head  # faststart: the index comes first, so a browser can stream it
