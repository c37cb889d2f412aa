"""`generate_scene(seed, difficulty)`: a random scene dict that `clothbt.config` validates.

A draw is kept only if it passes the checks below (else the same generator draws again,
so a seed always gives the same scene): the spread cloth keeps `EDGE_MARGIN` from the
table's edges and, as the displacements are predicted to leave it, stays on the table;
features are `FEATURE_SPACING` apart and a fold's flap holds its corner's marker and no
other; the camera sees the whole table top; each robot starts `START_CLEARANCE` from a
long side, facing the table. Hard scenes also keep `interior_features` features beyond
the reach of every shipped robot from both long sides, by `REACH_MARGIN`.
"""

from __future__ import annotations

import math

import numpy as np

from clothbt.config import SceneConfig
from clothbt.errors import ClothbtError
from clothbt.perception import largest_marker_size

from ._camera import place_camera
from ._displacements import Displacement, fold, fold_cells_covering, slide, swing
from ._features import MARKER_HALF_EXTENT, PlacedFeature, marker_square, place_features, uv_of
from ._frames import Rectangle
from ._ranges import (
    CLOTH_DENSITY,
    CLOTH_FRICTION,
    CLOTH_YAW_ON_TABLE,
    DIFFICULTIES,
    DRAG_SHARE,
    EDGE_MARGIN,
    FOLD_BENDING_STIFFNESS,
    REACH_MARGIN,
    SAFE_DISTANCE,
    START_CLEARANCE,
    TABLE_FRICTION,
    TABLE_PLACE,
    VERTEX_BUDGET,
    SceneRanges,
)
from ._reach import SHIPPED_ROBOTS, depth_reached, robot_geometry

_DIFFICULTY_CODE = {"normal": 0, "hard": 1}
HEIGHT_STEP = 0.025  # m
MAX_DRAWS = 500
ON_TABLE_MARGIN = 0.05  # m the predicted cloth keeps from the edges (the cloth drags along)
_STATS: dict[str, int] = {}


class SceneGenerationError(ClothbtError, RuntimeError):
    """No draw passed the checks (a bug in the ranges, not in the caller's input)."""


def generate_scene(seed: int, difficulty: str = "normal") -> dict:
    """A random scene of `difficulty` ("normal" or "hard"): the same dict for the same
    (seed, difficulty). See `clothbt.scenegen` for what is drawn and guaranteed."""
    if difficulty not in DIFFICULTIES:
        known = ", ".join(DIFFICULTIES)
        raise ValueError(f"difficulty must be one of {known} (got {difficulty!r})")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0 (got {seed!r})")
    rng = np.random.default_rng([int(seed), _DIFFICULTY_CODE[difficulty]])
    ranges = DIFFICULTIES[difficulty]
    for draw in range(MAX_DRAWS):
        scene = _draw(rng, ranges)
        if scene is not None:
            _STATS["draws"] = draw + 1
            scene["description"] = f"generated: seed {seed}, {difficulty} ({scene['description']})"
            scene["seed"] = int(seed)
            SceneConfig.model_validate(scene)  # a failure here is a generator bug
            return scene
    raise SceneGenerationError(f"no {difficulty} scene passed the checks in {MAX_DRAWS} draws")


def _draw(rng: np.random.Generator, ranges: SceneRanges) -> dict | None:
    cloth_size = np.array([rng.uniform(*ranges.cloth_length), rng.uniform(*ranges.cloth_width)])
    depth = rng.uniform(*ranges.table_depth)
    if cloth_size[1] + 2 * EDGE_MARGIN > depth:
        return None
    table_size = np.array([cloth_size[0] + rng.uniform(*ranges.table_length_spare), depth])
    # heights on a 2.5 cm grid, as furniture comes (and the reach is measured once a height)
    steps = round((ranges.table_height[1] - ranges.table_height[0]) / HEIGHT_STEP)
    height = round(ranges.table_height[0] + HEIGHT_STEP * int(rng.integers(0, steps + 1)), 4)
    table = Rectangle(rng.uniform(-TABLE_PLACE, TABLE_PLACE, 2), float(rng.uniform(-np.pi, np.pi)),
                      table_size)  # fmt: skip
    cloth = _place_cloth(rng, table, cloth_size, centred=ranges.interior_features > 0)
    if cloth is None:
        return None
    count = int(rng.integers(ranges.features[0], ranges.features[1] + 1))
    features = place_features(rng, cloth_size, count, ranges.interior_features)
    if features is None:
        return None
    grid = _grid(rng, cloth_size)
    displacements = _displacements(rng, ranges, cloth, features, grid)
    if displacements is None or not _stays_on_table(cloth, table, displacements, features):
        return None
    if ranges.interior_features and not _interior_beyond_reach(
        cloth, table, height, displacements, features
    ):
        return None
    uvs = {i + 1: uv_of(f, cloth_size) for i, f in enumerate(features)}
    if largest_marker_size(uvs, (float(cloth_size[0]), float(cloth_size[1]))) < 0.045:
        return None
    return _plain(_scene_dict(rng, ranges, table, height, cloth, grid, features, displacements))


