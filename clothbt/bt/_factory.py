"""BehaviorTreeFactory: the node registry, tree definitions, and tree creation."""

from __future__ import annotations

import enum
import inspect
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from ._blackboard import Blackboard
from ._builder import TreeBuilder, TreeDefinition, close_matches
from ._clock import Clock
from ._config import TreeContext
from ._convert import make_converter
from ._documents import DocumentLoader, MainTreeChoice
from ._errors import RegistrationError, TreeLoadError
from ._limits import DEFAULT_LIMITS, LoadLimits
from ._manifest import NodeManifest
from ._model_xml import write_tree_nodes_model
from ._node import SimpleActionNode, SimpleConditionNode, TreeNode
from ._plain_nodes import plain_entry
from ._ports import PortInfo, blackboard_pointer
from ._status import NodeStatus
from ._tree import Tree

RESERVED_PORT_NAMES = {"ID", "name", "_autoremap"}


class BehaviorTreeFactory:
    """Registry of node types and tree definitions; creates trees.

    Every BehaviorTree.CPP 4 built-in node is registered on construction.
    """

    def __init__(self, limits: LoadLimits | None = None) -> None:
        # What a tree file may ask of the loader (sizes, depths, includes): see LoadLimits.
        self.limits = limits if limits is not None else DEFAULT_LIMITS
        self._manifests: dict[str, NodeManifest] = {}
        self._plain_nodes: dict[str, tuple] = {}  # the builder's fast path (plain_entry)
        self._trees: dict[str, TreeDefinition] = {}
        self._subtree_models: dict[str, NodeManifest] = {}
        self._enums: dict[str, int] = {}
        self._main = MainTreeChoice(None)
        self._origin = "builtin"
        self.plugin_errors: list[Any] = []
        from ._builtins import register_builtins

        register_builtins(self)
        self._origin = "user"

    # -- node registration -------------------------------------------------------------
    def register_node_type(
        self, node_class: type[TreeNode], ID: str | None = None, *,
        description: str | None = None, origin: str | None = None,
    ) -> NodeManifest:  # fmt: skip
        """Register a TreeNode subclass; its ID defaults to the class name."""
        if not (inspect.isclass(node_class) and issubclass(node_class, TreeNode)):
            raise RegistrationError(
                f"{node_class!r} is not a TreeNode subclass (SyncActionNode, "
                "StatefulActionNode, ConditionNode, ControlNode or DecoratorNode)"
            )
        node_id = ID or node_class.__name__
        if description is None:
            doc = inspect.getdoc(node_class) or ""
            description = doc.split("\n\n")[0].replace("\n", " ") if node_class.__doc__ else ""
        manifest = NodeManifest(
            node_id, node_class.node_type, _ports_of(node_class, node_id), node_class,
            description, origin or self._origin, node_class.children_range,
            builtin=self._origin == "builtin",
        )  # fmt: skip
        self._add_manifest(manifest)
        return manifest

    def register_simple_action(
        self, ID: str, function: Callable[[TreeNode], NodeStatus],
        ports: Iterable[PortInfo] = (), *, description: str = "",
    ) -> NodeManifest:  # fmt: skip
        """Register `function(node) -> NodeStatus` as a synchronous action."""
        return self._register_simple(SimpleActionNode, ID, function, ports, description)

    def register_simple_condition(
        self, ID: str, function: Callable[[TreeNode], NodeStatus],
        ports: Iterable[PortInfo] = (), *, description: str = "",
    ) -> NodeManifest:  # fmt: skip
        """Register `function(node) -> NodeStatus` as a condition."""
        return self._register_simple(SimpleConditionNode, ID, function, ports, description)

    def _register_simple(self, base, node_id, function, ports, description) -> NodeManifest:
        if not callable(function):
            raise RegistrationError(f"'{node_id}': {function!r} is not callable")
        port_list = list(ports)
        node_class = type(
            node_id, (base,),
            {"_function": staticmethod(function),
             "provided_ports": classmethod(lambda cls: list(port_list))},
        )  # fmt: skip
        return self.register_node_type(node_class, node_id, description=description)

    def _add_manifest(self, manifest: NodeManifest) -> None:
        existing = self._manifests.get(manifest.id)
        if existing is not None:
            raise RegistrationError(
                f"node ID '{manifest.id}' is already registered (from {existing.origin}); "
                f"cannot register it again (from {manifest.origin})"
            )
        self._manifests[manifest.id] = manifest
        entry = plain_entry(manifest)
        if entry is not None:
            self._plain_nodes[manifest.id] = entry

    def unregister(self, node_id: str) -> None:
        self._manifests.pop(node_id, None)
        self._plain_nodes.pop(node_id, None)

    @property
    def manifests(self) -> dict[str, NodeManifest]:
        return dict(self._manifests)

    # -- scripting enums ---------------------------------------------------------------
    def register_scripting_enum(self, name: str, value: int) -> None:
        self._enums[name] = int(value)

    def register_scripting_enums(self, enum_class: type[enum.Enum]) -> None:
        for member in enum_class:
            self.register_scripting_enum(member.name, int(member.value))

    # -- tree definitions --------------------------------------------------------------
    def register_behavior_tree_from_text(self, xml_text: str) -> list[str]:
        return DocumentLoader(self).load_text(xml_text)

    def register_behavior_tree_from_file(self, path: str | Path) -> list[str]:
        return DocumentLoader(self).load_file(Path(path))

    def registered_behavior_trees(self) -> list[str]:
        return list(self._trees)

    def clear_registered_behavior_trees(self) -> None:
        self._trees.clear()
        self._subtree_models.clear()
        self._main = MainTreeChoice(None)

    # -- tree creation -----------------------------------------------------------------
    def create_tree(
        self, tree_id: str | None = None, blackboard: Blackboard | None = None,
        clock: Clock | None = None, services: Any = None,
    ) -> Tree:  # fmt: skip
        """Instantiate a registered tree (default: the main tree of the last document).

        `services` is handed to every node as `node.services` (the application's context:
        clothbt's runner passes the robot, sensors and controllers there).
        """
        tree_id = self._chosen_tree(tree_id, None)
        assert tree_id is not None
        blackboard = blackboard if blackboard is not None else Blackboard()
        context = TreeContext(clock, self._enums, services, self.limits)
        builder = self._builder(context, None)
        builder.measure(tree_id)
        root = builder.build(tree_id, blackboard)
        assert root is not None
        tree = Tree(root, builder.nodes, blackboard, context, tree_id)
        tree.manifests = dict(self._manifests)  # BT.CPP's tree.manifests (Groot2's model)
        return tree

    def _builder(self, context: TreeContext, problems: list[TreeLoadError] | None) -> TreeBuilder:
        from .scripting import parse_script

        return TreeBuilder(self._manifests, self._trees, self._subtree_models, context,
                           parse_script, problems, self._plain_nodes)  # fmt: skip

    def _chosen_tree(self, tree_id: str | None, problems: list[TreeLoadError] | None) -> str | None:
        """The tree to create: `tree_id`, else the loaded document's main tree."""
        main = self._main
        if tree_id is not None:
            if tree_id in self._trees:
                return tree_id
            known = ", ".join(self._trees) or "none"
            error = TreeLoadError(
                f"BehaviorTree '{tree_id}' is not registered (known: {known})"
                + close_matches(tree_id, self._trees),
                file=main.file,
            )  # fmt: skip
        elif not self._trees:
            error = TreeLoadError(
                'no <BehaviorTree> is defined; add <BehaviorTree ID="Main"> ... </BehaviorTree>',
                file=main.file, line=main.line,
            )  # fmt: skip
        elif main.tree_id is None:
            error = TreeLoadError(
                "several BehaviorTrees are defined and none is chosen ("
                + ", ".join(main.candidates or self._trees)
                + '); write main_tree_to_execute="ID" on <root>, or pass the tree ID '
                "(clothbt run --tree ID)", file=main.file, line=main.line,
            )  # fmt: skip
        elif main.tree_id not in self._trees:
            known = ", ".join(self._trees) or "none"
            error = TreeLoadError(
                f"main_tree_to_execute=\"{main.tree_id}\" names no BehaviorTree (defined: "
                f"{known})" + (close_matches(main.tree_id, self._trees)
                               or "; write the ID of one of them"),
                file=main.file, line=main.line,
            )  # fmt: skip
        else:
            return main.tree_id
        if problems is None:
            raise error
        problems.append(error)
        return None

    def create_tree_from_text(
        self, xml_text: str, blackboard: Blackboard | None = None, clock: Clock | None = None,
        services: Any = None,
    ) -> Tree:  # fmt: skip
        self.register_behavior_tree_from_text(xml_text)
        return self.create_tree(None, blackboard, clock, services)

    def create_tree_from_file(
        self, path: str | Path, blackboard: Blackboard | None = None, clock: Clock | None = None,
        services: Any = None, *, tree_id: str | None = None,
    ) -> Tree:  # fmt: skip
        """Load `path` (with its includes) and create its main tree, or `tree_id`.

        Raises TreeLoadError with the first problem `check_file(path, tree_id)` reports.
        """
        self.register_behavior_tree_from_file(path)
        try:
            return self.create_tree(tree_id, blackboard, clock, services)
        except TreeLoadError as exc:
            raise exc.located(file=str(path)) from None

    def check_file(self, path: str | Path, tree_id: str | None = None) -> list[TreeLoadError]:
        """Every problem of the tree file `path`, each with its file and line.

        What `create_tree_from_file(path, tree_id=tree_id)` rejects before the first tick
        (its error is the first problem of this list), and the problems of the file's other
        trees. The factory's registered trees are left as they were.
        """
        from ._validate import check_file

        return check_file(self, Path(path), tree_id)

    # -- models ------------------------------------------------------------------------
    def tree_nodes_model_xml(self, include_builtin: bool = False) -> str:
        """The Groot2 <TreeNodesModel> of the registered nodes (user nodes by default)."""
        return write_tree_nodes_model(self._manifests.values(), include_builtin)

    # -- plugins -----------------------------------------------------------------------
    def load_entry_point_plugins(self, group: str = "clothbt.nodes") -> list[Any]:
        """Register the nodes of installed packages; returns the failures (also kept in
        `plugin_errors`). A broken plugin does not stop the others."""
        from ._plugins import load_entry_points

        return load_entry_points(self, group)

    def load_plugin_directory(self, directory: str | Path) -> list[Any]:
        from ._plugins import load_directory

        return load_directory(self, Path(directory))


