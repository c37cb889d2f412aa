"""A sweep's Ray session warms its workers: each has imported what a run loads on first
use before the first run starts (a fresh Ray in a child process, so nothing else ran)."""

from __future__ import annotations

import subprocess
import sys

import pytest

PROBE = """
import sys
from pathlib import Path
from clothbt.sweep._ray_session import RaySession

LAZY = ("pybullet", "pinocchio", "osqp", "matplotlib.pyplot")

def missing():
    return [n for n in LAZY if n not in sys.modules]

with RaySession(None, 2, Path(sys.argv[1])) as session:
    task = session.ray.remote(num_cpus=1)(missing)
    print("missing", session.ray.get([task.remote() for _ in range(2)]))
"""


@pytest.mark.slow
def test_each_worker_has_imported_the_run_modules_before_the_first_run(tmp_path):
    out = subprocess.run(
        [sys.executable, "-c", PROBE, str(tmp_path / "ray.log")],
        capture_output=True, text=True, timeout=180,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr[-2000:]
    assert "missing [[], []]" in out.stdout, out.stdout
