"""The node lifecycle contract, in one base class, as in BehaviorTree.CPP 4.

`execute_tick()` is what parents call: it evaluates the pre-conditions
(_failureIf/_successIf/_skipIf/_while), calls `tick()`, checks the status, runs the
post-conditions (_onSuccess/_onFailure/_post) and notifies observers. A node that is
SKIPPED keeps its IDLE status and tells its parent SKIPPED. `halt_node()` is what
parents call to interrupt a RUNNING node: `halt()` then the _onHalted script.

The tick entry point is chosen per node instance (`_refresh_tick_path`): the class's
`execute_tick` is the fast path (no conditions, no observer: no allocation, formatting
or logging); a node with conditions, observers or a tick monitor gets the full path as
an instance attribute `execute_tick`. A hook that must see every tick of one node (a
breakpoint) installs itself with `_set_tick_entry(entry)`, so nodes without one pay
nothing; `entry()` is then called instead of the node's own path, which it may call
(`node._execute_tick_full()`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, ClassVar, NoReturn

from ._errors import BehaviorTreeError, LogicError, NodeTickError, PortError
from ._ports import PortInfo
from ._status import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, NodeStatus, NodeType

if TYPE_CHECKING:
    from ._blackboard import Blackboard
    from ._clock import Clock
    from ._config import NodeConfig
    from ._manifest import NodeManifest

_MISSING: Any = object()
StatusObserver = Callable[["TreeNode", NodeStatus, NodeStatus], None]
TickMonitor = Callable[["TreeNode", NodeStatus], None]


class _ConfigWhenAsked:
    """`TreeNode.config` of a node the builder's fast path made (_plain_nodes.py): made
    from what the node keeps (`_config_parent`, `_index`, `_element`, `_uid`,
    `_manifest`) the first time it is asked for; most never are, and a NodeConfig per node
    was a quarter of a load. It is then stored on the node like any other node's config,
    which, in the instance's __dict__, comes before this (non-data) descriptor."""

    def __get__(self, node: TreeNode | None, owner: type | None = None) -> Any:
        if node is None:
            return self
        from ._config import NodeConfig

        parent = node._config_parent
        if not isinstance(parent, NodeConfig):
            parent = parent.config  # a node made by the fast path too
        node.config = config = NodeConfig(
            node._blackboard, node._config_manifest, parent.context, None, node._config_uid,
            parent.document, parent=parent, index=node._config_index, name=node.name,
            element=node._config_element,
        )  # fmt: skip
        return config


