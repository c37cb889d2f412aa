"""Sweep tests: small scenes generated from scenes/test_small.yaml (other sizes, placements
and displacements), a tree that needs only a few seconds of simulation, and one local Ray
session with 2 CPUs shared by every test that needs Ray (its start-up dominates)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
PLUGINS = Path(__file__).parent / "plugins"

# Initialise the robot (real PyBullet world), maybe crash, then check the cloth: SUCCESS on
# a spread cloth, FAILURE on a displaced one; a few seconds of wall time per run.
TREE = """<root BTCPP_format="4" main_tree_to_execute="Check">
  <BehaviorTree ID="Check">
    <Sequence>
      <InitializeWholeRobotSystem/>
      <CrashIfScene word="crash"/>
      <IsClothFlattened/>
    </Sequence>
  </BehaviorTree>
</root>
"""


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: takes more than a few seconds")


def small_scene(seed: int, *, displaced: bool = False, description: str = "") -> dict:
    """test_small.yaml with a cloth size, table size and placement drawn from `seed`."""
    rng = np.random.default_rng(seed)
    scene = yaml.safe_load((ROOT / "scenes" / "test_small.yaml").read_text())
    scale = float(rng.uniform(0.8, 1.1))
    scene["cloth"]["size"] = [round(0.72 * scale, 3), round(0.35 * scale, 3)]
    scene["cloth"]["pose"]["position"] = [round(float(rng.uniform(-0.08, 0.08)), 3), 0.0]
    scene["table"]["size"] = [1.2, round(float(rng.uniform(0.55, 0.7)), 3)]
    if displaced:
        move = [round(float(rng.uniform(0.06, 0.1)), 3), round(float(rng.uniform(0.08, 0.12)), 3)]
        scene["cloth"]["initial"] = [
            {"grasp": [0.0, 0.5], "radius": 0.15, "move": move, "duration": 1.0}
        ]
    scene["description"] = description or f"sweep test scene, seed {seed}"
    scene["max_time"] = 4.0
    return scene


def write_scenes(folder: Path, scenes: dict[str, dict]) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for name, scene in scenes.items():
        (folder / f"{name}.yaml").write_text(yaml.safe_dump(scene, sort_keys=False))
    return folder


def read_results(out: Path) -> dict[str, dict]:
    lines = (out / "results.jsonl").read_text().splitlines()
    records = [json.loads(line) for line in lines]
    return {r["run_id"]: r for r in records}


@pytest.fixture(scope="session")
def ray_session(tmp_path_factory):
    """A local Ray with 2 CPUs for the whole test session; sweeps in this process use it."""
    from clothbt.sweep._ray_session import RaySession

    log = tmp_path_factory.mktemp("ray") / "ray.log"
    with RaySession(None, 2, log) as session:
        yield session
