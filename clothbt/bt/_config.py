"""Per-node configuration built by the factory: port bindings, conditions, tree context."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from ._clock import Clock, WallClock
from ._limits import DEFAULT_LIMITS, LoadLimits
from ._status import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, NodeStatus

if TYPE_CHECKING:
    from ._blackboard import Blackboard
    from ._manifest import NodeManifest
    from ._node import TreeNode
    from ._xml import XmlDocument


class TreeContext:
    """State shared by every node of one tree: clock, wake-up signal, scripting enums."""

    __slots__ = ("_script_cache", "clock", "enums", "limits", "next_deadline", "services",
                 "wake_up")  # fmt: skip

    def __init__(
        self, clock: Clock | None = None, enums: Mapping[str, int] | None = None,
        services: Any = None, limits: LoadLimits = DEFAULT_LIMITS,
    ):  # fmt: skip
        self.clock: Clock = clock if clock is not None else WallClock()
        self.limits = limits
        self.enums: dict[str, int] = dict(enums or {})
        # Whatever the application gives its nodes (clothbt's runner: the robot context).
        self.services = services
        self.wake_up = False
        self.next_deadline: float | None = None
        self._script_cache: dict[str, Any] = {}

    def request_wake_up_at(self, time_s: float) -> None:
        if self.next_deadline is None or time_s < self.next_deadline:
            self.next_deadline = time_s

    def script_environment(self, blackboard: Blackboard) -> Any:
        from .scripting import ScriptEnvironment

        return ScriptEnvironment(blackboard, self.enums)

    def compile_script(self, source: str) -> Any:
        """Scripts read from the blackboard at run time are compiled once per text."""
        script = self._script_cache.get(source)
        if script is None:
            from .scripting import parse_script

            script = parse_script(source)
            self._script_cache[source] = script
        return script


class InputBinding:
    """Where an input port's value comes from: a constant (`key` None) or a blackboard key.

    `convert` turns a string read from the blackboard into the port's type; `check` (the
    port's constraint, when it declares one) says why a blackboard value is not allowed.
    A constant was converted and checked when the tree loaded.
    """

    __slots__ = ("check", "convert", "key", "value")

    def __init__(
        self, key: str | None, value: Any = None, convert: Callable | None = None,
        check: Callable[[Any], str | None] | None = None,
    ):  # fmt: skip
        self.key = key
        self.value = value
        self.convert = convert
        self.check = check


class Conditions:
    """Compiled pre/post-condition scripts of one node (BT.CPP 4 semantics)."""

    __slots__ = ("env", "failure_if", "on_failure", "on_halted", "on_success", "post",
                 "skip_if", "success_if", "while_")  # fmt: skip

    def __init__(self, env: Any, scripts: Mapping[str, Any]):
        self.env = env
        self.failure_if = scripts.get("_failureIf")
        self.success_if = scripts.get("_successIf")
        self.skip_if = scripts.get("_skipIf")
        self.while_ = scripts.get("_while")
        self.on_success = scripts.get("_onSuccess")
        self.on_failure = scripts.get("_onFailure")
        self.on_halted = scripts.get("_onHalted")
        self.post = scripts.get("_post")

    def check_pre(self, node: TreeNode) -> NodeStatus | None:
        """A status that replaces tick(), or None to tick normally."""
        status = node._status
        env = self.env
        if status is IDLE or status is SKIPPED:
            if self.failure_if is not None and self.failure_if.evaluate_condition(env):
                return FAILURE
            if self.success_if is not None and self.success_if.evaluate_condition(env):
                return SUCCESS
            if self.skip_if is not None and self.skip_if.evaluate_condition(env):
                return SKIPPED
            if self.while_ is not None and not self.while_.evaluate_condition(env):
                return SKIPPED
        elif (
            status is RUNNING
            and self.while_ is not None
            and not self.while_.evaluate_condition(env)
        ):
            node.halt_node()
            return SKIPPED
        return None

    def run_post(self, node: TreeNode, status: NodeStatus) -> None:
        env = self.env
        if status is SUCCESS:
            if self.on_success is not None:
                self.on_success.evaluate(env)
        elif status is FAILURE and self.on_failure is not None:
            self.on_failure.evaluate(env)
        if self.post is not None:
            self.post.evaluate(env)

    def run_on_halted(self, node: TreeNode) -> None:
        if self.on_halted is not None:
            self.on_halted.evaluate(self.env)


PRE_CONDITIONS = ("_failureIf", "_successIf", "_skipIf", "_while")
POST_CONDITIONS = ("_onSuccess", "_onFailure", "_onHalted", "_post")
CONDITION_ATTRIBUTES = PRE_CONDITIONS + POST_CONDITIONS


_NO_ATTRIBUTES: Mapping[str, str] = MappingProxyType({})
# The bindings of a node without ports (shared: nothing writes them).
NO_INPUTS: Mapping[str, InputBinding] = MappingProxyType({})
NO_OUTPUTS: Mapping[str, str] = MappingProxyType({})


class NodeConfig:
    """Everything a node instance is configured with (built by the factory).

    The node's path is made when first asked for (most never are): from its parent's
    path (`parent`: the parent's NodeConfig, or the text that starts the path) and its
    name, with `[index]` where siblings share a name (`element` holds the XML of a node's
    children, for its children's paths).
    """

    __slots__ = ("_child_segments", "_index", "_name", "_parent", "_path", "blackboard",
                 "conditions", "context", "document", "element", "inputs", "manifest",
                 "outputs", "uid")  # fmt: skip
    _child_segments: list[str]  # made by the first _segment() call

    def __init__(
        self, blackboard: Blackboard, manifest: NodeManifest, context: TreeContext,
        path: str | None = "", uid: int = 0, document: XmlDocument | None = None,
        inputs: Mapping[str, InputBinding] = NO_INPUTS, outputs: Mapping[str, str] = NO_OUTPUTS,
        parent: NodeConfig | str = "", index: int | None = None, name: str = "",
        element: Any = None,
    ):  # fmt: skip
        self.blackboard = blackboard
        self.manifest = manifest
        self.context = context
        self._path = path
        self._parent = parent
        self._index = index
        self._name = name
        self.element = element  # its XML element (an xml.etree Element) in `document`
        self.uid = uid
        self.document = document
        # Where each input port reads from, and the key each output port writes (the
        # builder's dicts; read-only empty ones for a node without ports).
        self.inputs: Any = inputs
        self.outputs: Any = outputs
        self.conditions: Conditions | None = None

    @property
    def registration_id(self) -> str:
        return self.manifest.id

    @property
    def file(self) -> str | None:
        """The tree file the node was written in (None: text)."""
        return None if self.document is None else self.document.file

    @property
    def line(self) -> int | None:
        """The line of the node's element (looked up when asked: most never are)."""
        document, element = self.document, self.element
        return None if document is None or element is None else document.line(element)

    @property
    def attributes(self) -> Mapping[str, str]:
        """The XML attributes as written (Groot2's tree XML repeats them)."""
        element = self.element
        return _NO_ATTRIBUTES if element is None else element.attrib

    @property
    def path(self) -> str:
        """The node's names from the root: ``Main/Sequence/Script[0]``."""
        path = self._path
        if path is None:
            parent = self._parent
            if isinstance(parent, str):
                path = f"{parent}/{self._name}"
            else:
                segment = self._name if self._index is None else parent._segment(self._index)
                path = f"{parent.path}/{segment}"
            self._path = path
        return path

    @path.setter
    def path(self, value: str) -> None:
        self._path = value

    def _segment(self, index: int) -> str:
        """The path segment of this node's child number `index`."""
        try:
            segments = self._child_segments
        except AttributeError:  # first use: not set at construction (most never need it)
            segments = self._child_segments = sibling_segments(self.element)
        return segments[index]


EXPLICIT_TAGS = frozenset({"Action", "Condition", "Control", "Decorator", "SubTree"})


def sibling_segments(children: Iterable[Any]) -> list[str]:
    """Path segments of siblings: the name, with [index] where siblings share a name."""
    names = []
    for child in children:
        attrib = child.attrib
        name = attrib.get("name")
        if name is None:
            name = attrib.get("ID", child.tag) if child.tag in EXPLICIT_TAGS else child.tag
        names.append(name)
    seen: set[str] = set()
    duplicated: set[str] = set()
    for n in names:
        (duplicated if n in seen else seen).add(n)
    if not duplicated:
        return names
    return [f"{n}[{i}]" if n in duplicated else n for i, n in enumerate(names)]
