"""Importing ahead of time what a simulated run loads on first use (about 0.6 s on one
core: PyBullet, pinocchio, OSQP with scipy, OpenCV, matplotlib for the plots). A sweep's
worker processes do it once when the sweep starts, so that no run's time pays for it."""

from __future__ import annotations

import importlib

from ._plots import pyplot

_LAZY_MODULES = (
    "clothbt.bt._builtins",
    "clothbt.nodes",
    "clothbt.adapters.sim",
    "clothbt.adapters.sim.camera",
    "clothbt.adapters.sim.camera_cloth",
    "clothbt.runner._sim_session",
)


def preload() -> None:
    """Import the modules a simulated run loads lazily (a no-op once they are loaded)."""
    for name in _LAZY_MODULES:
        importlib.import_module(name)
    pyplot()
