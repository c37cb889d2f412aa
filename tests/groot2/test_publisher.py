"""Groot2Publisher beyond the recorded sessions: threads, floods, bad input, addresses."""

from __future__ import annotations

import json
import random
import struct
import subprocess
import sys
import threading
import time

import msgpack
import numpy as np
import pytest
import zmq

from clothbt.bt import ManualClock, NodeStatus
from clothbt.groot2 import Groot2Publisher, PublisherError
from clothbt.groot2._blackboard_dump import to_msgpack, value_to_json

from ._client import Client, Ticker, start_publisher
from ._reference import reference_tree, tick_protocol

TREE = """
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="n := 0"/>
      <RetryUntilSuccessful num_attempts="-1">
        <Sequence>
          <Step name="work" seq="R;S;R;F"/>
          <SubTree ID="Count" n="{n}"/>
          <ScriptCondition code="n &gt;= 5"/>
        </Sequence>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Count"><Script code="n := n + 1"/></BehaviorTree>
</root>"""
HEADER = {kind: struct.pack("<BBI", 2, ord(kind), 7) for kind in "TSBIRUDAXrt"}


def run_to_end(tree, ticks=60, clock=None):
    statuses = []
    for _ in range(ticks):
        statuses.append(tree.tick_exactly_once())
        if clock is not None:
            clock.advance(0.1)
        if statuses[-1] is not NodeStatus.RUNNING:
            break
    return statuses


def test_importing_the_engine_does_not_import_zmq():
    code = "import clothbt.bt, clothbt.bt.loggers, sys; print('zmq' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "False", out.stderr


def test_no_client_no_observer_and_no_wrapped_tick():
    tree = reference_tree(TREE)
    with start_publisher(tree) as publisher:
        run_to_end(tree)
        assert not publisher.observing and publisher.clients == 0
        assert all("tick" not in node.__dict__ for node in tree.nodes)
        assert all(node._observer is None for node in tree.nodes)


def test_observer_attaches_between_ticks_and_leaves_with_the_client():
    tree = reference_tree(TREE)
    with start_publisher(tree) as publisher:
        client = Client(publisher)
        tree.tick_exactly_once()
        assert publisher.observing
        assert "tick" not in tree.root.__dict__  # the one-off wrapper is gone again
        client.close()
        deadline = time.monotonic() + 5
        while publisher.clients and time.monotonic() < deadline:
            time.sleep(0.01)
        tree.tick_exactly_once()
        assert not publisher.observing


def test_ticking_is_the_same_with_a_client_hammering_requests():
    alone_log: list[str] = []
    alone = reference_tree(TREE, log=alone_log)
    expected = run_to_end(alone)
    log: list[str] = []
    tree = reference_tree(TREE, log=log)
    stop = threading.Event()
    replies = []
    with start_publisher(tree) as publisher, Client(publisher) as client:

        def hammer() -> None:
            names = [b"Main", b"Count::6", b"Main;Count::6", b"nope"]
            while not stop.is_set():
                for kind in "SBDT":
                    frames = [HEADER[kind]] + ([random.choice(names)] if kind == "B" else [])
                    replies.append(client.ask(*frames))

        worker = threading.Thread(target=hammer)
        worker.start()
        try:
            got = run_to_end(tree)
        finally:
            stop.set()
            worker.join()
    assert got == expected and log == alone_log
    assert tree.root_blackboard["n"] == alone.root_blackboard["n"] == 5
    assert replies and all(len(r[0]) == 22 for r in replies)


@pytest.mark.slow
def test_a_flood_of_10000_requests_does_not_stall_the_tick_loop():
    tree = reference_tree(TREE)
    done = threading.Event()
    answered = []
    with start_publisher(tree) as publisher:
        client = Client(publisher, subscribe=False)

        def flood() -> None:
            kinds = "STBDt"
            for i in range(10_000):
                kind = kinds[i % len(kinds)]
                frames = [HEADER[kind]] + ([b"Main"] if kind == "B" else [])
                answered.append(client.ask(*frames)[0][:2])
            done.set()

        worker = threading.Thread(target=flood)
        worker.start()
        gaps, ticks = [], 0
        last = time.perf_counter()
        while not done.is_set():
            tree.tick_exactly_once()
            ticks += 1
            now = time.perf_counter()
            gaps.append(now - last)
            last = now
        worker.join()
        client.close()
    assert len(answered) == 10_000 and all(a[0] == 2 for a in answered)
    assert ticks > 100
    assert max(gaps) < 0.5, f"the tick loop waited {max(gaps):.3f} s during the flood"