def _place_cloth(
    rng: np.random.Generator, table: Rectangle, size: np.ndarray, centred: bool
) -> Rectangle | None:
    """The spread cloth (the targets) on the table, `EDGE_MARGIN` from its edges; hard
    scenes keep it within 3 cm of the table's middle across (the middle band must stay
    beyond reach from both sides)."""
    spare = 0.5 * (table.size - size) - EDGE_MARGIN
    across = min(spare[1], 0.03) if centred else spare[1]
    turn = rng.uniform(-1.0, 1.0) * (0.03 if centred else CLOTH_YAW_ON_TABLE)
    offset = np.array([rng.uniform(-1, 1) * min(spare[0], 0.25), rng.uniform(-1, 1) * across])
    cloth = Rectangle(table.to_world(offset), table.yaw + turn, size)
    if table.inside_by(cloth.corners()).min() < EDGE_MARGIN:
        return None
    return cloth


def _displacements(
    rng: np.random.Generator, ranges: SceneRanges, cloth: Rectangle,
    features: list[PlacedFeature], grid: list[int],
) -> list[Displacement] | None:  # fmt: skip
    """Slides and swings of whole ends first, then folded corners (of ends not moved)."""
    folds = int(rng.integers(ranges.folds[0], ranges.folds[1] + 1))
    corners = [(f, f.corner) for f in features if f.corner is not None]
    # a second fold takes the other corner of the first one's end: the far end stays free
    first = corners[int(rng.integers(0, len(corners)))]
    pair = [c for c in corners if c[1][0] == first[1][0] and c is not first]
    folded = [first, *pair][:folds]
    free_ends = [e for e in (0, 1) if all(corner[0] != e for _, corner in folded)]
    moves = min(len(free_ends), int(rng.integers(ranges.slides_or_swings[0],
                                                 ranges.slides_or_swings[1] + 1)))  # fmt: skip
    result: list[Displacement] = []
    for end in rng.permutation(free_ends)[:moves]:
        # one swing at most: a second one, pinning the first end, crumples the cloth
        swung = any(d.kind == "swing" for d in result)
        make = swing if not swung and rng.random() < 0.5 else slide
        result.append(make(rng, int(end), cloth.size, cloth.yaw, ranges.move_scale))
    others = np.array([f.xy for f in features])
    cell = cloth.size / (np.array(grid) - 1)
    for feature, corner_uv in folded:
        corner = (np.array(corner_uv, float) - 0.5) * cloth.size
        offset = np.abs(feature.xy - corner)
        cells = fold_cells_covering(rng, offset, MARKER_HALF_EXTENT, cell, (grid[0], grid[1]))
        if cells is None:
            return None
        made = fold(corner_uv, (cells * cell[0], cells * cell[1]), cloth.size, cloth.yaw)
        if not made.in_flap(marker_square(feature.xy)).all():
            return None
        # no other marker under the flap, nor where the flap comes to lie
        for other in others:
            if np.array_equal(other, feature.xy):
                continue
            square = marker_square(other)
            if made.in_flap(square).any() or made.in_flap(made.predict(square)).any():
                return None
        result.append(made)
    return result


def _boundary(size: np.ndarray, step: float = 0.05) -> np.ndarray:
    """Cloth-frame points along the spread cloth's edge."""
    hx, hy = 0.5 * size
    nx, ny = max(2, math.ceil(size[0] / step)), max(2, math.ceil(size[1] / step))
    xs, ys = np.linspace(-hx, hx, nx), np.linspace(-hy, hy, ny)
    return np.concatenate([
        np.column_stack([xs, np.full(nx, -hy)]), np.column_stack([xs, np.full(nx, hy)]),
        np.column_stack([np.full(ny, -hx), ys]), np.column_stack([np.full(ny, hx), ys]),
    ])  # fmt: skip


def _predict(points: np.ndarray, displacements: list[Displacement]) -> np.ndarray:
    for displacement in displacements:
        points = displacement.predict(points)
    return points


def _stays_on_table(
    cloth: Rectangle, table: Rectangle, displacements: list[Displacement],
    features: list[PlacedFeature],
) -> bool:  # fmt: skip
    points = np.concatenate([_boundary(cloth.size), [f.xy for f in features]])
    moved = cloth.to_world(_predict(points, displacements))
    return bool(table.inside_by(moved).min() >= ON_TABLE_MARGIN)


