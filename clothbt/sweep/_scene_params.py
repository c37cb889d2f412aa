"""The drawn parameters of a scene that the sweep plots success against."""

from __future__ import annotations

from typing import Any


def displacement_kind(scene: Any) -> str:
    """slide / swing / fold for each initial displacement ('+' joined), 'none' if spread.

    A scene from the generator names the kind (`kind`); for a hand-written scene it is
    read off the motion: a turn of the held part is a swing, anything else a slide.
    """
    kinds: list[str] = []
    for move in scene.cloth.initial:
        kind = getattr(move, "kind", None) or ("swing" if abs(move.turn) > 1e-9 else "slide")
        if kind not in kinds:
            kinds.append(str(kind))
    return "+".join(kinds) if kinds else "none"


def drawn_parameters(scene: Any) -> dict[str, Any]:
    """m and m^2; table depth is the shorter side of the table top (the robot stands at a
    long side and reaches across)."""
    cloth_x, cloth_y = scene.cloth.size
    table_x, table_y = scene.table.size
    return {
        "cloth_size_m": [round(float(cloth_x), 4), round(float(cloth_y), 4)],
        "cloth_area_m2": round(float(cloth_x * cloth_y), 4),
        "table_size_m": [round(float(table_x), 4), round(float(table_y), 4)],
        "table_depth_m": round(float(min(table_x, table_y)), 4),
        "displacement": displacement_kind(scene),
    }
