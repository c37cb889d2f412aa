"""The tree is ruff clean (lint and format), as CI requires."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _ruff() -> list[str]:
    exe = shutil.which("ruff")
    if exe:
        return [exe]
    pytest.importorskip("ruff")
    return [sys.executable, "-m", "ruff"]


@pytest.mark.parametrize("args", [["check", "."], ["format", "--check", "."]])
def test_ruff_clean(args: list[str]) -> None:
    result = subprocess.run([*_ruff(), *args], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_mypy_clean() -> None:
    """mypy with the configuration in pyproject.toml: the package at the normal level, the
    public API (clothbt.task, the adapter Protocols, clothbt.testing, the nodes) strictly."""
    pytest.importorskip("mypy", reason="pip install -e '.[test]'")
    result = subprocess.run(
        [sys.executable, "-m", "mypy"], cwd=ROOT, capture_output=True, text=True, timeout=900
    )
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_package_ships_its_type_information() -> None:
    """PEP 561: `py.typed` is in the package and declared as its package data."""
    import clothbt

    assert (Path(clothbt.__file__).parent / "py.typed").is_file()
    pyproject = (ROOT / "pyproject.toml").read_text()
    data = pyproject[pyproject.index("[tool.setuptools.package-data]") :].splitlines()[1]
    assert '"py.typed"' in data