def _interior_beyond_reach(
    cloth: Rectangle, table: Rectangle, height: float, displacements: list[Displacement],
    features: list[PlacedFeature],
) -> bool:  # fmt: skip
    """Every interior feature, where the displacements leave it, lies deeper into the
    table from both long sides than any shipped robot reaches, by REACH_MARGIN, even when
    the cloth dragged along by the slides and swings moves it DRAG_SHARE of their held
    parts' travel towards a side."""
    interior = np.array([f.xy for f in features if f.role == "interior"])
    local = table.to_local(cloth.to_world(_predict(interior, displacements)))
    depth_from_sides = 0.5 * table.size[1] - np.abs(local[:, 1])  # to the nearer long side
    dragged = DRAG_SHARE * sum(d.held_travel for d in displacements)
    deepest = max(depth_reached(name, height, SAFE_DISTANCE) for name in SHIPPED_ROBOTS)
    return bool(depth_from_sides.min() - dragged >= deepest + REACH_MARGIN)


def _robot_starts(rng: np.random.Generator, table: Rectangle) -> dict[str, dict]:
    """Each robot facing the table from one long side (the same for all), its front
    START_CLEARANCE from it, at one place along the side."""
    side = float(rng.choice([-1.0, 1.0]))  # the table's local -y or +y side
    along = rng.uniform(-1.0, 1.0)
    starts = {}
    for name in SHIPPED_ROBOTS:
        geometry = robot_geometry(name)
        room = max(0.0, 0.5 * table.size[0] - 0.5 * geometry.footprint[1] - 0.05)
        distance = 0.5 * table.size[1] + START_CLEARANCE + geometry.front()
        position = table.to_world(np.array([along * room, side * distance]))
        facing = table.vector_to_world(np.array([0.0, -side]))
        yaw = math.atan2(facing[1], facing[0])
        starts[name] = {"position": _rounded(position), "yaw": round(yaw, 4)}
    return starts


def _grid(rng: np.random.Generator, size: np.ndarray) -> list[int]:
    """Vertices along x and y for about VERTEX_BUDGET vertices in square cells."""
    budget = rng.uniform(*VERTEX_BUDGET)
    cell = math.sqrt(size[0] * size[1] / budget)
    return [max(4, round(size[0] / cell) + 1), max(4, round(size[1] / cell) + 1)]


def _scene_dict(
    rng: np.random.Generator, ranges: SceneRanges, table: Rectangle, height: float,
    cloth: Rectangle, grid: list[int], features: list[PlacedFeature],
    displacements: list[Displacement],
) -> dict:  # fmt: skip
    size = cloth.size
    physics = {}
    if any(d.kind == "fold" for d in displacements):
        physics["bending_stiffness"] = round(float(rng.uniform(*FOLD_BENDING_STIFFNESS)), 3)
    markers = rng.choice(50, size=len(features), replace=False)
    starts = _robot_starts(rng, table)
    kinds = ", ".join(d.kind for d in displacements) or "spread"
    return {
        "description": f"{size[0]:.2f} x {size[1]:.2f} m cloth, {kinds}",
        "table": {
            "size": _rounded(table.size), "height": height, "position": _rounded(table.centre),
            "yaw": round(table.yaw, 4), "friction": round(float(rng.uniform(*TABLE_FRICTION)), 3),
        },
        "cloth": {
            "size": _rounded(size),
            "resolution": grid,
            "triangulation": "diamond",
            "mass": round(float(rng.uniform(*CLOTH_DENSITY) * size[0] * size[1]), 3),
            "friction": round(float(rng.uniform(*CLOTH_FRICTION)), 3),
            "pose": {"position": _rounded(cloth.centre), "yaw": round(cloth.yaw, 4)},
            "initial": [d.entry for d in displacements],
            "settle_time": 3.0,
            "physics": physics,
        },
        "features": [
            {"id": i + 1, "uv": uv_of(f, size), "marker": int(m)}
            for i, (f, m) in enumerate(zip(features, markers, strict=True))
        ],
        "targets": {},
        "tolerance": 0.03,
        "camera": place_camera(rng, table, height),
        "robot_start": starts[SHIPPED_ROBOTS[0]],
        "robot_start_for": starts,
        "safe_distance": SAFE_DISTANCE,
        "max_time": ranges.max_time,
    }  # fmt: skip


def _rounded(values: np.ndarray, digits: int = 4) -> list[float]:
    return [round(float(v), digits) for v in values]


def _plain(value):
    """The dict with Python numbers only (yaml.safe_dump writes no numpy scalars)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return round(float(value), 4)
    return value
