"""Record rendered overhead frames for the hardware cloth sensor's replay test.

    python tests/hardware/record_cloth_frames.py

For each scene below: builds the world (the scene's displacements applied), renders full
frames with the simulated camera (markers, the folded part's plain back side, the robot
and the floor in view) at `SCALE` of the scene's resolution, and writes into
tests/hardware/cloth_replay/<name>/: frames/NNN.png, scene.yaml, camera.yaml (a hardware
camera file: the renderer's intrinsics and pose, the folder as its source) and truth.json
(per frame: the cloth's footprint outline from the mesh, m, world, and its area).
Between frames the world is stepped `STEP_S` seconds (the cloth settles a little more).
"""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import yaml
from scipy.spatial.transform import Rotation

from clothbt.adapters.sim import SimWorld, cloth_footprint
from clothbt.adapters.sim.camera import SimCameraFeatureSensor, TinyRendererCamera
from clothbt.adapters.sim.camera_back_side import ClothBackSide
from clothbt.adapters.sim.camera_cloth import scene_camera
from clothbt.config import load_robot, load_scene
from clothbt.scenegen import generate_scene, scene_yaml

ROOT = Path(__file__).resolve().parents[2]
OUT = Path(__file__).resolve().parent / "cloth_replay"
SCALE = {"folded_corner": 1.0, "tablecloth": 0.5, "generated_hard_5": 0.5}  # <= 640 px wide
FRAMES = 2
STEP_S = 1.0


def scenes() -> dict[str, Path]:
    generated = OUT / "generated_hard_5.yaml"
    generated.write_text(scene_yaml(generate_scene(5, "hard")), encoding="utf-8")
    return {
        "folded_corner": ROOT / "scenes" / "folded_corner.yaml",
        "tablecloth": ROOT / "scenes" / "tablecloth.yaml",
        "generated_hard_5": generated,
    }


def record(name: str, scene_file: Path) -> None:
    scene = load_scene(scene_file)
    folder = OUT / name
    (folder / "frames").mkdir(parents=True, exist_ok=True)
    (folder / "scene.yaml").write_text(scene_file.read_text(encoding="utf-8"), encoding="utf-8")
    with SimWorld(load_robot(ROOT / "robots" / "a1_gluon.yaml"), scene) as world:
        SimCameraFeatureSensor.from_world(world)  # prints the markers on the cloth
        renderer = TinyRendererCamera(
            world.client, scene_camera(scene, SCALE[name]),
            back_side=ClothBackSide(world.cloth_grid), cloth_positions=world.cloth_vertices,
        )  # fmt: skip
        truth = []
        for index in range(FRAMES):
            world.step(max(1, round(STEP_S / world.dt)) if index else 1)
            cv2.imwrite(str(folder / "frames" / f"{index:03d}.png"), renderer.render(),
                        [cv2.IMWRITE_PNG_COMPRESSION, 9])  # fmt: skip
            outline, area = cloth_footprint(world.cloth_vertices(), world.cloth_grid, scene.table)
            truth.append({"outline_xy": np.round(outline, 5).tolist(), "area_m2": round(area, 6)})
        camera = renderer.image_camera
        k = camera.camera_matrix
        quaternion = Rotation.from_matrix(camera.rotation_world_from_camera).as_quat()
        camera_file = {
            "source": "frames",
            "resolution": [camera.width, camera.height],
            "intrinsics": {"fx": float(k[0, 0]), "fy": float(k[1, 1]),
                           "cx": float(k[0, 2]), "cy": float(k[1, 2])},
            "pose": {"position": [float(v) for v in camera.position_in_world],
                     "quaternion_xyzw": [float(v) for v in quaternion]},
            "table_height": float(scene.table.height),
            "plane_offset": float(scene.cloth.physics.collision_margin),
            "rate_hz": 1.0 / STEP_S,
        }  # fmt: skip
        header = f"# {name}: the simulated camera as a hardware camera file (recorded)\n"
        (folder / "camera.yaml").write_text(header + yaml.safe_dump(camera_file), "utf-8")
        (folder / "truth.json").write_text(json.dumps(truth), encoding="utf-8")
        renderer.close()


def main() -> None:
    for name, scene_file in scenes().items():
        record(name, scene_file)
        print(f"recorded {name}")


if __name__ == "__main__":
    main()
