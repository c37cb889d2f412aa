"""The one exception root of `clothbt.perception`."""

from __future__ import annotations

from ..errors import ClothbtError


class PerceptionError(ClothbtError):
    """Root of every error raised by `clothbt.perception` (bad camera model, unknown ArUco
    dictionary, a marker texture that does not fit, an unreadable camera file)."""
