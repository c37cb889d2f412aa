"""STATUS and GET_TRANSITIONS: the latest status of every node, and the recorded transitions.

The STATUS payload is BT.CPP's status buffer: a (u16 uid, u8 status) triplet per node, in
BT.CPP's order (the main tree's nodes, then each SubTree instance's). A node that went
back to IDLE reads 10 + the status it left (11 after RUNNING, 12 after SUCCESS, 13 after
FAILURE); one that never changed reads 0. Transitions update it as they happen while a
Groot2 client is connected; without a client nothing is observed (ticking costs nothing
extra) and the buffer is brought up to date from the nodes' statuses when asked.
"""

from __future__ import annotations

import struct
from collections import deque
from typing import TYPE_CHECKING

from ..bt import NodeStatus
from ..bt.loggers.btlog_xml import STATUS_CODES
from ._protocol import transition_record

if TYPE_CHECKING:
    from ..bt import TreeNode

_IDLE, _SKIPPED = NodeStatus.IDLE, NodeStatus.SKIPPED
IDLE_AFTER = 10  # + the status the node left
MAX_RECORDED = 1000  # BT.CPP keeps the last 1,000 transitions


class StatusBoard:
    def __init__(self, nodes: list[TreeNode]):
        self._nodes = nodes
        self._buffer = bytearray(3 * len(nodes))
        self._offsets: dict[TreeNode, int] = {}
        for i, node in enumerate(nodes):
            struct.pack_into("<H", self._buffer, 3 * i, node.uid & 0xFFFF)
            self._offsets[node] = 3 * i + 2
        self.recording = False
        self._recording_start_s = 0.0
        self._recorded: deque[tuple[float, int, int]] = deque(maxlen=MAX_RECORDED)

    def on_transition(self, timestamp: float, node: TreeNode, previous: NodeStatus,
                      status: NodeStatus) -> None:  # fmt: skip
        """The tree's observer callback (ticking thread): keep it short."""
        if status is _SKIPPED:  # BT.CPP keeps a skipped node IDLE: no transition
            return
        offset = self._offsets.get(node)
        if offset is None:
            return
        code = STATUS_CODES[status]
        self._buffer[offset] = code if status is not _IDLE else IDLE_AFTER + STATUS_CODES[previous]
        if self.recording:
            self._recorded.append((timestamp, node.uid, code))

    def catch_up(self) -> None:
        """Bring the buffer up to date from the nodes' statuses (when not observing)."""
        buffer = self._buffer
        for node, offset in self._offsets.items():
            status = node.status
            if status is not _IDLE:
                buffer[offset] = STATUS_CODES[status]
            elif 1 <= buffer[offset] <= 4:
                buffer[offset] += IDLE_AFTER

    def status_payload(self) -> bytes:
        return bytes(self._buffer)

    # -- recording -----------------------------------------------------------------------
    def start_recording(self, now_s: float) -> None:
        self._recorded.clear()
        self._recording_start_s = now_s
        self.recording = True

    def stop_recording(self) -> None:
        self.recording = False

    def drain_transitions(self) -> bytes:
        """The recorded transitions since the last call, as 9-byte records."""
        start = self._recording_start_s
        out = bytearray()
        recorded = self._recorded
        while recorded:
            timestamp, uid, status = recorded.popleft()
            out += transition_record(round((timestamp - start) * 1e6), uid, status)
        return bytes(out)
