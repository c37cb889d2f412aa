"""preload() imports, ahead of time, what a simulated run would import on first use."""

from __future__ import annotations

import subprocess
import sys

LAZY = ["pybullet", "pinocchio", "osqp", "cv2", "matplotlib.pyplot", "clothbt.adapters.sim"]

PROBE = f"""
import sys
import clothbt.runner
names = {LAZY!r}
before = [n for n in names if n in sys.modules]
clothbt.runner.preload()
print(before, [n for n in names if n not in sys.modules])
"""


def test_preload_imports_what_a_simulated_run_loads_lazily():
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "[] []"  # none loaded before; all after
