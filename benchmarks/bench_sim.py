"""Simulation speed: the clothbt world (robot posed every step, arm moving, a cloth corner
grasped, health checks) against PyBullet stepping the same cloth alone on the same table.

    /tmp/venv0/bin/python benchmarks/bench_sim.py [--scene scenes/condition1.yaml] [--steps 2400]

Both simulations live side by side and are stepped in alternating chunks of 24 steps, so
a machine busy with other work slows them alike. Prints ms per physics step, simulated
seconds per wall second, the cost against the cloth at rest and against the same cloth
with a corner anchored and moved by PyBullet alone, and "own": the world's time outside
PyBullet's stepSimulation (posing the robot, integrating commands, health checks).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np
import pybullet as p
from scipy.spatial.transform import Rotation

from clothbt.adapters.sim import ClothGrid, GroundTruthFeatureSensor, SimWorld
from clothbt.config import PlanarPose, SceneConfig, load_robot, load_scene

ROOT = Path(__file__).resolve().parents[1]
CHUNK = 24  # physics steps timed at a time (0.1 s at 1/240 s)


def bare_pybullet(scene: SceneConfig) -> tuple[int, int]:
    """A client with the same ground, table and cloth, and nothing else: (client, cloth)."""
    client = p.connect(p.DIRECT)
    p.resetSimulation(p.RESET_USE_DEFORMABLE_WORLD, physicsClientId=client)
    p.setGravity(0, 0, -9.81, physicsClientId=client)
    p.setTimeStep(scene.simulation.timestep, physicsClientId=client)
    plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
    p.createMultiBody(0, plane, physicsClientId=client)
    table = scene.table
    half = [table.size[0] / 2, table.size[1] / 2, table.height / 2]
    box = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    top = p.createMultiBody(
        0, box, basePosition=[*table.position, table.height / 2], physicsClientId=client
    )
    p.changeDynamics(top, -1, lateralFriction=table.friction, physicsClientId=client)
    cloth = scene.cloth
    grid = ClothGrid(*cloth.resolution, *cloth.size, cloth.triangulation)
    body = p.loadSoftBody(
        str(grid.write_obj()),
        basePosition=[*cloth.pose.position, table.height + cloth.physics.collision_margin],
        mass=cloth.mass,
        useMassSpring=1,
        useBendingSprings=1,
        springElasticStiffness=cloth.physics.elastic_stiffness,
        springDampingStiffness=cloth.physics.damping_stiffness,
        springBendingStiffness=cloth.physics.bending_stiffness,
        frictionCoeff=cloth.friction,
        collisionMargin=cloth.physics.collision_margin,
        useFaceContact=1,
        physicsClientId=client,
    )
    p.changeDynamics(
        body, -1, activationState=p.ACTIVATION_STATE_DISABLE_SLEEPING, physicsClientId=client
    )
    return client, body


def anchor_corner(client: int, cloth: int) -> tuple[int, list[float]]:
    """In a bare client: anchor the cloth's first vertex (its (0, 0) corner in our grid
    file) to a massless body, as the gripper does; returns (body, corner position)."""
    _, vertices = p.getMeshData(
        cloth, -1, flags=p.MESH_DATA_SIMULATION_MESH, physicsClientId=client
    )
    corner = list(vertices[0])
    holder = p.createMultiBody(0.0, -1, -1, corner, physicsClientId=client)
    p.createSoftBodyAnchor(cloth, 0, holder, -1, physicsClientId=client)
    return holder, corner


def world_holding_a_corner(scene: SceneConfig) -> SimWorld:
    """A1 + arm standing at the cloth's (0, 0) corner, tool down on it, gripper closed."""
    corner = scene.uv_to_spread_xy((0.0, 0.0))
    start = PlanarPose(position=(corner[0] + 0.05, scene.robot_start.position[1]), yaw=math.pi / 2)
    world = SimWorld(
        load_robot(ROOT / "robots" / "a1_gluon.yaml"),
        scene.model_copy(update={"robot_start": start}),
        apply_initial=False,
    )
    world.base.stand_up()
    world.arm.home()
    world.clock.sleep(2.5)
    _, arm_id = world.robot_body_ids
    target = world.cloth_vertices()[world.cloth_grid.index(0, 0)]
    tool, rotation = world.tcp_pose_in_world()
    quaternion = Rotation.from_matrix(rotation).as_quat().tolist()
    for k in range(1, 46):  # straight down-and-over in 1.5 s, PyBullet IK (set-up only)
        waypoint = tool + (target - tool) * k / 45
        q = p.calculateInverseKinematics(
            arm_id,
            world.tcp_link_index,
            waypoint.tolist(),
            quaternion,
            maxNumIterations=200,
            physicsClientId=world.client,
        )
        world.arm.send_joint_velocities(
            (np.array(q[:6]) - world.arm.joint_positions()) / (8 * world.dt)
        )
        world.step(8)
    world.arm.stop()
    world.gripper.close()
    world.clock.sleep(0.6)
    if not world.gripper.is_grasping():
        raise RuntimeError("benchmark set-up failed: the corner was not grasped")
    return world


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=str(ROOT / "scenes" / "condition1.yaml"))
    parser.add_argument("--steps", type=int, default=2400, help="physics steps per case")
    args = parser.parse_args()
    scene = load_scene(args.scene)
    dt = scene.simulation.timestep
    bare, _ = bare_pybullet(scene)
    world = world_holding_a_corner(scene)
    sensor = GroundTruthFeatureSensor(world, noise_std=0.002, rate_hz=30.0)
    held, held_cloth = bare_pybullet(scene)
    holder, corner = anchor_corner(held, held_cloth)
    held_steps = [0]
    for _ in range(48):
        p.stepSimulation(physicsClientId=bare)
        p.stepSimulation(physicsClientId=held)

    def step_bare() -> None:
        for _ in range(CHUNK):
            p.stepSimulation(physicsClientId=bare)

    def step_held() -> None:
        for _ in range(CHUNK):  # the corner swept on a 2 cm circle, 2 s period
            phase = 2.0 * math.pi * held_steps[0] * dt / 2.0
            position = [
                corner[0] + 0.02 * math.sin(phase),
                corner[1] + 0.02 * (1 - math.cos(phase)),
                corner[2],
            ]
            p.resetBasePositionAndOrientation(holder, position, [0, 0, 0, 1], physicsClientId=held)
            p.stepSimulation(physicsClientId=held)
            held_steps[0] += 1

    def step_world(with_sensor: bool) -> None:
        for _ in range(CHUNK):
            phase = 2.0 * math.pi * world.time / 2.0  # slow wrist sway while holding
            world.arm.send_joint_velocities(
                np.array([0.08 * math.sin(phase), 0, 0, 0, 0, 0.2 * math.cos(phase)])
            )
            world.step()
            if with_sensor:
                sensor.features()

    cases = {
        "pybullet: cloth + table alone": step_bare,
        "pybullet: same, a corner anchored and moved": step_held,
        "clothbt world: arm moving, corner grasped": lambda: step_world(False),
        "  + ground-truth feature sensor at 30 Hz": lambda: step_world(True),
    }
    # time spent inside PyBullet's stepSimulation by the world: the rest is the world's own
    # bookkeeping (posing the robot, integrating commands, health checks, sensor)
    inside_step = [0.0]
    world_module = sys.modules[SimWorld.__module__]
    original_step = world_module.p.stepSimulation

    def timed_step(*args, **kwargs):
        start = time.perf_counter()
        original_step(*args, **kwargs)
        inside_step[0] += time.perf_counter() - start

    elapsed = dict.fromkeys(cases, 0.0)
    bookkeeping = dict.fromkeys(cases, 0.0)
    for _ in range(max(1, args.steps // CHUNK)):
        for name, run in cases.items():
            is_world = name.startswith(("clothbt", "  +"))
            world_module.p.stepSimulation = timed_step if is_world else original_step
            inside_step[0] = 0.0
            start = time.perf_counter()
            run()
            elapsed[name] += time.perf_counter() - start
            if is_world:
                bookkeeping[name] += time.perf_counter() - start - inside_step[0]
    world_module.p.stepSimulation = original_step
    if not world.gripper.is_grasping():
        raise RuntimeError("the corner was dropped during the benchmark")
    chunks = max(1, args.steps // CHUNK)
    nx, ny = scene.cloth.resolution
    print(
        f"scene {Path(args.scene).name}: cloth {nx} x {ny}, dt {dt:.5f} s, "
        f"{chunks * CHUNK} steps per case, interleaved in chunks of {CHUNK}"
    )
    # overhead against the cloth at rest, and against the same cloth manipulated the
    # same way by PyBullet alone (what the world itself adds)
    print(
        f"{'case':<44} {'ms/step':>8} {'sim s/wall s':>13} {'vs rest':>8} {'vs held':>8} "
        f"{'own ms/step':>12}"
    )
    rest = elapsed["pybullet: cloth + table alone"]
    held_alone = elapsed["pybullet: same, a corner anchored and moved"]
    for name, seconds in elapsed.items():
        ms = seconds / (chunks * CHUNK) * 1e3
        own = bookkeeping[name] / (chunks * CHUNK) * 1e3
        own_text = f"{own:.3f}" if own > 0.0 else "-"
        print(
            f"{name:<44} {ms:>8.2f} {dt * 1e3 / ms:>13.2f} "
            f"{(seconds / rest - 1) * 100:>+7.1f}% {(seconds / held_alone - 1) * 100:>+7.1f}% "
            f"{own_text:>12}"
        )
    world.close()
    p.disconnect(bare)
    p.disconnect(held)


if __name__ == "__main__":
    main()