class TreeNode:
    """Base of every node. Subclass one of the kinds below, not this class."""

    if TYPE_CHECKING:
        config: NodeConfig
        # Kept instead of `config` by nodes the builder's fast path made (see above).
        _config_parent: NodeConfig | TreeNode
        _config_index: int
        _config_element: Any
        _config_uid: int
        _config_manifest: NodeManifest
    else:
        config = _ConfigWhenAsked()

    node_type: ClassVar[NodeType]
    # (min, max) children accepted at load time; max None = unbounded.
    children_range: ClassVar[tuple[int, int | None]] = (0, 0)
    # Sync nodes may not return RUNNING.
    _may_run: ClassVar[bool] = True
    # `_plain` (per instance) is True while the node's entry point is TreeNode.execute_tick
    # itself: the loops of the busiest controls then call tick() and store the status in
    # place of that call (the same steps, one Python call less per child). It is False on
    # the full path and for kinds with their own execute_tick (`_plain_kind`).
    _plain_kind: ClassVar[bool] = True

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        cls._plain_kind = cls.execute_tick is TreeNode.execute_tick

    def __init__(self, name: str, config: NodeConfig):
        self.name = name
        self.config = config
        self._status = IDLE
        self._blackboard = config.blackboard
        self._inputs = config.inputs
        self._observer: StatusObserver | None = None
        self._monitor: TickMonitor | None = None
        self._plain = self._plain_kind  # an instance attribute: read for every child tick
        if config.conditions is not None:
            self.execute_tick = self._execute_tick_full  # type: ignore[method-assign]
            self._plain = False

    # -- declaration -------------------------------------------------------------------
    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return []

    def tick(self) -> NodeStatus:
        raise NotImplementedError(f"{type(self).__name__}.tick() is not implemented")

    def halt(self) -> None:
        """Interrupt the node. Kinds that keep state override this."""
        self.reset_status()

    # -- identity ----------------------------------------------------------------------
    @property
    def status(self) -> NodeStatus:
        return self._status

    @property
    def path(self) -> str:
        return self.config.path

    @property
    def uid(self) -> int:
        return self.config.uid

    @property
    def registration_id(self) -> str:
        return self.config.registration_id

    @property
    def blackboard(self) -> Blackboard:
        return self._blackboard

    @property
    def clock(self) -> Clock:
        return self.config.context.clock

    @property
    def services(self) -> Any:
        """What the application handed the tree (`create_tree(..., services=...)`)."""
        return self.config.context.services

    def __repr__(self) -> str:
        return f"<{type(self).__name__} '{self.path}' {self._status.name}>"

    # -- ports -------------------------------------------------------------------------
    def get_input(self, name: str, default: Any = _MISSING) -> Any:
        """The port's value, converted to its declared type; the declared default applies.

        Raises PortError when the port has no value, unless `default` is given.
        """
        binding = self._inputs.get(name)
        if binding is None:
            return self._no_input(name, default, None)
        key = binding.key
        if key is None:
            return binding.value
        entry = self._blackboard.get_entry(key)
        if entry is None or not entry.has_value:
            return self._no_input(name, default, key)
        value = entry.value
        if binding.convert is not None and value.__class__ is str:
            try:
                value = binding.convert(value)
            except (ValueError, TypeError) as exc:
                raise PortError(
                    f"node '{self.path}': input port '{name}' reads blackboard entry "
                    f"'{key}' = {value!r}: {exc}"
                ) from None
        check = binding.check
        if check is not None:
            problem = check(value)
            if problem is not None:
                raise PortError(
                    f"node '{self.path}': input port '{name}' reads blackboard entry "
                    f"'{key}': {problem}"
                )
        return value

    def _no_input(self, name: str, default: Any, key: str | None) -> Any:
        if default is not _MISSING:
            return default
        if name not in self.config.manifest.ports:
            raise PortError(f"node '{self.path}' has no port '{name}'")
        if key is None:
            raise PortError(
                f"node '{self.path}': input port '{name}' is not set and has no default"
            )
        raise PortError(
            f"node '{self.path}': input port '{name}' points at blackboard entry '{key}', "
            "which has no value"
        )

    def set_output(self, name: str, value: Any) -> bool:
        """Write `value` where the output port points. False when the port is not connected."""
        key = self.config.outputs.get(name)
        if key is None:
            if name not in self.config.manifest.ports:
                raise PortError(f"node '{self.path}' has no port '{name}'")
            return False
        self._blackboard.set(key, value)
        return True

    def get_script(self, name: str) -> Any:
        """The compiled script of a script port (parsed at load for literal values)."""
        binding = self._inputs.get(name)
        if binding is not None and binding.key is None:
            return binding.value
        return self.config.context.compile_script(self.get_input(name))

    # -- status ------------------------------------------------------------------------
    def set_status(self, status: NodeStatus) -> None:
        if status is IDLE:
            raise LogicError(
                f"node '{self.path}': a node may not set its status to IDLE; use reset_status()"
            )
        prev = self._status
        self._status = status
        if prev is not status and self._observer is not None:
            self._observer(self, prev, status)

    def reset_status(self) -> None:
        prev = self._status
        if prev is not IDLE:
            self._status = IDLE
            if self._observer is not None:
                self._observer(self, prev, IDLE)

    def emit_wake_up_signal(self) -> None:
        """Ask the tree to tick again at once (tick_once re-ticks; tick_exactly_once doesn't)."""
        self.config.context.wake_up = True

    def request_wake_up_at(self, time_s: float) -> None:
        """Tell tick_while_running not to sleep past `time_s` (clock seconds)."""
        self.config.context.request_wake_up_at(time_s)

    # -- execution ---------------------------------------------------------------------
    def execute_tick(self) -> NodeStatus:
        """Tick the node (the fast path: see the module docstring for the full one)."""
        try:
            status = self.tick()
        except Exception as exc:
            err = self._tick_error(exc)
            if err is exc:
                raise
            raise err from exc
        if status is SUCCESS or status is FAILURE or (status is RUNNING and self._may_run):
            self._status = status
            return status
        return self._unusual_status(status)

    def _execute_tick_full(self) -> NodeStatus:
        conditions = self.config.conditions
        status = None
        if conditions is not None:
            status = conditions.check_pre(self)
        if status is None:
            try:
                status = self.tick()
            except Exception as exc:
                err = self._tick_error(exc)
                if err is exc:
                    raise
                raise err from exc
            if (status is RUNNING and not self._may_run) or (
                status is not SUCCESS and status is not FAILURE and status is not RUNNING
            ):
                self._unusual_status(status)  # raises unless SKIPPED
        if conditions is not None and (status is SUCCESS or status is FAILURE):
            conditions.run_post(self, status)
        if self._monitor is not None:
            self._monitor(self, status)
        if status is SKIPPED:
            if self._observer is not None:
                self._observer(self, self._status, SKIPPED)
            return status
        prev = self._status
        self._status = status
        if prev is not status and self._observer is not None:
            self._observer(self, prev, status)
        return status

    def _unusual_status(self, status: Any) -> NodeStatus:
        if status is SKIPPED:
            return status
        if status is RUNNING:
            raise LogicError(
                f"node '{self.path}' ({self.registration_id}) is synchronous and "
                "must not return RUNNING"
            )
        if status is IDLE:
            raise LogicError(f"node '{self.path}' ({self.registration_id}) returned IDLE")
        raise LogicError(
            f"node '{self.path}' ({self.registration_id}) returned {status!r}, "
            "which is not a NodeStatus"
        )

    def _tick_error(self, exc: Exception) -> Exception:
        if isinstance(exc, NodeTickError) or getattr(exc, "node_path", None) is not None:
            return exc
        if isinstance(exc, BehaviorTreeError):
            exc.node_path = self.path  # type: ignore[attr-defined]
            if self.path not in str(exc):
                exc.args = (f"node '{self.path}': {exc}",)
            return exc
        return NodeTickError(self.path, exc)

    def halt_node(self) -> None:
        """Interrupt this node (BT.CPP haltNode): halt(), then the _onHalted script."""
        self.halt()
        conditions = self.config.conditions
        if conditions is not None:
            conditions.run_on_halted(self)

    def _set_observers(self, observer: StatusObserver | None, monitor: TickMonitor | None) -> None:
        self._observer = observer
        self._monitor = monitor
        self._refresh_tick_path()

    @property
    def _slow(self) -> bool:
        """True when ticks take the full path (conditions, observers or a monitor)."""
        return (
            self._observer is not None
            or self._monitor is not None
            or self.config.conditions is not None
        )

    def _set_tick_entry(self, entry: Callable[[], NodeStatus] | None) -> None:
        """Tick this node through `entry` (a hook), or as before with None."""
        if entry is None:
            self.__dict__.pop("_tick_entry", None)
        else:
            self._tick_entry = entry
        self._refresh_tick_path()

    def _refresh_tick_path(self) -> None:
        """Make `execute_tick` the fast path, the full one, or a hook's, as this node needs."""
        entry = self.__dict__.get("_tick_entry")
        if entry is not None:
            self.execute_tick = entry  # type: ignore[method-assign]
            self._plain = False
        elif self._slow:
            self.execute_tick = self._execute_tick_full  # type: ignore[method-assign]
            self._plain = False
        else:
            self.__dict__.pop("execute_tick", None)
            self._plain = self._plain_kind

    def _raise_tick_error(self, exc: Exception) -> NoReturn:
        """What execute_tick does with an exception of tick(), for the inlined loops."""
        err = self._tick_error(exc)
        if err is exc:
            raise exc
        raise err from exc


