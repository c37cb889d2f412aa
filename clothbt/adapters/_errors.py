"""The one exception root of `clothbt.adapters`."""

from __future__ import annotations

from ..errors import ClothbtError


class AdapterError(ClothbtError):
    """A robot or sensor adapter failed (device lost, simulation diverged...)."""
