"""Groot2Publisher: Groot2 watches and debugs a running tree, as with BT.CPP's publisher.

    with Groot2Publisher(tree, port=1667):
        tree.tick_while_running()

A REP socket on PORT answers Groot2's requests (tree, statuses, blackboards, hooks,
recording) and a PUB socket on PORT+1 announces reached breakpoints, from a thread of
the publisher's own. It binds 127.0.0.1 unless told otherwise: the protocol has no
authentication and a client can pause the tree or replace what its nodes return, so only
expose it (``bind="0.0.0.0"``) on a network you trust.

The tree is observed only while a client is connected (a TCP peer on either socket, or
a recording): a tree ticked with no Groot2 attached pays nothing but the GIL the idle
server thread never asks for. Status changes come through the engine's observers
(`Tree.subscribe`), attached and detached in the ticking thread between two ticks.
"""

from __future__ import annotations

import contextlib
import json
import logging
import threading
import time
import uuid
from collections.abc import Callable
from typing import TYPE_CHECKING

import zmq
from zmq.utils.monitor import recv_monitor_message

from ..bt import NodeStatus
from ..bt.loggers.btlog_xml import subtree_instances, write_tree_xml
from ..errors import ClothbtError
from . import _json as js
from . import _protocol as p
from ._blackboard_dump import blackboards_dump
from ._hooks import HookTable
from ._status_board import StatusBoard

if TYPE_CHECKING:
    from ..bt import Tree

_log = logging.getLogger(__name__)
DEFAULT_PORT = 1667
MAX_REQUEST_BYTES = 16 * 1024 * 1024
_PEER_EVENTS = zmq.EVENT_ACCEPTED | zmq.EVENT_DISCONNECTED


class PublisherError(ClothbtError, RuntimeError):
    """The publisher cannot start (port taken, bad address)."""