def test_malformed_requests_never_stop_the_server():
    tree = reference_tree(TREE)
    rng = random.Random(4)
    with start_publisher(tree) as publisher, Client(publisher, subscribe=False) as client:
        for _ in range(400):
            count = rng.randint(1, 4)
            frames = [bytes(rng.randrange(256) for _ in range(rng.choice([0, 1, 5, 6, 6, 7, 40])))
                      for _ in range(count)]  # fmt: skip
            if rng.random() < 0.5 and len(frames[0]) == 6:  # a known type, junk after
                frames[0] = HEADER[rng.choice("SBIRUDAXrt")]
                frames[1:] = [rng.choice([b"{", b"[1,", b"\xff\xfe", b'{"uid": "x"}', b"null",
                                          b'[{"uid":1,"position":0}]', b"start"])]  # fmt: skip
            reply = client.ask(*frames)
            assert (reply[0] == b"error" and len(reply) == 2) or len(reply[0]) == 22
            if reply[0] == b"error":
                assert not reply[1].startswith(b"internal error"), reply
        tree.tick_exactly_once()
        assert client.ask(HEADER["S"])[0][:2] == b"\x02S"
        assert json.loads(client.ask(HEADER["D"])[1]) == json.loads(client.ask(HEADER["D"])[1])


def test_json_errors_as_nlohmann_words_them():
    tree = reference_tree(TREE)
    with start_publisher(tree) as publisher, Client(publisher, subscribe=False) as client:
        cases = {
            b'{"uid": 2, "position": 0, "enabled": 1}':
                "[json.exception.type_error.302] type must be boolean, but is number",
            b'{"uid": "2", "position": 0}':
                "[json.exception.type_error.302] type must be number, but is string",
            b"[4]": "[json.exception.type_error.304] cannot use at() with number",
            b"": "[json.exception.parse_error.101] parse error at line 1, column 1: attempting "
                 "to parse an empty input; check that your input string or stream contains the "
                 "expected JSON",
            b'{"uid": 1,}': "[json.exception.parse_error.101] parse error at line 1, column 11: "
                           "syntax error while parsing object key - unexpected '}'; expected "
                           "string literal",
        }  # fmt: skip
        for body, message in cases.items():
            assert client.ask(HEADER["I"], body) == [b"error", message.encode()]


def test_breakpoint_holds_the_tick_and_the_clock_until_unlocked():
    clock = ManualClock()
    tree = reference_tree(TREE, clock)
    uid = next(n.uid for n in tree.nodes if n.name == "work")
    with start_publisher(tree) as publisher, Client(publisher) as client:
        hook = {"enabled": True, "uid": uid, "mode": 0, "once": False,
                "desired_status": "SKIPPED", "position": 0}  # fmt: skip
        assert len(client.ask(HEADER["I"], json.dumps(hook).encode())) == 1
        stopped = threading.Event()

        def loop() -> None:  # a simulation: tick, then let 0.1 s of sim time pass
            while not stopped.is_set():
                status = tree.tick_exactly_once()
                if status is not NodeStatus.RUNNING:
                    return
                clock.sleep(0.1)

        worker = threading.Thread(target=loop)
        worker.start()
        reached = client.published(5.0)
        assert reached[0][:2] == b"\x02N" and reached[1] == str(uid).encode()
        deadline = time.monotonic() + 5
        while publisher.paused_at != uid and time.monotonic() < deadline:
            time.sleep(0.01)
        assert publisher.paused_at == uid
        held = clock.now()
        time.sleep(0.3)
        assert clock.now() == held and publisher.paused_at == uid
        unlock = {"uid": uid, "desired_status": "SKIPPED", "position": 0, "remove_when_done": True}
        assert len(client.ask(HEADER["U"], json.dumps(unlock).encode())) == 1
        worker.join(10)
        assert not worker.is_alive() and clock.now() > held
        assert json.loads(client.ask(HEADER["D"])[1]) == []
        stopped.set()


def test_replace_hook_after_the_tick_changes_the_result_once():
    tree = reference_tree(
        '<root BTCPP_format="4"><BehaviorTree ID="Main"><Inverter><Step name="s" seq="S"/>'
        "</Inverter></BehaviorTree></root>"
    )
    with start_publisher(tree) as publisher, Client(publisher) as client:
        hook = {"enabled": True, "uid": 2, "mode": 1, "once": True,
                "desired_status": "FAILURE", "position": 1}  # fmt: skip
        client.ask(HEADER["I"], json.dumps([hook]).encode())
        assert tree.tick_exactly_once() is NodeStatus.SUCCESS  # Inverter of the replaced FAILURE
        assert client.published(5.0)[1] == b"2"  # REPLACE announces itself and goes on
        assert json.loads(client.ask(HEADER["D"])[1]) == []  # once: removed after use
        assert tree.tick_exactly_once() is NodeStatus.FAILURE
        assert "tick" not in tree.find("s").__dict__


