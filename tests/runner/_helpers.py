"""Trees, plugins and processes the runner tests write or start at test time."""

from __future__ import annotations

import os
import select
import subprocess
import sys
import textwrap
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SMALL_SCENE = ROOT / "tests" / "e2e" / "scenes" / "small_condition.yaml"

FOREVER = """<root BTCPP_format="4"><BehaviorTree ID="T">
  <KeepRunningUntilFailure><AlwaysSuccess/></KeepRunningUntilFailure>
</BehaviorTree></root>"""


def write(path: Path, text: str) -> Path:
    path.write_text(textwrap.dedent(text).lstrip(), encoding="utf-8")
    return path


def tree_with(tmp_path: Path, node_xml: str, name: str = "t.xml") -> Path:
    return write(tmp_path / name, f"""
        <root BTCPP_format="4"><BehaviorTree ID="T">
          <Sequence><AlwaysSuccess/>{node_xml}</Sequence>
        </BehaviorTree></root>
    """)  # fmt: skip


def plugin(tmp_path: Path, source: str) -> Path:
    """A plugin folder with one module `nodes.py` holding `source`."""
    folder = tmp_path / "plugins"
    folder.mkdir(exist_ok=True)
    write(folder / "nodes.py", "from clothbt.bt import NodeStatus, SyncActionNode\n"
          + textwrap.dedent(source))  # fmt: skip
    return folder


class CliProcess:
    """`clothbt ARGS` in a subprocess, its stderr read as it comes (to send a signal at
    the right moment)."""

    def __init__(self, args: list[str], cwd: Path):
        script = "import sys; from clothbt.cli import main; sys.argv[0] = 'clothbt'; main()"
        self.process = subprocess.Popen(
            [sys.executable, "-c", script, *args], cwd=cwd, stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
        )  # fmt: skip
        self.stderr = ""

    def wait_for(self, text: str, timeout_s: float = 120.0) -> None:
        """Read stderr until `text` appeared in it."""
        assert self.process.stderr is not None
        fd = self.process.stderr.fileno()
        deadline = time.monotonic() + timeout_s
        while text not in self.stderr:
            remaining = deadline - time.monotonic()
            assert remaining > 0, f"no {text!r} on stderr within {timeout_s} s: {self.stderr}"
            ready, _, _ = select.select([fd], [], [], remaining)
            if ready:
                chunk = os.read(fd, 65536)
                assert chunk, f"the process ended before {text!r}: {self.stderr}"
                self.stderr += chunk.decode(errors="replace")

    def send(self, signum: int) -> None:
        self.process.send_signal(signum)

    def finish(self, timeout_s: float = 120.0) -> tuple[int, str, str]:
        out, err = self.process.communicate(timeout=timeout_s)
        self.stderr += err.decode(errors="replace")
        return self.process.returncode, out.decode(errors="replace"), self.stderr
