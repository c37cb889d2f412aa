"""The layers, enforced: import-linter checks the contracts in pyproject.toml
([tool.importlinter]), and importing the lower layers loads no simulator."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CONTRACTS = [
    "bt imports nothing else of the project and no robotics library",
    "control imports no PyBullet, no bt and none of the layers that use it",
    "config imports no PyBullet",
    "nodes and the task API never import the simulation or PyBullet",
    "private modules are imported only from inside their package",
]


def lint_imports(cwd: Path, pythonpath: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Run import-linter's `lint-imports` (of this interpreter's environment) in `cwd`."""
    pytest.importorskip("importlinter", reason="pip install -e '.[test]'")
    exe = Path(sys.executable).parent / "lint-imports"
    env = dict(os.environ, PYTHONPATH=str(pythonpath)) if pythonpath is not None else None
    return subprocess.run(
        [str(exe), "--no-cache"], cwd=cwd, capture_output=True, text=True, env=env, timeout=300
    )


def test_every_layer_contract_is_kept():
    result = lint_imports(ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    for name in CONTRACTS:
        assert f"{name} KEPT" in result.stdout


@pytest.mark.slow  # several seconds: import-linter over a broken copy of the package
def test_a_broken_layer_is_reported(tmp_path):
    """The same contracts on a copy of the package in which config imports PyBullet and a
    node imports the simulation: both contracts break, naming the import."""
    shutil.copytree(ROOT / "clothbt", tmp_path / "clothbt",
                    ignore=shutil.ignore_patterns("__pycache__"))  # fmt: skip
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    config = tmp_path / "clothbt/config/_load.py"
    config.write_text("import pybullet\n" + config.read_text())
    node = tmp_path / "clothbt/nodes/stop_robot.py"
    node.write_text(node.read_text() + "\nfrom clothbt.adapters.sim import SimWorld\n")
    result = lint_imports(tmp_path, pythonpath=tmp_path)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "config imports no PyBullet BROKEN" in result.stdout
    assert "clothbt.config._load -> pybullet" in result.stdout
    assert "nodes and the task API never import the simulation or PyBullet BROKEN" in result.stdout
    assert "clothbt.nodes.stop_robot -> clothbt.adapters.sim" in result.stdout


@pytest.mark.parametrize(
    ("module", "code", "absent"),
    [
        ("clothbt.bt", "", ["pybullet", "pybullet_data", "pinocchio", "cv2", "clothbt.config"]),
        ("clothbt.config", "config.load_scene('scenes/condition1.yaml')",
         ["pybullet", "pybullet_data"]),
        ("clothbt.task", "", ["pybullet", "clothbt.adapters.sim"]),
        ("clothbt.nodes", "", ["pybullet", "clothbt.adapters.sim"]),
    ],
)  # fmt: skip
def test_importing_a_lower_layer_loads_no_simulator(module, code, absent):
    script = (
        f"import sys, {module} as config\n{code}\n"
        f"print([m for m in {absent!r} if m in sys.modules])"
    )
    result = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True,
                            text=True, timeout=120)  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"
