"""Where a flap lies folded over the cloth, the fingers hold the top (turned-over) layer."""

from __future__ import annotations

import numpy as np

from clothbt.adapters.sim import ClothGrid
from clothbt.adapters.sim._grasp import (
    pinched_triangle_vertices,
    top_layer,
    turned_over_vertices,
    vertices_in_box,
)

GRID = ClothGrid(8, 3, 0.7, 0.2)  # 0.1 m cells along x


def folded_positions() -> np.ndarray:
    """The grid (columns at x = 0, 0.1, .. 0.7 m) with its last two columns folded back
    over the cloth (mirrored in the line x = 0.52: column 6 lies at 0.44 m, column 7 at
    0.34 m), every layer at the same height."""
    xyz = GRID.rest_positions_in_cloth.copy() + np.array([0.35, 0.1, 0.0])
    fold = xyz[:, 0] > 0.52
    xyz[fold, 0] = 1.04 - xyz[fold, 0]
    return xyz


def test_turned_over_vertices_are_those_of_the_flap():
    xyz = folded_positions()
    turned = turned_over_vertices(xyz, GRID.triangles)
    columns = np.arange(GRID.vertex_count) % GRID.nx
    assert turned[columns >= 6].all()
    assert not turned[columns <= 4].any()
    flat = GRID.rest_positions_in_cloth
    assert not turned_over_vertices(flat, GRID.triangles).any()


def test_a_box_on_both_layers_holds_the_top_one_only():
    xyz = folded_positions()
    centre = np.array([0.32, 0.1, 0.0])  # column 3 and the folded column 7 lie here
    inside = vertices_in_box(xyz, centre, np.eye(3), (0.08, 0.25, 0.03))
    assert {v % GRID.nx for v in inside} == {3, 7}
    held = top_layer(inside, xyz, GRID.triangles)
    assert held and {v % GRID.nx for v in held} == {7}
    away = vertices_in_box(xyz, np.array([0.1, 0.1, 0.0]), np.eye(3), (0.03, 0.25, 0.03))
    assert {v % GRID.nx for v in away} == {1}
    assert top_layer(away, xyz, GRID.triangles) == away  # one layer: all of it


def test_a_pinch_between_vertices_takes_the_turned_over_triangle():
    xyz = folded_positions()
    tool = np.array([0.39, 0.08, 0.0])  # between columns 3 and 4, and 7 and 6 above them
    held = pinched_triangle_vertices(xyz, GRID.triangles, tool, 0.015)
    assert {v % GRID.nx for v in held} == {6, 7}
    flat = GRID.rest_positions_in_cloth + np.array([0.35, 0.1, 0.0])
    held = pinched_triangle_vertices(flat, GRID.triangles, tool, 0.015)
    assert {v % GRID.nx for v in held} == {3, 4}
