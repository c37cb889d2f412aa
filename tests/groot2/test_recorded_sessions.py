"""Replaying what Groot2 asked BT.CPP 4.10 (../shared/groot2/live/*.session.json) to clothbt.

Each session ran a tree (A.xml or B.xml, the Step leaf of ../shared/bt_traces) in a BT.CPP
process, ticked on command, while a client sent requests on real sockets. Here the same
tree runs in clothbt with the same ticks, the same requests go to Groot2Publisher over
ZeroMQ on 127.0.0.1, and every reply is compared: the header (type and id echoed, one
16-byte tree id per publisher), the tree XML's structure, STATUS bytes, the decoded
blackboards (and their bytes), the hook JSON, the breakpoint flow on the PUB socket, the
error frames, and what the Step nodes did on each tick.
"""

from __future__ import annotations

import json
import re
import time
import uuid

import msgpack
import pytest

from ._client import Client, Ticker, start_publisher
from ._reference import LIVE_DIR, models_of, need_shared, reference_tree, trees_of

SESSIONS = {
    "A": "A.xml", "B": "B.xml", "A_breakpoint": "A.xml", "A_recording": "A.xml",
    "A_halt": "A.xml", "A_heartbeat": "A.xml", "malformed": "A.xml",
}  # fmt: skip
HEADER_ONLY = set(b"IURAX")
STEP_LINE = re.compile(r"\[step\] \S+ uid=\d+ ((onStart|onRunning) k=\d+ -> [A-Z]+|onHalted)")
SILENCE = re.compile(r"sends nothing for ([\d.]+) s")


def load(name: str) -> list[dict]:
    return json.loads((LIVE_DIR / f"{name}.session.json").read_text())


def frames_of(message: dict) -> list[bytes]:
    return [bytes.fromhex(h) for h in message["frames_hex"]]


def step_lines(lines: list[str]) -> list[str]:
    """The runner's Step lines, without what BT.CPP's setOutput complained about."""
    matches = (STEP_LINE.match(line) for line in lines)
    return [m.group(0) for m in matches if m is not None]


class Replay:
    def __init__(self, name: str, heartbeat_s: float):
        self.name = name
        self.log: list[str] = []
        self.tree = reference_tree((LIVE_DIR / SESSIONS[name]).read_text(), log=self.log)
        # the silence of A_heartbeat is scaled with the heartbeat delay
        self.scale = heartbeat_s / 5.0
        self.publisher = start_publisher(self.tree, max_heartbeat_delay_s=heartbeat_s)
        self.client = Client(self.publisher)
        self.ticker = Ticker(self.tree)
        self.ticks = 0
        self.tree_ids: set[bytes] = set()
        self.steps_checked = 0

    def close(self) -> None:
        self.client.close()
        self.publisher.close()

    def run(self, session: list[dict]) -> None:
        for element in session:
            if "request" in element:
                self.request(element)
            else:
                self.event(element)
        assert len(self.tree_ids) == 1  # one tree id for the publisher's life
        ticks = sum(1 for e in session if e.get("event") == "tick")
        assert self.ticks == ticks and (ticks == 0 or self.steps_checked > 0)

    # -- events --------------------------------------------------------------------------
    def start_tick(self) -> None:
        self.log.clear()
        self.ticker.start()

    def event(self, event: dict) -> None:
        kind = event["event"]
        text = event.get("text", "")
        if kind == "note" and "requested on stdin" in text:
            self.start_tick()
        elif kind == "note" and SILENCE.search(text):
            time.sleep(float(SILENCE.search(text).group(1)) * self.scale)
        elif kind == "pub_message_received_on_SUB":
            if not self.ticker.running:  # the recorded client started a tick, then waited
                self.start_tick()
            expected = event["pub"]
            if expected is None:
                assert self.client.published(0.3) is None
                return
            got = self.client.published(5.0)
            assert got is not None, "no BREAKPOINT_REACHED on the PUB socket"
            theirs = frames_of(expected)
            assert len(got) == 2 and len(got[0]) == 6
            assert got[0][:2] == theirs[0][:2] == b"\x02N"  # protocol 2, 'N', random id
            assert got[1] == theirs[1]  # the uid, in decimal
        elif kind == "tick":
            if not self.ticker.running:
                self.start_tick()
            status = self.ticker.join()
            self.ticks += 1
            assert event["tick"] == self.ticks
            assert status.name == event["tree_status_returned"]
            assert step_lines(self.log) == step_lines(event["runner_stdout"])
            self.steps_checked += len(self.log)
        elif kind == "halt":
            self.log.clear()
            self.tree.halt_tree()
            assert step_lines(self.log) == step_lines(event["runner_stdout"])

    # -- requests ------------------------------------------------------------------------
    def request(self, element: dict) -> None:
        label = element["request"]["decoded"]["label"]
        sent = frames_of(element["request"])
        theirs = frames_of(element["reply"])
        ours = self.client.ask(*sent)
        if theirs[0] == b"error":
            assert ours == theirs, label
            return
        assert len(ours) == len(theirs), label
        header = ours[0]
        assert len(header) == 22 and header[0] == 2, label
        assert header[1:6] == sent[0][1:6], label  # type and unique id echoed
        tree_id = uuid.UUID(bytes=header[6:])
        assert tree_id.version == 4 and tree_id.variant == uuid.RFC_4122
        self.tree_ids.add(header[6:])
        kind = sent[0][1]
        if kind in HEADER_ONLY or len(theirs) == 1:
            return
        mine, expected = ours[1], theirs[1]
        if kind == ord("T"):
            text = mine.decode()
            assert trees_of(text) == trees_of(expected.decode()), label
            assert models_of(text) == models_of(expected.decode()), label
            assert text.startswith('<root BTCPP_format="4">\n') and text.endswith("</root>\n")
        elif kind == ord("B"):
            assert msgpack.unpackb(mine) == msgpack.unpackb(expected), label
            assert mine == expected, label
        elif kind == ord("r"):
            assert abs(int(mine) - time.time_ns() // 1000) < 60e6, label  # µs since the epoch
        elif kind == ord("t"):
            assert [mine[i + 6 : i + 9] for i in range(0, len(mine), 9)] == [
                expected[i + 6 : i + 9] for i in range(0, len(expected), 9)
            ], label  # (uid, status) of each record; the timestamps are the clock's
        else:  # STATUS, HOOKS_DUMP
            assert mine == expected, label


@pytest.mark.parametrize("name", [n for n in SESSIONS if n != "A_heartbeat"])
def test_replies_match_bt_cpp(name):
    need_shared()
    replay = Replay(name, heartbeat_s=5.0)
    try:
        replay.run(load(name))
    finally:
        replay.close()


def test_heartbeat_session_with_a_shorter_delay():
    need_shared()
    replay = Replay("A_heartbeat", heartbeat_s=0.5)
    try:
        replay.run(load("A_heartbeat"))
    finally:
        replay.close()


@pytest.mark.slow
def test_heartbeat_session_with_bt_cpp_default_of_5_s():
    need_shared()
    replay = Replay("A_heartbeat", heartbeat_s=5.0)
    try:
        replay.run(load("A_heartbeat"))
    finally:
        replay.close()


def test_each_publisher_has_its_own_tree_id():
    need_shared()
    ids = []
    for _ in range(2):
        replay = Replay("A", heartbeat_s=5.0)
        try:
            ids.append(replay.client.ask(bytes.fromhex("025400332211"))[0][6:])
        finally:
            replay.close()
    assert ids[0] != ids[1]