class Groot2Publisher:
    """Serve the Groot2 protocol for `tree` on `bind`:`port` (REP) and `port + 1` (PUB)."""

    _ports_in_use: set[tuple[str, int]] = set()
    _ports_lock = threading.Lock()

    def __init__(self, tree: Tree, port: int = DEFAULT_PORT, bind: str = "127.0.0.1", *,
                 max_heartbeat_delay_s: float = 5.0):  # fmt: skip
        if not isinstance(port, int) or not 1 <= port <= 65534:
            raise PublisherError(f"Groot2 port {port!r}: use 1 to 65534 (PUB is on port + 1)")
        self.tree = tree
        self.port = port
        self.bind = bind
        self.max_heartbeat_delay_s = float(max_heartbeat_delay_s)
        self._claim_ports()
        try:
            self._setup()
        except BaseException:
            self._release_ports()
            raise

    def _setup(self) -> None:
        tree = self.tree
        instances = subtree_instances(tree)
        nodes = [node for instance in instances for node in instance.nodes]
        self._instances = {instance.key: instance for instance in instances}
        self._port_keys = {instance.key: _port_keys(instance.nodes) for instance in instances}
        self._tree_xml = write_tree_xml(tree).encode("utf-8")
        self._board = StatusBoard(nodes)
        self._hooks = HookTable({n.uid: n for n in nodes}, tree.root, self._announce)
        self._tree_id = uuid.uuid4().bytes
        # set while the tree is observed (ticking thread)
        self._unsubscribe: Callable[[], None] | None = None
        self._want_observing = False
        self._peers = 0
        self._last_request = time.monotonic()
        self._has_heartbeat = True
        self._closed = False

        self._context = zmq.Context()
        host = "*" if self.bind in ("*", "0.0.0.0", "") else self.bind
        self._server = self._socket(zmq.REP, f"tcp://{host}:{self.port}")
        self._pub_lock = threading.Lock()
        self._pub = self._socket(zmq.PUB, f"tcp://{host}:{self.port + 1}")
        self._server_monitor = self._server.get_monitor_socket(_PEER_EVENTS)
        self._pub_monitor = self._pub.get_monitor_socket(_PEER_EVENTS)
        wake = f"inproc://groot2-wake-{id(self)}"
        self._wake_rx = self._context.socket(zmq.PAIR)
        self._wake_rx.bind(wake)
        self._wake_tx = self._context.socket(zmq.PAIR)
        self._wake_tx.connect(wake)
        self._handlers = {
            p.FULLTREE: lambda frames: [self._tree_xml],
            p.STATUS: self._status,
            p.BLACKBOARD: self._blackboard,
            p.HOOK_INSERT: self._hook_insert,
            p.BREAKPOINT_UNLOCK: self._breakpoint_unlock,
            p.REMOVE_ALL_HOOKS: self._remove_all_hooks,
            p.DISABLE_ALL_HOOKS: self._disable_all_hooks,
            p.HOOK_REMOVE: self._hook_remove,
            p.HOOKS_DUMP: self._hooks_dump,
            p.TOGGLE_RECORDING: self._toggle_recording,
            p.GET_TRANSITIONS: lambda frames: [self._board.drain_transitions()],
        }
        self._thread = threading.Thread(target=self._serve, name=f"groot2-{self.port}",
                                        daemon=True)  # fmt: skip
        self._thread.start()

    def _socket(self, kind: int, address: str) -> zmq.Socket:
        socket = self._context.socket(kind)
        socket.setsockopt(zmq.LINGER, 0)
        socket.setsockopt(zmq.SNDTIMEO, 1000)
        socket.setsockopt(zmq.MAXMSGSIZE, MAX_REQUEST_BYTES)
        try:
            socket.bind(address)
        except zmq.ZMQError as exc:
            socket.close()
            self._context.destroy(linger=0)
            raise PublisherError(
                f"Groot2 publisher cannot listen on {address}: {exc.strerror}; choose another "
                "port (clothbt run --groot PORT uses PORT and PORT+1) or address (--groot-bind)"
            ) from None
        return socket

    def _claim_ports(self) -> None:
        with Groot2Publisher._ports_lock:
            wanted = {(self.bind, self.port), (self.bind, self.port + 1)}
            if wanted & Groot2Publisher._ports_in_use:
                raise PublisherError(
                    f"another Groot2Publisher of this process uses port {self.port} or "
                    f"{self.port + 1}; give each tree its own port"
                )
            Groot2Publisher._ports_in_use |= wanted

    def _release_ports(self) -> None:
        with Groot2Publisher._ports_lock:
            Groot2Publisher._ports_in_use -= {(self.bind, self.port), (self.bind, self.port + 1)}

    # -- what callers see ----------------------------------------------------------------
    @property
    def tree_id(self) -> bytes:
        """The 16 bytes every reply carries (random, one per publisher)."""
        return self._tree_id

    @property
    def clients(self) -> int:
        """TCP peers connected to the REP and PUB sockets."""
        return self._peers

    @property
    def paused_at(self) -> int | None:
        """The uid of the node a breakpoint is holding the tick at, or None."""
        return self._hooks.waiting_uid

    @property
    def on_pause(self) -> Callable[[int | None], None] | None:
        """Called in the ticking thread with the node's uid when a breakpoint starts
        holding the tick, and with None when it lets the tick go on (the runner stops its
        tick watchdog meanwhile)."""
        return self._hooks.on_wait

    @on_pause.setter
    def on_pause(self, callback: Callable[[int | None], None] | None) -> None:
        self._hooks.on_wait = callback

    @property
    def observing(self) -> bool:
        return self._unsubscribe is not None

    def close(self) -> None:
        """Remove every hook (a paused tick goes on), stop serving, free the ports.

        Call it from the ticking thread (or when the tree is not being ticked): it detaches
        the publisher's observer from the tree.
        """
        if self._closed:
            return
        self._closed = True
        self._hooks.remove_all()
        with contextlib.suppress(zmq.ZMQError):
            self._wake_tx.send(b"", zmq.NOBLOCK)
        self._thread.join(timeout=5.0)
        self._hooks.remove_all()  # one a request may have added meanwhile
        self._hooks.cancel_task()
        if self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None
        with self._pub_lock:
            self._pub.close(linger=0)
        self._wake_tx.close(linger=0)
        if self._thread.is_alive():
            self._context.destroy(linger=0)
        else:
            self._context.term()
        self._release_ports()

    def __enter__(self) -> Groot2Publisher:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- observing (ticking thread) ------------------------------------------------------
    def _sync_observing(self) -> None:
        want = self._want_observing and not self._closed
        if want and self._unsubscribe is None:
            self._board.catch_up()
            self._unsubscribe = self.tree.subscribe(self._board.on_transition)
        elif not want and self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None

    def _remove_all_hooks(self, frames: list[bytes]) -> list[bytes]:
        self._hooks.remove_all()
        return []

    def _disable_all_hooks(self, frames: list[bytes]) -> list[bytes]:
        self._hooks.enable_all(False)
        return []

    def _update_wanted(self, peers: int | None = None) -> None:
        want = (self._peers if peers is None else peers) > 0 or self._board.recording
        if want != self._want_observing:
            self._want_observing = want
            self._hooks.run_in_tick(self._sync_observing)

    def _announce(self, uid: int) -> None:
        """BREAKPOINT_REACHED on the PUB socket (from the ticking thread)."""
        with self._pub_lock:
            if not self._closed:
                # nobody listening: the breakpoint holds all the same
                with contextlib.suppress(zmq.ZMQError):
                    self._pub.send_multipart(p.breakpoint_reached(uid), zmq.NOBLOCK)

    # -- the server thread ---------------------------------------------------------------
    def _serve(self) -> None:
        poller = zmq.Poller()
        for socket in (self._server, self._server_monitor, self._pub_monitor, self._wake_rx):
            poller.register(socket, zmq.POLLIN)
        try:
            while not self._closed:
                ready = dict(poller.poll(self._poll_timeout_ms()))
                if self._wake_rx in ready:
                    break
                try:
                    for monitor in (self._server_monitor, self._pub_monitor):
                        if monitor in ready:
                            self._peer_event(monitor)
                    if self._server in ready:
                        self._answer()
                    self._check_heartbeat()
                except Exception:  # never stop serving (the tree goes on regardless)
                    _log.exception("Groot2 publisher on port %d", self.port)
        finally:
            for socket in (self._server, self._server_monitor, self._pub_monitor, self._wake_rx):
                socket.close(linger=0)

    def _poll_timeout_ms(self) -> int | None:
        if not self._has_heartbeat or not self._hooks:
            return None  # nothing to do until a request or an event comes
        left = self._last_request + self.max_heartbeat_delay_s - time.monotonic()
        return max(int(left * 1000) + 1, 1)

    def _peer_event(self, monitor: zmq.Socket) -> None:
        peers = self._peers
        while True:
            try:
                event = recv_monitor_message(monitor, zmq.NOBLOCK)
            except zmq.Again:
                break
            if event["event"] == zmq.EVENT_ACCEPTED:
                peers += 1
            elif event["event"] == zmq.EVENT_DISCONNECTED:
                peers = max(peers - 1, 0)
        # The observer's change is queued before `clients` shows the new count: whoever
        # sees the count change and then ticks finds the observer attached or gone.
        self._update_wanted(peers)
        self._peers = peers

    def _check_heartbeat(self) -> None:
        # BT.CPP: no request for max_heartbeat_delay -> every hook disabled (a paused tick
        # goes on); the next request enables them again.
        silence = time.monotonic() - self._last_request
        if self._has_heartbeat and self._hooks and silence >= self.max_heartbeat_delay_s:
            self._has_heartbeat = False
            self._hooks.enable_all(False)

    def _answer(self) -> None:
        try:
            frames = self._server.recv_multipart(zmq.NOBLOCK)
        except zmq.Again:
            return
        self._last_request = time.monotonic()
        try:
            reply = self.handle(frames)
        except Exception as exc:  # a bug of ours must not stop the server
            reply = p.error_reply(f"internal error: {type(exc).__name__}: {exc}")
        with contextlib.suppress(zmq.ZMQError):  # the client left: nobody to answer
            self._server.send_multipart(reply)
        if not self._has_heartbeat:
            self._has_heartbeat = True
            self._hooks.enable_all(True)
        if self._peers == 0:  # a request from a peer whose connect event is still queued
            self._update_wanted_for_request()

    def _update_wanted_for_request(self) -> None:
        if not self._want_observing:
            self._want_observing = True
            self._hooks.run_in_tick(self._sync_observing)

    # -- requests ------------------------------------------------------------------------
    def handle(self, frames: list[bytes]) -> list[bytes]:
        """The reply frames to a request's frames (what the REP socket sends back)."""
        header = frames[0]
        if len(header) != p.REQUEST_HEADER_SIZE:
            return p.error_reply(p.WRONG_HEADER)
        handler = self._handlers.get(header[1])
        if handler is None:
            return p.error_reply(p.NOT_RECOGNIZED)
        try:
            payload = handler(frames)
        except (p.RequestError, js.JsonError) as exc:
            return p.error_reply(str(exc))
        return [p.reply_header(header, self._tree_id), *payload]

    @staticmethod
    def _second_frame(frames: list[bytes]) -> bytes:
        if len(frames) != 2:
            raise p.RequestError(p.TWO_PARTS)
        return frames[1]

    def _status(self, frames: list[bytes]) -> list[bytes]:
        if self._unsubscribe is None:
            self._board.catch_up()
        return [self._board.status_payload()]

    def _blackboard(self, frames: list[bytes]) -> list[bytes]:
        names = self._second_frame(frames).decode("utf-8", errors="replace")
        return [blackboards_dump(names, self._instances, self._port_keys)]

    def _hook_insert(self, frames: list[bytes]) -> list[bytes]:
        data = js.parse(self._second_frame(frames))
        for item in data if isinstance(data, list) else [data]:
            self._hooks.insert(item)
        return []

    def _breakpoint_unlock(self, frames: list[bytes]) -> list[bytes]:
        data = js.parse(self._second_frame(frames))
        uid = js.get_int(js.at(data, "uid"), 16, signed=False)
        wanted = js.get_str(js.at(data, "desired_status"))
        position = js.get_int(js.at(data, "position"), 32, signed=True)
        remove = js.get_bool(js.at(data, "remove_when_done"))
        # BT.CPP: SUCCESS or FAILURE replace the tick; anything else runs it (SKIPPED)
        status = {"SUCCESS": NodeStatus.SUCCESS, "FAILURE": NodeStatus.FAILURE}.get(
            wanted, NodeStatus.SKIPPED
        )
        if not self._hooks.unlock(position, uid, status, remove):
            raise p.RequestError(p.NODE_NOT_FOUND)
        return []

    def _hook_remove(self, frames: list[bytes]) -> list[bytes]:
        data = js.parse(self._second_frame(frames))
        uid = js.get_int(js.at(data, "uid"), 16, signed=False)
        position = js.get_int(js.at(data, "position"), 32, signed=True)
        if not self._hooks.remove(position, uid):
            raise p.RequestError(p.NODE_NOT_FOUND)
        return []

    def _hooks_dump(self, frames: list[bytes]) -> list[bytes]:
        text = json.dumps(self._hooks.dump(), separators=(",", ":"), sort_keys=True)
        return [text.encode("utf-8")]

    def _toggle_recording(self, frames: list[bytes]) -> list[bytes]:
        command = self._second_frame(frames)
        if command == b"start":
            self._board.start_recording(self.tree.clock.now())
            self._update_wanted()
            return [str(time.time_ns() // 1000).encode("ascii")]
        if command == b"stop":
            self._board.stop_recording()
            self._update_wanted()
        return []


def _port_keys(nodes) -> set[str]:
    """The blackboard keys the ports of these nodes point at."""
    keys: set[str] = set()
    for node in nodes:
        config = node.config
        keys.update(b.key for b in config.inputs.values() if b.key and b.key[:1] != "@")
        keys.update(k for k in config.outputs.values() if k and k[:1] != "@")
    return keys
