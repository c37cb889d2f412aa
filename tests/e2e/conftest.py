"""End-to-end runs of the shipped trees in simulation, on reduced scenes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clothbt.bt import BehaviorTreeFactory
from clothbt.config import load_robot, load_scene
from clothbt.nodes import register_task_nodes
from clothbt.runner import Progress, RunFolder, run_in_simulation

ROOT = Path(__file__).resolve().parents[2]
SCENES = Path(__file__).parent / "scenes"


class _Quiet(Progress):
    def update(self, *args, **kwargs) -> None:
        pass


def simulate(tree: str | Path, scene: str, tmp_path: Path, *, robot: str = "a1_gluon",
             tree_text: str | None = None, **options) -> dict:  # fmt: skip
    """Run a tree in simulation; returns summary.json (as the CLI would write it)."""
    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    if tree_text is not None:
        factory.register_behavior_tree_from_text(tree_text)
    else:
        factory.register_behavior_tree_from_file(ROOT / "trees" / tree)
    scene_path = next(p for p in (SCENES / scene, ROOT / "scenes" / scene, Path(scene))
                      if p.exists())  # fmt: skip
    folder = RunFolder("e2e", path=tmp_path / "run")
    options.setdefault("features", "ground_truth")
    run_in_simulation(factory, folder, load_robot(ROOT / "robots" / f"{robot}.yaml"),
                      load_scene(scene_path), progress=_Quiet(), **options)  # fmt: skip
    return json.loads((folder.path / "summary.json").read_text())


@pytest.fixture
def run(tmp_path):
    def _run(tree, scene, **options):
        return simulate(tree, scene, tmp_path, **options)

    return _run
