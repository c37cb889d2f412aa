"""Installed with pip, the package's nodes reach `clothbt nodes` through entry points."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from clothbt.bt import BehaviorTreeFactory

NODES = {"AllFeaturesVisible": "Condition", "WaitForFeatures": "Action",
         "SelectFarthestFeature": "Action"}  # fmt: skip


def clothbt(*args: str) -> subprocess.CompletedProcess:
    script = "import sys; from clothbt.cli import main; sys.argv[0] = 'clothbt'; main()"
    return subprocess.run(
        [sys.executable, "-c", script, *args], capture_output=True, text=True, timeout=120
    )


def test_entry_points_register_the_nodes_with_the_package_as_origin():
    factory = BehaviorTreeFactory()
    failures = factory.load_entry_point_plugins()
    assert not [f for f in failures if "clothbt-example" in str(f)]
    for node_id in NODES:
        manifest = factory.manifests[node_id]
        assert "clothbt-example" in manifest.origin, manifest.origin


@pytest.mark.slow  # a clothbt process
def test_clothbt_nodes_lists_them_with_kind_ports_and_origin():
    result = clothbt("nodes", "--no-builtin", "--format", "json")
    assert result.returncode == 0, result.stderr
    listed = {node["id"]: node for node in json.loads(result.stdout)}
    for node_id, kind in NODES.items():
        assert kind.lower() in json.dumps(listed[node_id]).lower()
        assert "clothbt-example" in json.dumps(listed[node_id])
    ports = json.dumps(listed["SelectFarthestFeature"])
    assert "feature_xy" in ports and "its xy in the world frame" in ports


@pytest.mark.slow  # a clothbt process
@pytest.mark.parametrize("tree", ["farthest_feature.xml", "guarded_deformation_control.xml"])
def test_the_shipped_trees_validate(tree):
    path = Path(__file__).parents[1] / "clothbt_example" / "trees" / tree
    result = clothbt("validate", str(path))
    assert result.returncode == 0, result.stdout + result.stderr
    assert "OK" in result.stdout
