"""Sequence: tick children in order; remember the RUNNING child; restart after FAILURE."""

from __future__ import annotations

from .._status import FAILURE, SUCCESS
from ._ordered import AsyncOrderedControl, OrderedControl


class Sequence(OrderedControl):
    """SUCCESS when every child succeeded; FAILURE (and reset) at the first failing child.

    Skipped children are passed over; when all are skipped the Sequence is SKIPPED.
    """

    _decisive = FAILURE
    _exhausted = SUCCESS


class AsyncSequence(AsyncOrderedControl, Sequence):
    """Like Sequence, but returns RUNNING (with a wake-up) after each synchronous success."""
