"""Simulated overhead camera: ms per frame for rendering and ArUco detection, and the
accuracy of the camera features against the mesh ground truth; then the cloth sensor:
ms per frame to render the table and to segment the cloth, and the outline's distance to
the mesh's footprint.

    python benchmarks/bench_perception.py [--frames 10] [--scenes condition1]
        [--cloth-scenes folded_corner tablecloth hard:1 normal:3] [--part features|cloth|all]

For each scene (the A1 + arm robot standing at the table, the cloth flat or after the
scene's scripted displacement) and each resolution, two ways of rendering: `full` (the
whole image, TinyRenderer) and `windows` (the default: only a window around each marker,
links that cannot be seen skipped). Error: distance (mm) between the estimated feature
and the mesh point its marker centre is drawn at, in xy (depth is ignored: the estimates
lie on the table-top plane). The physics row is one world step
(ms) for comparison: a 30 Hz camera at dt = 1/240 s costs one frame per 8 steps.

Cloth sensor (`SimCameraClothSensor`, images at most 640 px wide): `render` is the
table's window, `segment` is `ClothSegmenter.segment` on it (OpenCV: Lab difference to
the table, morphology, contour, back-projection), `replay` the same on the recorded
640 x 480 frames of tests/hardware/cloth_replay read back as the hardware sensor reads
them. Accuracy: distances (mm) from points along the perceived outline to the footprint's
boundary and back (mean / max of both); `hard:N` / `normal:N` are generated scenes.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from clothbt.adapters.sim import SimWorld, cloth_footprint
from clothbt.adapters.sim.camera import SimCameraFeatureSensor
from clothbt.adapters.sim.camera_cloth import SimCameraClothSensor
from clothbt.adapters.sim.camera_truth import interpolate, surface_points
from clothbt.config import SceneConfig, load_robot, load_scene
from clothbt.perception import outline_errors

ROOT = Path(__file__).resolve().parents[1]
RESOLUTIONS = ((320, 240), (640, 480))


def with_resolution(scene: SceneConfig, size: tuple[int, int]) -> SceneConfig:
    return scene.model_copy(update={"camera": scene.camera.model_copy(update={"resolution": size})})


def median_ms(function, repeat: int) -> tuple[float, object]:
    samples, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        samples.append((time.perf_counter() - start) * 1e3)
    return statistics.median(samples), result


def bench_world(name: str, world: SimWorld, frames: int) -> list[str]:
    rows = []
    base_sensor = SimCameraFeatureSensor.from_world(world)
    world.step(1)
    texture = base_sensor.texture
    grid = world.cloth_grid
    uvs = [texture.marker_centres_uv[f.marker] for f in world.scene_config.features]
    indices, weights = surface_points(grid.uv, grid.triangles, uvs)
    truth = interpolate(world.cloth_vertices(), indices, weights)
    step_ms, _ = median_ms(lambda: world.step(1), 20)
    truth = interpolate(world.cloth_vertices(), indices, weights)
    rows.append(f"{name:<22} {'physics step':<16} {step_ms:8.2f}")
    cloth = base_sensor.cloth
    for size in RESOLUTIONS:
        scene = with_resolution(world.scene_config, size)
        for mode in ("full", "windows"):
            sensor = SimCameraFeatureSensor.from_scene(
                scene, world.client, cloth, world.clock, texture, full_frame=mode == "full"
            )
            render, image = median_ms(sensor.capture, frames)
            detect, estimate = median_ms(
                lambda s=sensor, i=image: s.estimator.estimate(i, 0.0), frames
            )
            seen = estimate.visible
            errors = np.linalg.norm(estimate.xyz[seen, :2] - truth[seen, :2], axis=1) * 1e3
            mean = f"{errors.mean():6.2f}" if seen.any() else "     -"
            worst = f"{errors.max():6.2f}" if seen.any() else "     -"
            rows.append(
                f"{name:<22} {f'{size[0]}x{size[1]} {mode}':<16} {render:8.2f} {detect:8.2f} "
                f"{render + detect:8.2f} {int(seen.sum())}/{len(seen)}   {mean} {worst}"
            )
    return rows


def cloth_scene(name: str, folder: Path) -> SceneConfig:
    """A shipped scene by name, or `hard:N` / `normal:N` generated with seed N."""
    if ":" not in name:
        return load_scene(ROOT / f"scenes/{name}.yaml")
    import yaml

    from clothbt.scenegen import generate_scene

    difficulty, seed = name.split(":")
    path = folder / f"{difficulty}_{seed}.yaml"
    path.write_text(yaml.safe_dump(generate_scene(int(seed), difficulty)), encoding="utf-8")
    return load_scene(path)


def bench_cloth(names: list[str], frames: int, robot) -> None:
    import tempfile

    print(
        f"\n{'cloth scene':<22} {'image':<10} {'render':>8} {'segment':>8} {'mean':>6} "
        f"{'max':>6} {'area':>7}"
    )
    print(f"{'':<22} {'px':<10} {'ms':>8} {'ms':>8} {'mm':>6} {'mm':>6} {'/true':>7}")
    with tempfile.TemporaryDirectory() as folder:
        for name in names:
            scene = cloth_scene(name, Path(folder))
            with SimWorld(robot, scene) as world:
                SimCameraFeatureSensor.from_world(world)  # the markers printed on the cloth
                sensor = SimCameraClothSensor.from_world(world)
                world.step(1)
                render, image = median_ms(sensor.capture, frames)
                segmenter = sensor.segmenter
                segment, region = median_ms(lambda i=image, s=segmenter: s.segment(i), frames)
                truth, area = cloth_footprint(world.cloth_vertices(), world.cloth_grid, scene.table)
                to_truth, to_perceived = outline_errors(region.outline_xy, truth)
                mean = 0.5 * (to_truth.mean() + to_perceived.mean()) * 1e3
                worst = max(to_truth.max(), to_perceived.max()) * 1e3
                camera = sensor.renderer.camera
                print(
                    f"{name:<22} {f'{camera.width}x{camera.height}':<10} {render:8.1f} "
                    f"{segment:8.2f} {mean:6.1f} {worst:6.1f} {region.area_m2 / area:7.3f}",
                    flush=True,
                )
                sensor.close()
    bench_replay(frames)


def bench_replay(frames: int) -> None:
    """The hardware sensor's cost on the recorded frames (as read from the camera file)."""
    import json

    from clothbt.adapters.hardware import OpenCVCameraClothSensor, OpenCVCameraFeatureSensor

    replays = ROOT / "tests" / "hardware" / "cloth_replay"
    for folder in sorted(p for p in replays.iterdir() if (p / "camera.yaml").is_file()):
        scene = load_scene(folder / "scene.yaml")
        camera = OpenCVCameraFeatureSensor.from_files(folder / "camera.yaml", scene)
        sensor = OpenCVCameraClothSensor(camera, scene)
        sensor.cloth()
        image = camera.last_image
        segment, region = median_ms(lambda i=image, s=sensor.segmenter: s.segment(i), frames)
        truth = json.loads((folder / "truth.json").read_text())[0]
        to_truth, to_perceived = outline_errors(region.outline_xy, truth["outline_xy"])
        mean = 0.5 * (to_truth.mean() + to_perceived.mean()) * 1e3
        worst = max(to_truth.max(), to_perceived.max()) * 1e3
        print(
            f"{'replay ' + folder.name:<22} {f'{image.shape[1]}x{image.shape[0]}':<10} "
            f"{'-':>8} {segment:8.2f} {mean:6.1f} {worst:6.1f} "
            f"{region.area_m2 / truth['area_m2']:7.3f}"
        )
        camera.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=10, help="frames timed per row")
    parser.add_argument("--scenes", nargs="+", default=["condition1", "condition2"])
    parser.add_argument("--cloth-scenes", nargs="+",
                        default=["folded_corner", "tablecloth", "hard:1", "normal:3"])  # fmt: skip
    parser.add_argument("--part", choices=["features", "cloth", "all"], default="all")
    args = parser.parse_args()
    robot = load_robot(ROOT / "robots/a1_gluon.yaml")
    if args.part in ("cloth", "all"):
        bench_cloth(args.cloth_scenes, args.frames, robot)
    if args.part == "cloth":
        return
    print(
        f"{'scene':<22} {'camera':<16} {'render':>8} {'detect':>8} {'total':>8} seen "
        f"{'mean':>6} {'max':>6}"
    )
    print(f"{'':<22} {'':<16} {'ms':>8} {'ms':>8} {'ms':>8}      {'mm':>6} {'mm':>6}")
    for scene_name in args.scenes:
        scene = load_scene(ROOT / f"scenes/{scene_name}.yaml")
        for initial in (False, True):
            label = f"{scene_name} {'deformed' if initial else 'flat'}"
            if not initial and scene_name != args.scenes[0]:
                continue  # the flat cloths are alike
            try:
                world = SimWorld(robot, scene, apply_initial=initial)
            except Exception as error:  # a scene that cannot be prepared: say so, go on
                print(f"{label:<22} could not be prepared: {type(error).__name__}: {error}")
                continue
            with world:
                for row in bench_world(label, world, args.frames):
                    print(row, flush=True)


if __name__ == "__main__":
    main()