class ActionNodeBase(TreeNode):
    node_type = NodeType.ACTION


class SyncActionNode(ActionNodeBase):
    """An action that completes in one tick: implement `tick()` returning SUCCESS or FAILURE."""

    _may_run = False


class ConditionNode(TreeNode):
    """A check without side effects: implement `tick()` returning SUCCESS or FAILURE.

    As in BT.CPP, RUNNING is not forbidden (a condition waiting for data), only unusual.
    """

    node_type = NodeType.CONDITION


class StatefulActionNode(ActionNodeBase):
    """An action that may take many ticks: on_start, then on_running until done; on_halted."""

    def on_start(self) -> NodeStatus:
        raise NotImplementedError(f"{type(self).__name__}.on_start() is not implemented")

    def on_running(self) -> NodeStatus:
        raise NotImplementedError(f"{type(self).__name__}.on_running() is not implemented")

    def on_halted(self) -> None:
        """Called once when the node is interrupted while RUNNING."""

    def tick(self) -> NodeStatus:
        status = self._status
        if status is IDLE:
            return self.on_start()
        if status is RUNNING:
            return self.on_running()
        return status

    def halt(self) -> None:
        if self._status is RUNNING:
            self.on_halted()
        self.reset_status()


class ControlNode(TreeNode):
    """A node with one or more children in `self.children`."""

    node_type = NodeType.CONTROL
    children_range: ClassVar[tuple[int, int | None]] = (1, None)

    def __init__(self, name: str, config: NodeConfig):
        TreeNode.__init__(self, name, config)
        self.children: list[TreeNode] = []

    def add_child(self, child: TreeNode) -> None:
        self.children.append(child)

    def halt_child(self, index: int) -> None:
        child = self.children[index]
        if child._status is RUNNING:
            child.halt_node()
        child.reset_status()

    def reset_children(self) -> None:
        """Halt the RUNNING children, then set every child IDLE (BT.CPP resetChildren)."""
        for child in self.children:
            status = child._status
            if status is IDLE:
                continue
            if status is RUNNING:
                child.halt_node()
                child.reset_status()
            elif child._observer is None:
                child._status = IDLE  # reset_status() without the call: nobody to tell
            else:
                child.reset_status()

    halt_children = reset_children

    def halt(self) -> None:
        self.reset_children()
        self.reset_status()


