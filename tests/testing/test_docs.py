"""Every command and code sample in docs/ runs, in order, in a fresh folder.

Marks (an HTML comment on the line before a block): `file: PATH` writes the block to PATH;
`exit: N` expects that exit code from a bash block; `skip: why` skips it; `pyproject:
PATH` requires the block to appear in that file. Python blocks share one namespace per
document; bash blocks run line by line; yaml blocks with a `hardware:` key are validated
against HardwareConfig. Blocks without a language are output listings.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from ._doc_snippets import DOCS, builtin_table, snippets

ROOT = DOCS.parent
LINKED = ("robots", "scenes", "trees", "plugins")


def _exports_hardware_api() -> bool:
    import clothbt.adapters.hardware as hardware

    return all(
        hasattr(hardware, name)
        for name in ("build_hardware_adapters", "HardwareConfig", "DeviceTimeoutError")
    )


def run_doc(doc: str, folder: Path, monkeypatch) -> None:
    for name in LINKED:
        (folder / name).symlink_to(ROOT / name)
    monkeypatch.chdir(folder)
    monkeypatch.syspath_prepend(str(folder))
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    namespace: dict = {"__name__": f"doc_{Path(doc).stem}"}
    for snippet in snippets(doc):
        mark = snippet.mark
        if mark.startswith("skip") or not snippet.lang:
            continue
        if mark.startswith("file:"):
            path = folder / mark.split(":", 1)[1].strip()
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(snippet.body, encoding="utf-8")
            continue
        if mark.startswith("pyproject:"):
            target = ROOT / mark.split(":", 1)[1].strip()
            assert snippet.body.strip() in target.read_text(), f"{snippet} differs from {target}"
            continue
        if snippet.lang == "python":
            exec(compile(snippet.body, str(snippet), "exec"), namespace)
        elif snippet.lang == "bash":
            expected = int(mark.split(":", 1)[1]) if mark.startswith("exit:") else 0
            for line in snippet.body.splitlines():
                if not line.strip() or line.lstrip().startswith("#"):
                    continue
                result = subprocess.run(
                    line, shell=True, env=env, capture_output=True, text=True, timeout=300
                )
                assert result.returncode == expected, (
                    f"{snippet}: `{line}` exited {result.returncode}, expected {expected}\n"
                    f"{result.stdout}\n{result.stderr}"
                )
        elif snippet.lang == "yaml":
            data = yaml.safe_load(snippet.body)
            if isinstance(data, dict) and "hardware" in data:
                from clothbt.config._hardware import HardwareConfig

                HardwareConfig.model_validate(data["hardware"])
    for module in [m for m in sys.modules if m == "my_robot" or m.startswith("my_robot.")]:
        del sys.modules[module]


@pytest.mark.parametrize(
    "doc", ["writing-trees.md", "writing-nodes-and-plugins.md", "hardware-adapters.md"]
)
@pytest.mark.slow
def test_doc_samples_run(doc, tmp_path, monkeypatch):
    if doc == "hardware-adapters.md" and not _exports_hardware_api():
        pytest.skip("clothbt/adapters/hardware/__init__.py does not export the hardware API yet")
    if doc == "writing-nodes-and-plugins.md":
        pytest.importorskip("clothbt_example", reason="pip install -e plugins/clothbt-example")
    run_doc(doc, tmp_path, monkeypatch)


def test_builtin_table_matches_the_engine():
    text = (DOCS / "writing-trees.md").read_text()
    start = text.index("<!-- builtins:start -->\n") + len("<!-- builtins:start -->\n")
    end = text.index("\n<!-- builtins:end -->")
    assert text[start:end] == builtin_table(), "regenerate with tests/testing/_doc_snippets.py"
