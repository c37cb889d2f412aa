"""No module imports another package's private module (`_name`): the package, its code and
its docs use only the public names of each other part (`clothbt.task`, `clothbt.bt`, ...).

A private module `a.b._c` may be imported only from inside `a.b` (its own package and
subpackages). Checked by reading the source (AST), for clothbt/, plugins/ and the Python
blocks of README.md and docs/.
"""

from __future__ import annotations

import ast
import re
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_PYTHON_BLOCK = re.compile(r"```python\n(.*?)```", re.S)


def module_name(path: Path) -> str:
    """Dotted module name of a source file: clothbt/... from the repository, a plugin's
    package from the plugin's folder."""
    relative = path.relative_to(ROOT)
    parts = list(relative.with_suffix("").parts)
    if parts[0] == "plugins":
        parts = parts[2:]  # plugins/<distribution>/<package>/...
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def imported_modules(tree: ast.AST, module: str, is_package: bool) -> Iterator[tuple[int, str]]:
    """(line, dotted name) of everything the code imports, relative imports resolved; for
    `from m import n` both m and m.n (n may be a module)."""
    package = module if is_package else module.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            yield node.lineno, source
            for alias in node.names:
                yield node.lineno, f"{source}.{alias.name}"


def private_violation(importer: str, imported: str) -> str | None:
    """The private part of `imported` that `importer` may not use, or None."""
    parts = imported.split(".")
    for index, part in enumerate(parts):
        if part.startswith("_") and not part.startswith("__"):
            owner = ".".join(parts[:index])
            if importer == owner or importer.startswith(owner + "."):
                return None
            return ".".join(parts[: index + 1])
    return None


def sources() -> Iterator[tuple[str, str, str, bool]]:
    """(label, module name, code, is_package) of every checked piece of code."""
    for folder in (ROOT / "clothbt", ROOT / "plugins"):
        for path in sorted(folder.rglob("*.py")):
            if "egg-info" in str(path) or "/tests/" in str(path):
                continue
            yield (str(path.relative_to(ROOT)), module_name(path), path.read_text("utf-8"),
                   path.name == "__init__.py")  # fmt: skip
    for doc in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        text = doc.read_text("utf-8")
        for match in _PYTHON_BLOCK.finditer(text):
            line = text.count("\n", 0, match.start(1)) + 1
            yield f"{doc.relative_to(ROOT)}:{line}", "__doc__", match.group(1), False


def violations() -> list[str]:
    found = []
    for label, module, code, is_package in sources():
        for line, name in imported_modules(ast.parse(code), module, is_package):
            private = private_violation(module, name)
            if private is not None:
                found.append(f"{label}:{line}: {module} imports the private {private}")
    return sorted(set(found))


def test_no_code_or_doc_imports_a_private_module_of_another_package():
    assert violations() == []


@pytest.mark.parametrize(
    ("importer", "imported", "private"),
    [
        ("clothbt_example._ports", "clothbt.nodes._context.TaskContext", "clothbt.nodes._context"),
        (
            "clothbt.runner._sim_session",
            "clothbt.adapters.sim._world",
            "clothbt.adapters.sim._world",
        ),
        ("__doc__", "clothbt.bt._node", "clothbt.bt._node"),
        ("clothbt.nodes.deformation_control", "clothbt.task", None),
        ("clothbt.adapters.sim._world", "clothbt.adapters._protocols", None),  # inside adapters
        ("clothbt.bt._factory", "clothbt.bt._node.TreeNode", None),
        ("clothbt.cli", "clothbt.__version__", None),
    ],
)
def test_the_rule(importer, imported, private):
    assert private_violation(importer, imported) == private


def test_relative_imports_are_resolved():
    tree = ast.parse("from ..nodes._context import TaskContext\nfrom . import _x\n")
    names = [name for _, name in imported_modules(tree, "clothbt.testing._fake", False)]
    assert "clothbt.nodes._context" in names and "clothbt.testing._x" in names
    assert private_violation("clothbt.testing._fake", "clothbt.nodes._context") is not None
