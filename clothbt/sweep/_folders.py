"""Where a run's folder lives while it runs, and how it reaches DIR/runs/<run id>/.

A worker that sees the sweep's DIR (this machine, or a shared filesystem) writes the run
folder there directly, so even a run whose process dies leaves its log in place. A worker
on a node that cannot see DIR writes to its own temp dir and sends the folder back with the
result (a tar.gz in the record, unpacked by the driver).
"""

from __future__ import annotations

import io
import shutil
import tarfile
import tempfile
from pathlib import Path

MARKER = ".clothbt-sweep"  # DIR/.clothbt-sweep holds the sweep's token
LOG_NAME = "worker.log"


def sees_sweep_dir(out_dir: Path, token: str) -> bool:
    try:
        return (out_dir / MARKER).read_text(encoding="utf-8").strip() == token
    except OSError:
        return False


def run_paths(out_dir: Path, token: str, run_id: str) -> tuple[Path, Path, bool]:
    """(run folder, log, shared): under DIR when this process sees DIR, else under a local
    temp dir. The log stays outside the run folder while the run goes (the run pipeline
    owns its folder) and moves into it as worker.log when the run is over."""
    shared = sees_sweep_dir(out_dir, token)
    base = out_dir if shared else Path(tempfile.gettempdir()) / f"clothbt-sweep-{token}"
    return base / "runs" / run_id, base / "logs" / f"{run_id}.log", shared


def start_attempt(folder: Path, log: Path) -> int:
    """Clear what an earlier attempt of this run left (its worker died and Ray retried, or
    an interrupted sweep), keep its log, and return this attempt's number (1, 2, ...)."""
    if folder.exists():
        shutil.rmtree(folder)
    log.parent.mkdir(parents=True, exist_ok=True)
    text = log.read_text(encoding="utf-8", errors="replace") if log.is_file() else ""
    previous = text.count("=== attempt ")
    attempt = previous + 1
    with log.open("a", encoding="utf-8") as stream:
        if previous:
            stream.write("\n(the previous attempt ended without a result; run again)\n")
        stream.write(f"=== attempt {attempt} ===\n")
    return attempt


def attempts_in(log: Path) -> int:
    if not log.is_file():
        return 0
    return log.read_text(encoding="utf-8", errors="replace").count("=== attempt ")


def file_log(folder: Path, log: Path) -> None:
    """Move the run's log into its folder as worker.log."""
    if log.is_file():
        folder.mkdir(parents=True, exist_ok=True)
        shutil.move(log, folder / LOG_NAME)


def pack_folder(folder: Path) -> bytes:
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode="w:gz") as archive:
        for entry in sorted(folder.iterdir()):
            archive.add(entry, arcname=entry.name)
    return buffer.getvalue()


def unpack_folder(data: bytes, folder: Path) -> None:
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    with tarfile.open(fileobj=io.BytesIO(data), mode="r:gz") as archive:
        try:
            archive.extractall(folder, filter="data")
        except TypeError:  # Python before 3.10.12 / 3.11.4: no extraction filters
            archive.extractall(folder)  # our own worker's archive


def log_tail(folder: Path, lines: int = 25) -> str:
    log = folder / LOG_NAME
    if not log.is_file():
        return ""
    return "\n".join(log.read_text(encoding="utf-8", errors="replace").splitlines()[-lines:])
