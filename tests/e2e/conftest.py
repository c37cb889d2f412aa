"""End-to-end runs of the shipped trees in simulation, on reduced scenes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clothbt.runner import RunRequest
from clothbt.runner import run as run_request

ROOT = Path(__file__).resolve().parents[2]
SCENES = Path(__file__).parent / "scenes"


def simulate(tree: str | Path | None, scene: str, tmp_path: Path, *, robot: str = "a1_gluon",
             tree_text: str | None = None, noise_std: float = 0.0, **options) -> dict:  # fmt: skip
    """Run a tree in simulation through `clothbt.runner.run`; returns summary.json."""
    if tree_text is not None:
        tree_file = tmp_path / "tree.xml"
        tree_file.write_text(tree_text)
    else:
        tree_file = ROOT / "trees" / str(tree)
    scene_path = next(p for p in (SCENES / scene, ROOT / "scenes" / scene, Path(scene))
                      if p.exists())  # fmt: skip
    options.setdefault("features", "ground_truth")
    request = RunRequest(
        tree_file=tree_file, robot_file=ROOT / "robots" / f"{robot}.yaml", scene_file=scene_path,
        out_dir=tmp_path / "run", noise_m=noise_std, **options,
    )  # fmt: skip
    outcome = run_request(request)
    return json.loads((outcome.folder / "summary.json").read_text())


@pytest.fixture
def run(tmp_path):
    def _run(tree, scene, **options):
        return simulate(tree, scene, tmp_path, **options)

    return _run
