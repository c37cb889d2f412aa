"""The run folder: one per run, readable even when the run failed or was interrupted."""

from __future__ import annotations

import errno
import json
import math
import os
import re
import shutil
import time
from pathlib import Path
from typing import Any

from ._errors import RunSetupError

# What marks a folder as written by `clothbt run` (it may then be reused: it is emptied).
RUN_FOLDER_MARKERS = ("summary.json", "tree.xml")
MAX_NAME_CHARS = 64  # of the tree name in a default folder name


def json_safe(value: Any, depth: int = 0) -> Any:
    """`value` as JSON data, or a short description when it cannot be represented."""
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else str(value)
    if depth < 4:
        if isinstance(value, dict):
            return {str(k): json_safe(v, depth + 1) for k, v in value.items()}
        if isinstance(value, (list, tuple, set, frozenset)) or type(value).__name__ == "deque":
            return [json_safe(v, depth + 1) for v in value]
        tolist = getattr(value, "tolist", None)  # numpy arrays and scalars
        if callable(tolist):
            return json_safe(tolist(), depth + 1)
        name = getattr(value, "name", None)  # enums
        if isinstance(name, str) and type(value).__class__.__name__ in ("EnumType", "EnumMeta"):
            return name
    return f"<{type(value).__name__}>"


class RunFolder:
    """Creates `root/<timestamp>-<name>/` (or uses `path` as given) and writes files in it.

    A `path` that exists must be empty or an earlier run folder (it is emptied: a reused
    --out starts clean). Every problem is a `RunSetupError` saying which folder and why.
    """

    def __init__(self, name: str, root: str | Path = "runs", path: str | Path | None = None):
        if path is not None:
            self.path = Path(path)
            self._option = f"--out {self.path}"
        else:
            stamp = time.strftime("%Y%m%d-%H%M%S")
            safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", name)[:MAX_NAME_CHARS] or "run"
            self.path = Path(root) / f"{stamp}-{safe}"
            self._option = f"run folder {self.path}"
            suffix = 1
            while self._exists(self.path):
                suffix += 1
                self.path = Path(root) / f"{stamp}-{safe}-{suffix}"
        self._prepare()

    def _exists(self, path: Path) -> bool:
        try:
            return path.exists()
        except OSError as exc:
            raise self._error(exc) from None

    def _prepare(self) -> None:
        try:
            if self.path.is_dir():
                self._empty()
            self.path.mkdir(parents=True, exist_ok=True)
            probe = self.path / ".clothbt-write-test"
            probe.write_bytes(b"")
            probe.unlink()
        except OSError as exc:
            raise self._error(exc) from None

    def _empty(self) -> None:
        entries = list(self.path.iterdir())
        if not entries:
            return
        if not any((self.path / marker).exists() for marker in RUN_FOLDER_MARKERS):
            raise RunSetupError(
                f"{self._option}: the folder exists and is not a clothbt run folder (no "
                f"summary.json or tree.xml in it); choose a new or empty folder"
            )
        for entry in entries:
            if entry.is_dir() and not entry.is_symlink():
                shutil.rmtree(entry)
            else:
                entry.unlink()

    def _error(self, exc: OSError) -> RunSetupError:
        reason = os.strerror(exc.errno) if exc.errno else str(exc)
        fixes = {
            errno.ENAMETOOLONG: "use a shorter name",
            errno.EACCES: "choose a folder you may write to",
            errno.EPERM: "choose a folder you may write to",
            errno.EROFS: "choose a folder on a writable file system",
            errno.ENOTDIR: "a part of the path is a file; choose another folder",
            errno.EEXIST: "a file of that name exists; choose another folder",
            errno.ENOSPC: "free some disk space or choose another disk",
        }
        fix = fixes.get(exc.errno or 0, "choose another folder")
        shown = self._option if len(self._option) <= 120 else self._option[:117] + "..."
        return RunSetupError(f"{shown}: cannot create the run folder: {reason}; {fix}")

    def file(self, name: str) -> Path:
        return self.path / name

    def write_json(self, name: str, data: dict[str, Any]) -> Path:
        target = self.file(name)
        temporary = target.with_suffix(target.suffix + ".tmp")
        temporary.write_text(json.dumps(json_safe(data), indent=2) + "\n", encoding="utf-8")
        temporary.replace(target)  # atomic: a reader never sees half a summary
        return target
