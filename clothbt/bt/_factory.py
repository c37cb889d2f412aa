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
from ._errors import RegistrationError, TreeLoadError
from ._manifest import NodeManifest
from ._model_xml import read_tree_nodes_model, write_tree_nodes_model
from ._node import SimpleActionNode, SimpleConditionNode, TreeNode
from ._ports import PortInfo
from ._status import NodeStatus, NodeType
from ._tree import Tree
from ._xml import parse_xml

RESERVED_PORT_NAMES = {"ID", "name", "_autoremap"}
MAX_INCLUDE_DEPTH = 32


class BehaviorTreeFactory:
    """Registry of node types and tree definitions; creates trees.

    Every BehaviorTree.CPP 4 built-in node is registered on construction.
    """

    def __init__(self) -> None:
        self._manifests: dict[str, NodeManifest] = {}
        self._trees: dict[str, TreeDefinition] = {}
        self._subtree_models: dict[str, NodeManifest] = {}
        self._enums: dict[str, int] = {}
        self._main_tree: str | None = None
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

    def unregister(self, node_id: str) -> None:
        self._manifests.pop(node_id, None)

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
        return self._register_document(xml_text, None, ())

    def register_behavior_tree_from_file(self, path: str | Path) -> list[str]:
        return self._register_file(Path(path), (), None, None)

    def _register_file(
        self, path: Path, chain: tuple[Path, ...], parent: str | None, line: int | None
    ) -> list[str]:
        resolved = path.resolve()
        if resolved in chain:
            raise TreeLoadError(f"<include> cycle: {path}", file=parent, line=line)
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise TreeLoadError(f"file not found: {path}", file=parent, line=line) from None
        except (OSError, UnicodeDecodeError) as exc:
            raise TreeLoadError(f"cannot read {path}: {exc}", file=parent, line=line) from None
        return self._register_document(text, str(path), (*chain, resolved))

    def _register_document(self, text: str, file: str | None, chain: tuple) -> list[str]:
        root = parse_xml(text, file)
        if root.tag != "root":
            raise TreeLoadError(f"the root element must be <root>, not <{root.tag}>",
                                file=file, line=root.line)  # fmt: skip
        version = root.attrib.get("BTCPP_format", "4")
        if version != "4":
            raise TreeLoadError(
                f'BTCPP_format="{version}" is not supported: clothbt reads BehaviorTree.CPP 4 '
                'files (<root BTCPP_format="4">)', file=file, line=root.line,
            )  # fmt: skip
        if len(chain) > MAX_INCLUDE_DEPTH:
            raise TreeLoadError("includes are nested too deeply", file=file, line=root.line)
        registered: list[str] = []
        base = Path(file).parent if file else Path.cwd()
        pending: dict[str, TreeDefinition] = {}
        for element in root.children:
            if element.tag == "include":
                include = element.attrib.get("path")
                if not include:
                    raise TreeLoadError("<include> needs a path attribute",
                                        file=file, line=element.line)  # fmt: skip
                registered += self._register_file(base / include, chain, file, element.line)
            elif element.tag == "BehaviorTree":
                tree_id = element.attrib.get("ID")
                if not tree_id:
                    trees = [c for c in root.children if c.tag == "BehaviorTree"]
                    if len(trees) > 1:
                        raise TreeLoadError("<BehaviorTree> needs an ID attribute",
                                            file=file, line=element.line)  # fmt: skip
                    tree_id = "MainTree"
                existing = pending.get(tree_id) or self._trees.get(tree_id)
                # Loading the same file (or text) again replaces its trees.
                if tree_id in pending or (existing is not None and existing.file != file):
                    previous = existing.file or "text"
                    raise TreeLoadError(
                        f"BehaviorTree '{tree_id}' is defined twice (first in {previous})",
                        file=file, line=element.line,
                    )  # fmt: skip
                pending[tree_id] = TreeDefinition(tree_id, element, file)
                registered.append(tree_id)
            elif element.tag == "TreeNodesModel":
                for model in read_tree_nodes_model(element, file):
                    if model.type is NodeType.SUBTREE:
                        self._subtree_models[model.id] = model
            else:
                raise TreeLoadError(
                    f"unexpected element <{element.tag}> under <root>; expected <BehaviorTree>, "
                    "<include> or <TreeNodesModel>", file=file, line=element.line,
                )  # fmt: skip
        self._trees.update(pending)
        main = root.attrib.get("main_tree_to_execute")
        if not chain or len(chain) == 1:
            own = [t for t in pending]
            if main:
                self._main_tree = main
            elif len(own) == 1:
                self._main_tree = own[0]
            elif own:
                self._main_tree = None
        return registered

    def registered_behavior_trees(self) -> list[str]:
        return list(self._trees)

    def clear_registered_behavior_trees(self) -> None:
        self._trees.clear()
        self._subtree_models.clear()
        self._main_tree = None

    # -- tree creation -----------------------------------------------------------------
    def create_tree(
        self, tree_id: str | None = None, blackboard: Blackboard | None = None,
        clock: Clock | None = None, services: Any = None,
    ) -> Tree:  # fmt: skip
        """Instantiate a registered tree (default: the main tree of the last document).

        `services` is handed to every node as `node.services` (the application's context:
        clothbt's runner passes the robot, sensors and controllers there).
        """
        if tree_id is None:
            tree_id = self._main_tree
            if tree_id is None:
                raise TreeLoadError(
                    "several BehaviorTrees are defined and none is chosen: set "
                    "main_tree_to_execute on <root> or pass the tree ID"
                )
        if tree_id not in self._trees:
            known = ", ".join(self._trees) or "none"
            raise TreeLoadError(f"BehaviorTree '{tree_id}' is not registered (known: {known})"
                                + close_matches(tree_id, self._trees))  # fmt: skip
        blackboard = blackboard if blackboard is not None else Blackboard()
        context = TreeContext(clock, self._enums, services)
        from .scripting import parse_script

        builder = TreeBuilder(self._manifests, self._trees, self._subtree_models, context,
                              parse_script)  # fmt: skip
        root = builder.build(tree_id, blackboard)
        tree = Tree(root, builder.nodes, blackboard, context, tree_id)
        tree.manifests = dict(self._manifests)  # BT.CPP's tree.manifests (Groot2's model)
        return tree

    def create_tree_from_text(
        self, xml_text: str, blackboard: Blackboard | None = None, clock: Clock | None = None,
        services: Any = None,
    ) -> Tree:  # fmt: skip
        self.register_behavior_tree_from_text(xml_text)
        return self.create_tree(None, blackboard, clock, services)

    def create_tree_from_file(
        self, path: str | Path, blackboard: Blackboard | None = None, clock: Clock | None = None,
        services: Any = None,
    ) -> Tree:  # fmt: skip
        self.register_behavior_tree_from_file(path)
        try:
            return self.create_tree(None, blackboard, clock, services)
        except TreeLoadError as exc:
            raise exc.located(file=str(path)) from None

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
        ports[port.name] = port
    return ports
