"""Groot2's hooks: breakpoints (wait for an unlock) and replacements, before or after a tick.

As BT.CPP's Groot2Publisher and TreeNode::executeTick: a PRE hook runs after the node's
pre-conditions and only when the node is not already SUCCESS or FAILURE; it announces
itself on the PUB socket; a BREAKPOINT waits until Groot2 unlocks it (or the hook is
disabled or removed, which lets the real tick run). Its result replaces the tick when it
is SUCCESS or FAILURE; any other status (SKIPPED) runs the real tick. A POST hook may
replace the tick's result the same way.

The engine's hot path is untouched: while a node has a hook, and only then, its instance
gets its own `tick` (the class's tick wrapped), which execute_tick() calls; removing the
last hook restores it. The same wrapper on the root runs work that must happen in the
ticking thread, between two ticks of the tree (attaching the publisher's observer).
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

from ..bt import NodeStatus, TreeNode
from . import _json as js

BREAKPOINT, REPLACE = 0, 1
PRE, POST = 0, 1
_SUCCESS, _FAILURE, _SKIPPED = NodeStatus.SUCCESS, NodeStatus.FAILURE, NodeStatus.SKIPPED
_BY_NAME = {s.value: s for s in NodeStatus}
_WAIT_SLICE_S = 0.1  # a blocked tick wakes this often (Ctrl-C, closing)


def status_from_string(text: str) -> NodeStatus:
    """BT.CPP's convertFromString<NodeStatus>."""
    status = _BY_NAME.get(text)
    if status is None:
        raise js.JsonError(f"Cannot convert this to NodeStatus: {text}")
    return status


class Hook:
    """One hook, with the fields Groot2 sends (`once` is BT.CPP's remove_when_done)."""

    __slots__ = ("cond", "desired_status", "enabled", "mode", "position", "ready",
                 "remove_when_done", "uid")  # fmt: skip

    def __init__(self) -> None:
        self.enabled = True
        self.position = PRE
        self.uid = 0
        self.mode = BREAKPOINT
        self.ready = False
        self.remove_when_done = False
        self.desired_status = _SKIPPED
        self.cond = threading.Condition()

    def update(self, data: Any) -> None:
        """BT.CPP's from_json: field by field, so an error leaves the earlier ones set."""
        self.enabled = js.get_bool(js.at(data, "enabled"))
        self.uid = js.get_int(js.at(data, "uid"), 16, signed=False)
        self.remove_when_done = js.get_bool(js.at(data, "once"))
        self.mode = js.get_int(js.at(data, "mode"), 32, signed=True)
        self.position = js.get_int(js.at(data, "position"), 32, signed=True)
        self.desired_status = status_from_string(js.get_str(js.at(data, "desired_status")))

    def to_json(self) -> dict[str, Any]:
        return {
            "enabled": self.enabled, "uid": self.uid, "mode": self.mode,
            "once": self.remove_when_done, "desired_status": self.desired_status.value,
            "position": self.position,
        }  # fmt: skip


