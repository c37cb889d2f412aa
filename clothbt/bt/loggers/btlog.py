"""BtlogFileLogger: the `.btlog` file Groot2 replays (BehaviorTree.CPP 4.10's FileLogger2).

Layout, little-endian: ``BTCPP4-FileLogger2``, protocol byte 1, int32 length of the XML,
the XML (WriteTreeToXML with metadata and built-in models), int64 microseconds since the
Unix epoch when the log started, then 9 bytes per transition: 6 bytes of microseconds since
that start, uint16 node uid, uint8 new status (IDLE 0, RUNNING 1, SUCCESS 2, FAILURE 3).

Differences from FileLogger2, on purpose: the offsets come from the tree's clock (sim
time in a simulation, so Groot2 replays at the simulated pace); transitions are written
in the ticking thread and everything is flushed on close (BT.CPP's writer thread can lose
the last ones).
"""

from __future__ import annotations

import struct
import time
from pathlib import Path

from .._status import SKIPPED
from .base import StatusChangeLogger
from .btlog_xml import STATUS_CODES, write_tree_xml

MAGIC = b"BTCPP4-FileLogger2"
PROTOCOL = 1
_MAX_OFFSET_US = (1 << 48) - 1
# 6-byte timestamp (low 32 bits, high 16 bits), uid, status
_TRANSITION = struct.Struct("<IHHB")
_CODES = STATUS_CODES


class BtlogFileLogger(StatusChangeLogger):
    """Writes every status transition of `tree` to `path` (a ``.btlog`` file)."""

    def __init__(self, tree, path: str | Path):
        self.path = Path(path)
        if self.path.suffix != ".btlog":
            raise ValueError(f"{self.path}: a Groot2 log file must end in .btlog")
        xml = write_tree_xml(tree).encode("utf-8")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = self.path.open("wb")
        self._file.write(MAGIC + bytes([PROTOCOL]) + struct.pack("<i", len(xml)) + xml)
        self._file.write(struct.pack("<q", time.time_ns() // 1000))
        self._start_s = tree.clock.now()
        self._pack = _TRANSITION.pack
        self._write = self._file.write
        super().__init__(tree)

    def _callback(self, timestamp, node, previous, status) -> None:
        # The tree's observer, called for every transition: kept to the minimum.
        if self.enabled and status is not SKIPPED:  # BT.CPP keeps a skipped node IDLE
            offset = int((timestamp - self._start_s) * 1e6 + 0.5)
            if not 0 <= offset <= _MAX_OFFSET_US:
                offset = 0 if offset < 0 else _MAX_OFFSET_US
            self._write(self._pack(offset & 0xFFFFFFFF, offset >> 32, node.uid & 0xFFFF,
                                   _CODES[status]))  # fmt: skip

    def on_transition(self, timestamp, node, previous, status) -> None:
        self._callback(timestamp, node, previous, status)

    def flush(self) -> None:
        if not self._file.closed:
            self._file.flush()

    def close(self) -> None:
        super().close()
        self._file.close()


def read_btlog(path: str | Path) -> tuple[str, int, list[tuple[int, int, int]]]:
    """(xml, first timestamp in µs since the epoch, [(offset µs, uid, status), ...])."""
    data = Path(path).read_bytes()
    if not data.startswith(MAGIC) or len(data) < len(MAGIC) + 5:
        raise ValueError(f"{path}: not a BTCPP4-FileLogger2 file")
    at = len(MAGIC)
    if data[at] != PROTOCOL:
        raise ValueError(f"{path}: protocol {data[at]}, expected {PROTOCOL}")
    (length,) = struct.unpack_from("<i", data, at + 1)
    at += 5
    xml = data[at : at + length].decode("utf-8")
    at += length
    (first,) = struct.unpack_from("<q", data, at)
    at += 8
    transitions = []
    while at + _TRANSITION.size <= len(data):
        low, high, uid, status = _TRANSITION.unpack_from(data, at)
        transitions.append((low | high << 32, uid, status))
        at += _TRANSITION.size
    if at != len(data):
        raise ValueError(f"{path}: {len(data) - at} bytes after the last transition")
    return xml, first, transitions
