"""Errors of the task layer."""

from __future__ import annotations

from ..errors import ClothbtError


class TaskError(ClothbtError):
    """A task-level decision could not be made (nothing to do, nothing reachable)."""


class NothingToFix(TaskError):
    """No feature is off its target, visible and reachable: the message says why."""