def test_closing_releases_a_paused_tick():
    tree = reference_tree(TREE)
    publisher = start_publisher(tree)
    client = Client(publisher)
    hook = {"enabled": True, "uid": 1, "mode": 0, "once": False,
            "desired_status": "SUCCESS", "position": 0}  # fmt: skip
    client.ask(HEADER["I"], json.dumps(hook).encode())
    ticker = Ticker(tree)
    ticker.start()
    assert client.published(5.0)[1] == b"1"
    client.close()
    publisher.close()
    assert ticker.join(5.0) is NodeStatus.RUNNING  # the real tick ran
    assert all("tick" not in n.__dict__ for n in tree.nodes)


def test_blackboard_values_as_bt_cpp_exports_them():
    assert value_to_json(True) == 1 and value_to_json(NodeStatus.FAILURE) == 3
    assert value_to_json(np.array([0.5, 1.25])) == [0.5, 1.25]
    assert value_to_json([True, False]) == [True, False]
    assert value_to_json(object()) is None
    # nlohmann writes floats as float32 when that is exact, integers in their smallest form
    assert to_msgpack({"b": 0.5, "a": 0.1, "c": -1, "d": 300}) == (
        b"\x84\xa1a\xcb" + struct.pack(">d", 0.1) + b"\xa1b\xca" + struct.pack(">f", 0.5)
        + b"\xa1c\xff\xa1d\xcd\x01\x2c"
    )  # fmt: skip
    tree = reference_tree(TREE)
    tree.root_blackboard["pose"] = np.array([1.0, 2.0])
    with start_publisher(tree) as publisher, Client(publisher, subscribe=False) as client:
        run_to_end(tree)
        reply = msgpack.unpackb(client.ask(HEADER["B"], b"Count::6;Main")[1])
    # `n` of Count::6 is the parent's (remapped): BT.CPP shows it under the parent only
    assert reply == {
        "Count::6": None, "Main": {"n": 5, "pose": [1.0, 2.0], "x": 0, "y": 0},
        "ROOT": {"n": 5, "pose": [1.0, 2.0], "x": 0, "y": 0},
    }  # fmt: skip


def test_binds_localhost_unless_told_otherwise():
    tree = reference_tree(TREE)
    with start_publisher(tree) as publisher:
        endpoint = publisher._server.getsockopt(zmq.LAST_ENDPOINT)
        assert endpoint == f"tcp://127.0.0.1:{publisher.port}".encode()
    with start_publisher(tree, bind="0.0.0.0") as publisher:
        endpoint = publisher._server.getsockopt(zmq.LAST_ENDPOINT)
        assert endpoint == f"tcp://0.0.0.0:{publisher.port}".encode()


def test_taken_ports_give_a_clear_error():
    tree = reference_tree(TREE)
    with start_publisher(tree) as publisher:
        with pytest.raises(PublisherError, match="another Groot2Publisher of this process"):
            Groot2Publisher(tree, publisher.port)
        context = zmq.Context()
        blocker = context.socket(zmq.REP)
        blocker.bind(f"tcp://127.0.0.1:{publisher.port + 2}")
        try:
            with pytest.raises(PublisherError, match=r"cannot listen on tcp://127\.0\.0\.1:.*"
                               r"--groot PORT"):  # fmt: skip
                Groot2Publisher(tree, publisher.port + 2)
        finally:
            blocker.close()
            context.term()
    with pytest.raises(PublisherError, match="1 to 65534"):
        Groot2Publisher(tree, 65535)


def test_recording_uses_the_tree_clock():
    clock = ManualClock()
    tree = reference_tree(TREE, clock)
    with start_publisher(tree) as publisher, Client(publisher, subscribe=False) as client:
        client.ask(HEADER["r"], b"start")
        tick_protocol(tree, between=lambda: clock.advance(0.5))
        records = client.ask(HEADER["t"])[1]
    offsets = [int.from_bytes(records[i : i + 6], "little") for i in range(0, len(records), 9)]
    assert offsets[0] == 0 and offsets[-1] % 500_000 == 0 and offsets[-1] > 0
    assert offsets == sorted(offsets)


@pytest.mark.parametrize("conditions", ["", ' _post="n := 1"'])
def test_the_engine_calls_the_node_instance_tick(conditions):
    # What Groot2's hooks rely on (no engine change): execute_tick(), fast and full path
    # alike, calls `self.tick()`, so an instance attribute `tick` replaces the class's.
    tree = reference_tree(
        f'<root BTCPP_format="4"><BehaviorTree ID="Main"><Inverter>'
        f'<Step name="s" seq="S"{conditions}/></Inverter></BehaviorTree></root>'
    )
    step = tree.find("s")
    step.tick = lambda: NodeStatus.FAILURE
    assert tree.tick_exactly_once() is NodeStatus.SUCCESS, (
        "execute_tick() no longer calls the instance's tick: Groot2 breakpoints need it"
    )
    del step.tick
    assert tree.tick_exactly_once() is NodeStatus.FAILURE
