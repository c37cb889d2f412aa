"""ClothSegmenter on drawn images: a cloth (with markers) on a table seen by a tilted,
distorted camera; the outline is located on the table plane within a few millimetres."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from clothbt.perception import (
    ClothSegmenter,
    PerceptionError,
    PinholeCamera,
    missing_from,
    outline_errors,
    polygon_area,
)

PLANE = 0.285  # m, the cloth's top
TABLE = np.array([[-0.8, -0.45], [0.8, -0.45], [0.8, 0.45], [-0.8, 0.45]])
TABLE_BGR = (64, 102, 140)  # brown
CLOTH_BGR = (225, 205, 190)  # light blue-grey
FLOOR_BGR = (200, 160, 150)


def camera(distorted: bool = True) -> PinholeCamera:
    base = PinholeCamera.from_fov(640, 480, 60.0, (0.1, -0.15, 1.6), (0.0, 0.0, 0.28))
    if not distorted:
        return base
    return PinholeCamera(base.width, base.height, base.camera_matrix,
                         base.rotation_world_from_camera, base.position_in_world,
                         np.array([-0.05, 0.01, 0.0, 0.0]))  # fmt: skip


def draw(cam: PinholeCamera, cloth_xy: np.ndarray, markers=(), supersample: int = 4):
    """An image of the floor, the table top and the cloth polygon (with black-and-white
    squares for markers), drawn at `supersample` times the size and averaged down."""
    scale = supersample

    def pixels(points_xy):
        points = np.column_stack([points_xy, np.full(len(points_xy), PLANE)])
        px, _ = cam.project(points)
        return np.round((px + 0.5) * scale * 16 - 0.5 * 16).astype(np.int32)  # 4 sub-bits

    big = np.zeros((cam.height * scale, cam.width * scale, 3), np.uint8)
    big[:] = FLOOR_BGR
    cv2.fillPoly(big, [pixels(_dense(TABLE))], TABLE_BGR, shift=4)
    if len(cloth_xy):
        cv2.fillPoly(big, [pixels(_dense(np.asarray(cloth_xy)))], CLOTH_BGR, shift=4)
    for centre in markers:
        square = np.asarray(centre) + 0.03 * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]])
        cv2.fillPoly(big, [pixels(_dense(square * 1.3 - np.asarray(centre) * 0.3))],
                     (255, 255, 255), shift=4)  # fmt: skip
        cv2.fillPoly(big, [pixels(_dense(square))], (0, 0, 0), shift=4)
    return cv2.resize(big, (cam.width, cam.height), interpolation=cv2.INTER_AREA)


def _dense(polygon: np.ndarray, step: float = 0.01) -> np.ndarray:
    """Points along a polygon's edges (distortion bends straight edges in the image)."""
    out = []
    for a, b in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        out.append(a + (b - a) * (np.arange(n)[:, None] / n))
    return np.concatenate(out)


def rectangle(centre, size, yaw=0.0) -> np.ndarray:
    hx, hy = size[0] / 2, size[1] / 2
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = np.cos(yaw), np.sin(yaw)
    return local @ np.array([[c, -s], [s, c]]).T + np.asarray(centre)


@pytest.mark.parametrize("distorted", [False, True])
def test_a_turned_cloth_with_markers_is_outlined_within_five_millimetres(distorted):
    cam = camera(distorted)
    cloth = rectangle((0.05, 0.02), (1.1, 0.5), yaw=0.2)
    markers = [(0.4, 0.12), (-0.4, -0.12), (0.0, 0.0)]  # inside the cloth, as printed
    region = ClothSegmenter(cam, TABLE, PLANE).segment(draw(cam, cloth, markers))
    to_truth, to_perceived = outline_errors(region.outline_xy, cloth)
    assert max(to_truth.max(), to_perceived.max()) < 0.005
    assert polygon_area(region.outline_xy) > 0  # counter-clockwise
    assert region.area_m2 == pytest.approx(1.1 * 0.5, rel=0.02)  # the markers' holes filled
    assert region.outline_px.shape == region.outline_xy.shape


def test_a_folded_corner_shows_as_the_missing_part_of_the_spread_cloth():
    cam = camera()
    spread = rectangle((0.0, 0.0), (1.2, 0.6))
    # the (+x, -y) corner folded over along the line 0.25 m from it on both edges
    folded = np.array([[-0.6, -0.3], [0.35, -0.3], [0.6, -0.05], [0.6, 0.3], [-0.6, 0.3]])
    region = ClothSegmenter(cam, TABLE, PLANE).segment(draw(cam, folded))
    assert region.area_m2 == pytest.approx(0.72 - 0.5 * 0.25 * 0.25, rel=0.02)

    def contains(points):
        inside = cv2.pointPolygonTest
        contour = region.outline_xy.astype(np.float32)
        return np.array([inside(contour, tuple(map(float, p)), False) >= 0 for p in points])

    missing = missing_from(spread, contains, spacing_m=0.02)
    assert len(missing) > 0
    # every missing point lies in the folded triangle: beyond the fold line, in the corner
    assert np.all(missing[:, 0] - missing[:, 1] > 0.35 + 0.3 - 0.03)


def test_the_largest_region_is_the_cloth_and_no_cloth_is_nothing():
    cam = camera()
    cloth = rectangle((-0.2, 0.0), (0.8, 0.4))
    scrap = rectangle((0.6, 0.3), (0.1, 0.08))
    image = draw(cam, cloth)
    scrap_px = cam.project(np.column_stack([scrap, np.full(4, PLANE)]))[0]
    cv2.fillPoly(image, [np.round(scrap_px).astype(np.int32)], CLOTH_BGR)
    region = ClothSegmenter(cam, TABLE, PLANE).segment(image)
    assert region.area_m2 == pytest.approx(0.32, rel=0.03)
    empty = ClothSegmenter(cam, TABLE, PLANE).segment(draw(cam, np.zeros((0, 2))))
    assert empty.area_m2 == 0.0 and empty.outline_xy.shape == (0, 2)


def test_a_given_table_colour_and_a_grey_image_work_too():
    cam = camera()
    cloth = rectangle((0.0, 0.0), (1.0, 0.5))
    image = draw(cam, cloth)
    known = ClothSegmenter(cam, TABLE, PLANE, table_colour_bgr=TABLE_BGR).segment(image)
    assert known.area_m2 == pytest.approx(0.5, rel=0.02)
    grey = ClothSegmenter(cam, TABLE, PLANE).segment(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY))
    assert grey.area_m2 == pytest.approx(0.5, rel=0.02)  # lightness alone separates them


def test_bad_images_and_tables_are_refused_with_the_reason():
    cam = camera()
    segmenter = ClothSegmenter(cam, TABLE, PLANE)
    with pytest.raises(PerceptionError, match=r"320x240.*640x480"):
        segmenter.segment(np.zeros((240, 320, 3), np.uint8))
    with pytest.raises(PerceptionError, match="outside the camera's image"):
        ClothSegmenter(cam, TABLE + 20.0, PLANE)
    with pytest.raises(PerceptionError, match="at least 3 corners"):
        ClothSegmenter(cam, TABLE[:2], PLANE)