class HookTable:
    """The PRE and POST hooks by node uid, and the tick wrappers that run them."""

    def __init__(self, nodes_by_uid: dict[int, TreeNode], root: TreeNode,
                 announce: Callable[[int], None]):  # fmt: skip
        self._nodes = nodes_by_uid
        self._root = root
        self._announce = announce  # uid -> send BREAKPOINT_REACHED
        self._lock = threading.RLock()
        self._hooks: tuple[dict[int, Hook], dict[int, Hook]] = ({}, {})
        self._wrapped: dict[int, Any] = {}  # id(node) -> the instance's own tick, or None
        self._root_task: Callable[[], None] | None = None
        self.waiting_uid: int | None = None  # the node a breakpoint holds, if any
        # called in the ticking thread with that uid when a breakpoint starts holding the
        # tick, and with None when it lets go
        self.on_wait: Callable[[int | None], None] | None = None

    # -- requests (server thread) --------------------------------------------------------
    def _table(self, position: int) -> dict[int, Hook]:
        return self._hooks[PRE if position == PRE else POST]

    def get(self, position: int, uid: int) -> Hook | None:
        with self._lock:
            return self._table(position).get(uid)

    def insert(self, data: Any) -> None:
        """HOOK_INSERT of one hook object (an unknown uid inserts nothing, as BT.CPP)."""
        uid = js.get_int(js.at(data, "uid"), 16, signed=False)
        position = js.get_int(js.at(data, "position"), 32, signed=True)
        hook = self.get(position, uid)
        if hook is not None:
            with hook.cond:
                was_interactive = hook.mode == BREAKPOINT
                hook.update(data)
                if was_interactive and hook.mode == REPLACE:
                    hook.ready = True
                    hook.cond.notify_all()
            return
        hook = Hook()
        hook.update(data)
        node = self._nodes.get(hook.uid)
        if node is None:
            return
        with self._lock:
            self._table(hook.position)[hook.uid] = hook
            self._wrap(node)

    def unlock(self, position: int, uid: int, status: NodeStatus, remove: bool) -> bool:
        hook = self.get(position, uid) if uid in self._nodes else None
        if hook is None:
            return False
        with hook.cond:
            hook.desired_status = status
            hook.remove_when_done |= remove
            if hook.mode == BREAKPOINT:
                hook.ready = True
                hook.cond.notify_all()
        return True

    def remove(self, position: int, uid: int) -> bool:
        hook = self.get(position, uid) if uid in self._nodes else None
        if hook is None:
            return False
        self._forget(position, uid, hook)
        with hook.cond:
            if hook.mode == BREAKPOINT:  # let a blocked tick go on
                hook.enabled = False
                hook.cond.notify_all()
        return True

    def remove_all(self) -> None:
        for position in (PRE, POST):
            with self._lock:
                uids = list(self._table(position))
            for uid in uids:
                self.remove(position, uid)

    def enable_all(self, enabled: bool) -> None:
        with self._lock:
            hooks = [*self._hooks[PRE].values(), *self._hooks[POST].values()]
        for hook in hooks:
            with hook.cond:
                hook.enabled = enabled
                if not enabled and hook.mode == BREAKPOINT:
                    hook.cond.notify_all()

    def dump(self) -> list[dict[str, Any]]:
        with self._lock:
            return [self._hooks[p][uid].to_json() for p in (PRE, POST)
                    for uid in sorted(self._hooks[p])]  # fmt: skip

    def __bool__(self) -> bool:
        return bool(self._hooks[PRE] or self._hooks[POST])

    def run_in_tick(self, task: Callable[[], None]) -> None:
        """Run `task` in the ticking thread when the root is next ticked."""
        with self._lock:
            self._root_task = task
            self._wrap(self._root)

    def cancel_task(self) -> None:
        with self._lock:
            self._root_task = None
            self._unwrap_if_unused(self._root)

    # -- the tick wrappers (ticking thread) ----------------------------------------------
    def _wrap(self, node: TreeNode) -> None:
        if id(node) in self._wrapped:
            return
        own = node.__dict__.get("tick")  # normally None: the class's tick
        self._wrapped[id(node)] = own
        real_tick = own if own is not None else type(node).tick.__get__(node)
        # an instance attribute shadows the class's tick while the node is hooked
        node.tick = self._hooked_tick(node, real_tick)  # type: ignore[method-assign]

    def _unwrap_if_unused(self, node: TreeNode) -> None:
        uid = node.uid
        if uid in self._hooks[PRE] or uid in self._hooks[POST]:
            return
        if node is self._root and self._root_task is not None:
            return
        if id(node) not in self._wrapped:
            return
        own = self._wrapped.pop(id(node))
        if own is None:
            del node.tick
        else:
            node.tick = own  # type: ignore[method-assign]

    def _forget(self, position: int, uid: int, hook: Hook) -> None:
        with self._lock:
            table = self._table(position)
            if table.get(uid) is hook:
                del table[uid]
            node = self._nodes.get(uid)
            if node is not None:
                self._unwrap_if_unused(node)

    def _hooked_tick(self, node: TreeNode, real_tick: Callable[[], NodeStatus]):
        uid = node.uid
        pre_hooks, post_hooks = self._hooks

        def tick() -> NodeStatus:
            if node is self._root and self._root_task is not None:
                with self._lock:
                    task, self._root_task = self._root_task, None
                if task is not None:
                    task()
                with self._lock:
                    self._unwrap_if_unused(node)
            status = None
            hook = pre_hooks.get(uid)
            if hook is not None and node.status is not _SUCCESS and node.status is not _FAILURE:
                result = self._fire(hook, PRE)
                if result is _SUCCESS or result is _FAILURE:
                    status = result  # substituted: the real tick does not run
            if status is None:
                status = real_tick()
            hook = post_hooks.get(uid)
            if hook is not None:
                result = self._fire(hook, POST)
                if result is _SUCCESS or result is _FAILURE:
                    status = result
            return status

        return tick

    def _fire(self, hook: Hook, position: int) -> NodeStatus:
        with hook.cond:
            if not hook.enabled:
                return _SKIPPED
            self._announce(hook.uid)
            if hook.mode == BREAKPOINT:
                self._waiting(hook.uid)
                try:
                    while not hook.ready and hook.enabled:
                        hook.cond.wait(_WAIT_SLICE_S)
                finally:
                    self._waiting(None)
                hook.ready = False
                if not hook.enabled:
                    return _SKIPPED
            remove = hook.remove_when_done
            status = hook.desired_status
        if remove:
            self._forget(position, hook.uid, hook)
        return status

    def _waiting(self, uid: int | None) -> None:
        self.waiting_uid = uid
        if self.on_wait is not None:
            self.on_wait(uid)