def _ports_of(node_class: type[TreeNode], node_id: str) -> dict[str, PortInfo]:
    try:
        declared = list(node_class.provided_ports())
    except Exception as exc:
        raise RegistrationError(f"'{node_id}': provided_ports() raised {exc!r}") from exc
    ports: dict[str, PortInfo] = {}
    for port in declared:
        if not isinstance(port, PortInfo):
            raise RegistrationError(
                f"'{node_id}': provided_ports() must return InputPort/OutputPort/"
                f"BidirectionalPort declarations, got {port!r}"
            )
        if port.name in RESERVED_PORT_NAMES or port.name.startswith("_"):
            raise RegistrationError(f"'{node_id}': port name '{port.name}' is reserved")
        if port.name in ports:
            raise RegistrationError(f"'{node_id}': port '{port.name}' is declared twice")
        _check_default(node_id, port)
        ports[port.name] = port
    return ports


def _check_default(node_id: str, port: PortInfo) -> None:
    """A declared default must satisfy the port's own constraint."""
    if not port.has_default or (port.range is None and port.choices is None):
        return
    value = port.default
    if isinstance(value, str) and blackboard_pointer(value) is None:
        try:
            value = make_converter(port.type)(value)
        except (ValueError, TypeError) as exc:
            raise RegistrationError(f"'{node_id}': default of port '{port.name}': {exc}") from None
    elif isinstance(value, str):
        return  # a {key}: checked when the node reads it
    problem = port.violation(value)
    if problem is not None:
        raise RegistrationError(f"'{node_id}': the default of port '{port.name}' {problem}")
