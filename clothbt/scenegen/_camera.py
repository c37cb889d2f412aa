"""The overhead camera: above the table, aimed at it, seeing the whole table top."""

from __future__ import annotations

import math

import numpy as np

from clothbt.perception import PinholeCamera

from ._frames import Rectangle

RESOLUTIONS = ((640, 480), (800, 600), (960, 720), (1280, 960))
FOV_DEG = 60.0
IMAGE_MARGIN = 0.04  # of the image size, kept free around the table top's image
MARKER_PIXELS = 22.0  # a 6 cm marker spans this many pixels (at 16-19 px some are missed)
MARKER_SIZE = 0.06  # m, the largest marker the texture draws


def place_camera(rng: np.random.Generator, table: Rectangle, table_height: float) -> dict:
    """The scene's camera block: 0-10 cm off the table's centre, the image's long side
    along the table's, just high enough that the table top fills the image but its
    margin (checked by projecting its corners); the smallest of `RESOLUTIONS` at which a
    marker on the table spans `MARKER_PIXELS`."""
    offset = table.vector_to_world(rng.uniform(-0.1, 0.1, 2))
    look_at = np.array([*table.centre, table_height])
    up = np.array([*table.vector_to_world(np.array([0.0, 1.0])), 0.0])
    corners = np.column_stack([table.corners(), np.full(4, table_height)])
    tan_half = math.tan(math.radians(FOV_DEG) / 2.0)
    aspect = RESOLUTIONS[0][0] / RESOLUTIONS[0][1]
    height = 0.6 * max(table.size[0] / aspect, table.size[1]) / tan_half
    while True:  # ends: the table's image shrinks as the camera rises
        position = np.array([*(table.centre + offset), table_height + height])
        camera = PinholeCamera.from_fov(
            *RESOLUTIONS[0], FOV_DEG, position.tolist(), look_at.tolist(), up.tolist()
        )
        if sees_all(camera, corners):
            break
        height += 0.02
    resolution = RESOLUTIONS[-1]
    for width, rows in RESOLUTIONS:
        focal = 0.5 * rows / tan_half  # px
        if focal * MARKER_SIZE / height >= MARKER_PIXELS:
            resolution = (width, rows)
            break
    return {
        "position": [round(float(v), 4) for v in position],
        "look_at": [round(float(v), 4) for v in look_at],
        "up": [round(float(v), 4) for v in up],
        "fov_deg": FOV_DEG,
        "resolution": list(resolution),
        "rate_hz": 30.0,
    }


def sees_all(camera: PinholeCamera, points_xyz: np.ndarray, margin: float = IMAGE_MARGIN) -> bool:
    """True when every point projects in front of the camera, `margin` inside the image."""
    pixels, in_front = camera.project(np.asarray(points_xyz, float))
    low = np.array([camera.width, camera.height]) * margin
    high = np.array([camera.width, camera.height]) * (1.0 - margin)
    return bool(in_front.all() and np.all((pixels >= low) & (pixels <= high)))