class DecoratorNode(TreeNode):
    """A node with exactly one child in `self.child`."""

    node_type = NodeType.DECORATOR
    children_range = (1, 1)
    # Attached by the builder (a decorator of a built tree always has its one child); None
    # only while the tree is being built, which is when `add_child` and `children` look.
    child: TreeNode

    def __init__(self, name: str, config: NodeConfig):
        super().__init__(name, config)
        self.child = None  # type: ignore[assignment]

    @property
    def children(self) -> list[TreeNode]:
        return [] if self.child is None else [self.child]

    def add_child(self, child: TreeNode) -> None:
        if self.child is not None:
            raise LogicError(f"decorator '{self.path}' already has a child")
        self.child = child

    def reset_child(self) -> None:
        child = self.child
        status = child._status
        if status is IDLE:
            return
        if status is RUNNING:
            child.halt_node()
            child.reset_status()
        elif child._observer is None:
            child._status = IDLE  # reset_status() without the call: nobody to tell
        else:
            child.reset_status()

    halt_child = reset_child

    def halt(self) -> None:
        self.reset_child()
        self.reset_status()


class SimpleActionNode(SyncActionNode):
    """Action backed by a function `fn(node) -> NodeStatus` (register_simple_action)."""

    _function: ClassVar[Callable[[TreeNode], NodeStatus]]

    def tick(self) -> NodeStatus:
        return type(self)._function(self)


class SimpleConditionNode(ConditionNode):
    """Condition backed by a function `fn(node) -> NodeStatus` (register_simple_condition)."""

    _function: ClassVar[Callable[[TreeNode], NodeStatus]]

    def tick(self) -> NodeStatus:
        return type(self)._function(self)
