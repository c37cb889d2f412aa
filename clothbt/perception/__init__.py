"""What the overhead camera sees, located on the table-top plane (OpenCV): ArUco feature
points, and the cloth's region and outline (`ClothSegmenter`).

Pure OpenCV + numpy: no simulator, no robot. The adapters feed it images.
"""

from __future__ import annotations

from ._aruco import DEFAULT_DICTIONARY, ArucoMarkerDetector, MarkerDetection, aruco_dictionary
from ._cloth_segmenter import ClothRegion, ClothSegmenter, polygon_area
from ._errors import PerceptionError
from ._estimator import FeatureEstimate, MarkerFeatureEstimator
from ._outline_distance import (
    distances_to_boundary,
    missing_from,
    outline_errors,
    resample_boundary,
)
from ._pinhole import PinholeCamera
from ._pose import look_at_rotation
from ._texture import MarkerTexture, largest_marker_size, make_marker_texture

__all__ = [
    "DEFAULT_DICTIONARY",
    "ArucoMarkerDetector",
    "ClothRegion",
    "ClothSegmenter",
    "FeatureEstimate",
    "MarkerDetection",
    "MarkerFeatureEstimator",
    "MarkerTexture",
    "PerceptionError",
    "PinholeCamera",
    "aruco_dictionary",
    "distances_to_boundary",
    "largest_marker_size",
    "look_at_rotation",
    "make_marker_texture",
    "missing_from",
    "outline_errors",
    "polygon_area",
    "resample_boundary",
]
