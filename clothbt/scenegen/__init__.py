"""Random scenes for testing generality: `generate_scene(seed, difficulty)`.

Draws a table (size, height 0.25-0.45 m, place within 1 m of the origin, any yaw), a cloth
(size, grid of about 240-320 vertices, mass, friction, place on the table), its initial
displacements (ends slid or swung, corners folded over) and 4-8 ArUco features, aims the
camera at the whole table and starts each shipped robot 0.10 m from a long side. The
distributions per difficulty are in `clothbt.scenegen._ranges`; what a draw must pass is
in `clothbt.scenegen._generate`.

- "normal": 1.0-1.5 x 0.35-0.6 m cloths on 0.7-0.9 m deep tables, one or both ends slid
  or swung, features near the corners and along the long edges.
- "hard": tablecloths (1.8-2.5 x 0.55-0.8 m) on 0.9-1.2 m deep tables, one or two corners
  folded over (their markers face down), maybe one end slid or swung, and two features on
  the cloth's middle band beyond the reach of both shipped robots from both long sides.
"""

from __future__ import annotations

from ._generate import SceneGenerationError, generate_scene
from ._ranges import DIFFICULTIES, HARD, NORMAL, SceneRanges
from ._reach import SHIPPED_ROBOTS, long_side_standing_pose
from ._yaml import scene_yaml

__all__ = [
    "DIFFICULTIES",
    "HARD",
    "NORMAL",
    "SHIPPED_ROBOTS",
    "SceneGenerationError",
    "SceneRanges",
    "generate_scene",
    "long_side_standing_pose",
    "scene_yaml",
]
