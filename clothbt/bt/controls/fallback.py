"""Fallback: tick children in order until one succeeds."""

from __future__ import annotations

from .._status import FAILURE, SUCCESS
from ._ordered import AsyncOrderedControl, OrderedControl


class Fallback(OrderedControl):
    """SUCCESS (and reset) at the first succeeding child; FAILURE when all failed.

    Skipped children are passed over; when all are skipped the Fallback is SKIPPED.
    """

    _decisive = SUCCESS
    _exhausted = FAILURE


class AsyncFallback(AsyncOrderedControl, Fallback):
    """Like Fallback, but returns RUNNING (with a wake-up) after each synchronous failure."""
