"""The root of every error clothbt raises on purpose: `except ClothbtError` catches them
all, and none of Python's own (a bug stays a bug).

Each layer has its own root below it: `clothbt.bt.BehaviorTreeError`,
`clothbt.config.ConfigError`, `clothbt.control.ControlError`,
`clothbt.adapters.AdapterError` (with the hardware and simulation errors),
`clothbt.perception.PerceptionError`, `clothbt.scenegen.SceneGenerationError`,
`clothbt.task.TaskError`, `clothbt.runner.RunSetupError` and `clothbt.testing.ContractViolation`.

This module imports nothing, so that every layer may import it: it is the one part of the
project the behavior-tree engine imports (pyproject.toml's import contracts allow it).
"""

from __future__ import annotations


class ClothbtError(Exception):
    """Root of every clothbt error."""
