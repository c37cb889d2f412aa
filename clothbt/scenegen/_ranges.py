"""What each difficulty draws from: the generator's distributions, in one place.

Units: m, kg, rad. Every range is (low, high), drawn uniformly unless said otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass

Range = tuple[float, float]


@dataclass(frozen=True)
class SceneRanges:
    cloth_length: Range  # along the cloth's x (its long side)
    cloth_width: Range  # along its y
    table_depth: Range  # the table's short side
    table_length_spare: Range  # table length minus cloth length
    table_height: Range  # the shipped robots reach a top 0.25-0.50 m high (A1 arm base 0.45 m)
    features: tuple[int, int]  # how many, both ends included
    interior_features: int  # on the cloth's middle band, beyond reach from both long sides
    slides_or_swings: tuple[int, int]  # how many ends are slid or swung (if not folded)
    folds: tuple[int, int]  # how many corners are folded over (a second: same end)
    move_scale: float  # slides' and swings' moves and turns are this share of normal's
    max_time: float  # s of simulated time a run gets


NORMAL = SceneRanges(
    cloth_length=(1.0, 1.5),
    cloth_width=(0.35, 0.6),
    table_depth=(0.7, 0.9),
    table_length_spare=(0.3, 0.8),
    table_height=(0.25, 0.45),
    features=(4, 8),
    interior_features=0,
    slides_or_swings=(1, 2),
    folds=(0, 0),
    move_scale=1.0,
    max_time=300.0,
)

HARD = SceneRanges(
    cloth_length=(1.8, 2.5),
    cloth_width=(0.55, 0.8),
    table_depth=(0.9, 1.2),
    table_length_spare=(0.2, 0.6),
    table_height=(0.25, 0.45),
    features=(6, 8),
    interior_features=2,
    slides_or_swings=(1, 1),
    folds=(1, 2),
    move_scale=0.6,
    max_time=600.0,
)

DIFFICULTIES = {"normal": NORMAL, "hard": HARD}

# shared by both difficulties
TABLE_PLACE = 1.0  # table centre within +-1 m of the world origin, any yaw
CLOTH_DENSITY = (0.6, 1.2)  # kg/m^2 (the shipped large cloth: 0.89)
CLOTH_FRICTION = (0.7, 1.0)
TABLE_FRICTION = (0.7, 1.0)
CLOTH_YAW_ON_TABLE = 0.08  # rad, +- the spread cloth's yaw against the table's
VERTEX_BUDGET = (240, 320)  # simulated vertices: a step costs about what large_cloth's does
FOLD_BENDING_STIFFNESS = (0.05, 0.15)  # folds hold flat (see clothbt.config, FOLD_MAX_...)
EDGE_MARGIN = 0.03  # m the spread cloth keeps from the table's edges
FEATURE_INSET = (0.05, 0.08)  # m from the cloth's edges to a corner feature's centre
FEATURE_SPACING = 0.15  # m at least between two features
SAFE_DISTANCE = 0.08  # m the base keeps from the table
START_CLEARANCE = 0.10  # m from the long side to the front of the base at the start
REACH_MARGIN = 0.05  # m beyond reach an interior feature lies
DRAG_SHARE = 0.6  # of a slide's held travel the middle of the cloth may follow (measured: 0.4)
