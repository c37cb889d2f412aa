"""The Groot2 wire protocol of BehaviorTree.CPP 4.10 (groot2_protocol.h), as recorded.

A request is a multipart ZeroMQ message whose first frame is a 6-byte header: protocol
(u8, not checked), type (an ASCII letter), unique id (u32 little-endian). A reply is the
same header with protocol 2, followed by the 16-byte tree id, then 0 or 1 payload frames;
an error reply is the two frames ``error`` and a message, without a header.
"""

from __future__ import annotations

import os
import struct

from ..errors import ClothbtError

PROTOCOL_ID = 2
REQUEST_HEADER_SIZE = 6

FULLTREE = ord("T")
STATUS = ord("S")
BLACKBOARD = ord("B")
HOOK_INSERT = ord("I")
HOOK_REMOVE = ord("R")
BREAKPOINT_REACHED = ord("N")  # sent by the publisher on its PUB socket, never a request
BREAKPOINT_UNLOCK = ord("U")
HOOKS_DUMP = ord("D")
REMOVE_ALL_HOOKS = ord("A")
DISABLE_ALL_HOOKS = ord("X")
TOGGLE_RECORDING = ord("r")
GET_TRANSITIONS = ord("t")

# The error texts BT.CPP sends.
WRONG_HEADER = "wrong request header"
NOT_RECOGNIZED = "Request not recognized"
TWO_PARTS = "must be 2 parts message"
NODE_NOT_FOUND = "Node ID not found"


class RequestError(ClothbtError):
    """A request BT.CPP answers with an error reply; `str()` is the message."""


def reply_header(request_header: bytes, tree_id: bytes) -> bytes:
    """The request's type and unique id echoed, protocol 2, then the tree id."""
    return bytes([PROTOCOL_ID]) + request_header[1:REQUEST_HEADER_SIZE] + tree_id


def error_reply(message: str) -> list[bytes]:
    return [b"error", message.encode("utf-8")]


def breakpoint_reached(uid: int) -> list[bytes]:
    """The PUB message of a reached hook: a request-style header (random id), the uid."""
    header = struct.pack("<BBI", PROTOCOL_ID, BREAKPOINT_REACHED,
                         int.from_bytes(os.urandom(4), "little"))  # fmt: skip
    return [header, str(uid).encode("ascii")]


def transition_record(offset_us: int, uid: int, status: int) -> bytes:
    """9 bytes: the low 6 bytes of the µs offset, uid (u16), status (u8)."""
    offset_us = min(max(offset_us, 0), (1 << 48) - 1)
    return struct.pack("<IHHB", offset_us & 0xFFFFFFFF, offset_us >> 32, uid & 0xFFFF, status)
