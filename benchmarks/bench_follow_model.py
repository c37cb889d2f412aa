"""How the simulated cloth follows a grasped point, against `clothbt.control.spreading.FollowModel`.

On the scene's cloth lying spread (no initial deformation), the hidden helper pinches the
mesh triangle at a grasp point (as the robot's gripper does on a coarse mesh), drags it
`--drag` m along the table at 5 cm/s and holds it; every vertex's displacement along the
drag, divided by the drag, is its follow weight. Weights are binned by the vertex's
distance from the grasp and by where it lies: behind the drag (pulled, cosine < -0.7),
beside it, or ahead (pushed, cosine > 0.7). The table prints the measured mean of each bin
and the model's (defaults, and the least-squares refit of its four lengths with --fit).

    python benchmarks/bench_follow_model.py [--scene scenes/tablecloth.yaml] [--fit]
"""

from __future__ import annotations

import argparse
import itertools
import math
import time
from pathlib import Path

import numpy as np

from clothbt.adapters.sim import SimWorld
from clothbt.adapters.sim._grasp import pinched_triangle_vertices
from clothbt.config import load_robot, load_scene
from clothbt.control.spreading import FollowModel

ROOT = Path(__file__).resolve().parents[1]
GRASPS_UV = ((0.5, 0.5), (0.05, 0.5), (0.25, 0.1))
DIRECTIONS_DEG = (0.0, 90.0, 180.0, 270.0)
DISTANCE_BINS = (0.0, 0.1, 0.2, 0.3, 0.4, 0.6, 0.9, 1.5)
SIDES = (("behind", -1.01, -0.7), ("beside", -0.7, 0.7), ("ahead", 0.7, 1.01))


def measure(scene, drag: float) -> np.ndarray:
    """Rows (distance m, cosine, follow weight) for every vertex of every trial."""
    robot = load_robot(ROOT / "robots" / "a1_gluon.yaml")
    flat = scene.model_copy(
        update={"cloth": scene.cloth.model_copy(update={"initial": [], "settle_time": 0.3})}
    )
    rows = []
    for uv in GRASPS_UV:
        for degrees in DIRECTIONS_DEG:
            with SimWorld(robot, flat, seed=0) as world:
                grid = world.cloth_grid
                start_vertices = world.cloth_vertices()
                grasp = start_vertices[grid.nearest_vertex(uv)].copy()
                tool = grasp + np.array([0.011, 0.013, 0.0])  # between vertices: a pinch
                held = pinched_triangle_vertices(start_vertices, grid.triangles, tool, 0.02)
                helper = world._helper  # the scene's hidden helper gripper
                helper.move_to(tool.tolist())
                helper.hold(held)
                direction = np.array([math.cos(math.radians(degrees)),
                                      math.sin(math.radians(degrees))])  # fmt: skip
                steps = round(drag / 0.05 / world.dt)
                for k in range(1, steps + 1):
                    s = k / steps
                    lift = 0.01 * min(1.0, 5.0 * s)
                    step = np.array([*(direction * drag * s), lift])
                    world.move_helper_and_step((tool + step).tolist())
                moved = world.cloth_vertices()[:, :2] - start_vertices[:, :2]
                offset = start_vertices[:, :2] - tool[:2]
                distance = np.linalg.norm(offset, axis=1)
                cosine = offset @ direction / np.maximum(distance, 1e-9)
                rows.append(np.column_stack([distance, cosine, moved @ direction / drag]))
    return np.vstack(rows)


def fit(rows: np.ndarray) -> FollowModel:
    from scipy.optimize import least_squares

    distance, cosine, weight = rows.T

    def residual(log_lengths: np.ndarray) -> np.ndarray:
        model = FollowModel(*np.exp(log_lengths))
        return model.weight_at(distance, cosine) - weight

    start = FollowModel()
    guess = np.log([start.pull_length, start.side_length, start.push_length, start.range_length])
    return FollowModel(*np.exp(least_squares(residual, guess).x))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=str(ROOT / "scenes" / "tablecloth.yaml"))
    parser.add_argument("--drag", type=float, default=0.25, help="m")
    parser.add_argument("--fit", action="store_true", help="refit the model's lengths")
    args = parser.parse_args()
    scene = load_scene(args.scene)
    started = time.perf_counter()
    rows = measure(scene, args.drag)
    models = {"model": FollowModel()}
    if args.fit:
        models["refit"] = fit(rows)
    distance, cosine, weight = rows.T
    print(f"{scene.cloth.size[0]} x {scene.cloth.size[1]} m cloth, grid "
          f"{scene.cloth.resolution[0]} x {scene.cloth.resolution[1]}, friction "
          f"{scene.cloth.friction}; {len(GRASPS_UV) * len(DIRECTIONS_DEG)} drags of "
          f"{args.drag} m ({time.perf_counter() - started:.0f} s)")  # fmt: skip
    header = "| distance (m) | " + " | ".join(
        f"{name}: measured / {' / '.join(models)}" for name, _, _ in SIDES
    )
    print(header + " |")
    print("|---" * (1 + len(SIDES)) + "|")
    for low, high in itertools.pairwise(DISTANCE_BINS):
        cells = []
        for _, c_low, c_high in SIDES:
            mask = (distance >= low) & (distance < high) & (cosine >= c_low) & (cosine < c_high)
            if not mask.any():
                cells.append("-")
                continue
            values = [f"{weight[mask].mean():.2f}"] + [
                f"{m.weight_at(distance[mask], cosine[mask]).mean():.2f}" for m in models.values()
            ]
            cells.append(" / ".join(values))
        print(f"| {low:.1f}-{high:.1f} | " + " | ".join(cells) + " |")
    for name, model in models.items():
        rms = float(np.sqrt(np.mean((model.weight_at(distance, cosine) - weight) ** 2)))
        lengths = (model.pull_length, model.side_length, model.push_length, model.range_length)
        print(f"{name}: pull, side, push, range lengths " + ", ".join(f"{v:.2f}" for v in lengths)
              + f" m; rms {rms:.3f}")  # fmt: skip


if __name__ == "__main__":
    main()
