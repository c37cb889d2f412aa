"""A created tree as BehaviorTree.CPP 4.10 describes it to Groot2 (WriteTreeToXML).

Both the `.btlog` file and the live Groot2 publisher embed this XML: one <BehaviorTree>
per SubTree instance (BT.CPP's `tree.subtrees`), every node with `name` and `_uid`, SubTree
nodes with their instance path `_fullpath`, the ports as the XML wrote them (defaults
filled in), the pre/post conditions, then the TreeNodesModel of every registered node.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, TypeGuard

from .._config import CONDITION_ATTRIBUTES
from .._model_xml import XmlNode, print_xml, tree_nodes_model_element
from .._ports import PortDirection, blackboard_pointer
from .._status import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, NodeType

if TYPE_CHECKING:
    from .._blackboard import Blackboard
    from .._node import TreeNode
    from .._tree import Tree
    from ..decorators.subtree import SubTreeNode

# The numbers BT.CPP gives the statuses on the wire and in .btlog files.
STATUS_CODES = {IDLE: 0, RUNNING: 1, SUCCESS: 2, FAILURE: 3, SKIPPED: 4}
_RESERVED = frozenset({"ID", "name"})


@dataclass
class SubtreeInstance:
    """One instantiated BehaviorTree (BT.CPP's Tree::Subtree)."""

    tree_id: str
    path: str  # BT.CPP's instance_name: "" for the main tree, "Fix::2", "Outer::2/Inner::4"
    blackboard: Blackboard
    nodes: list[TreeNode] = field(default_factory=list)  # in creation (uid) order

    @property
    def key(self) -> str:
        """The name Groot2 asks for this instance's blackboard by."""
        return self.path or self.tree_id


def is_subtree(node: TreeNode) -> TypeGuard[SubTreeNode]:
    return node.config.manifest.type is NodeType.SUBTREE


def subtree_instances(tree: Tree) -> list[SubtreeInstance]:
    """The instances in BT.CPP's order: the main tree, then each SubTree as it was created."""
    main = SubtreeInstance(tree.tree_id, "", tree.root_blackboard)
    instances = [main]
    stack: list[tuple[TreeNode, SubtreeInstance]] = [(tree.root, main)]
    while stack:
        node, instance = stack.pop()
        instance.nodes.append(node)
        if is_subtree(node):
            body = SubtreeInstance(node.subtree_id, subtree_path(node, instance.path),
                                   node.subtree_blackboard)  # fmt: skip
            instances.append(body)
            if node.child is not None:
                stack.append((node.child, body))
            continue
        stack.extend((child, instance) for child in reversed(children_of(node)))
    return instances


def children_of(node: TreeNode) -> list[TreeNode]:
    return getattr(node, "children", None) or []


def subtree_path(node: SubTreeNode, parent_path: str) -> str:
    """BT.CPP's path of a SubTree instance: its `name`, else `ID::uid`, under its parent's."""
    attributes = node.config.attributes
    segment = attributes.get("name", f"{node.subtree_id}::{node.uid}")
    return f"{parent_path}/{segment}" if parent_path else segment


def port_attributes(node: TreeNode) -> list[tuple[str, str]]:
    """The node's ports as BT.CPP keeps them: inputs (XML or default), then outputs."""
    attributes = node.config.attributes
    if is_subtree(node):
        return [(k, v) for k, v in attributes.items() if k[:1].isalpha() and k not in _RESERVED]
    inputs: list[tuple[str, str]] = []
    outputs: list[tuple[str, str]] = []
    for port in node.config.manifest.ports.values():
        raw = attributes.get(port.name)
        default = port.default_as_text()
        if port.direction is not PortDirection.OUTPUT:
            value = raw if raw is not None else default
            if value is not None and (raw is not None or value != ""):
                inputs.append((port.name, value))
        elif raw is not None:
            outputs.append((port.name, raw))
        elif default and blackboard_pointer(default) is not None:
            outputs.append((port.name, default))
    return inputs + outputs


def node_element(node: TreeNode, path: str, add_metadata: bool) -> XmlNode:
    attributes: list[tuple[str, str]]
    if is_subtree(node):
        attributes = [("ID", node.subtree_id)]
        if add_metadata:
            attributes.append(("_fullpath", path))
    else:
        attributes = [("name", node.name)]
    if add_metadata:
        attributes.append(("_uid", str(node.uid)))
    attributes += port_attributes(node)
    written = node.config.attributes
    attributes += [(c, written[c]) for c in CONDITION_ATTRIBUTES if c in written]
    return XmlNode(node.registration_id, attributes)


def tree_element(instances: list[SubtreeInstance], add_metadata: bool = True) -> list[XmlNode]:
    """One <BehaviorTree> per instance; SubTree nodes stand alone (their body is its own)."""
    paths = {}
    for parent in instances:
        for node in parent.nodes:
            if is_subtree(node):
                paths[id(node)] = subtree_path(node, parent.path)
    elements = []
    for instance in instances:
        tree_xml = XmlNode("BehaviorTree", [("ID", instance.tree_id),
                                            ("_fullpath", instance.path)])  # fmt: skip
        stack = [(instance.nodes[0], tree_xml)]
        while stack:
            node, parent_xml = stack.pop()
            element = parent_xml.add(node_element(node, paths.get(id(node), ""), add_metadata))
            if not is_subtree(node):
                stack.extend((child, element) for child in reversed(children_of(node)))
        elements.append(tree_xml)
    return elements


def write_tree_xml(tree: Tree, add_metadata: bool = True, add_builtin_models: bool = True) -> str:
    """WriteTreeToXML(tree, add_metadata, add_builtin_models), printed as tinyxml2 does."""
    root = XmlNode("root", [("BTCPP_format", "4")])
    for element in tree_element(subtree_instances(tree), add_metadata):
        root.add(element)
    manifests = dict(tree.manifests) or {n.registration_id: n.config.manifest for n in tree}
    models = [m for m in manifests.values() if add_builtin_models or not m.builtin]
    root.add(tree_nodes_model_element(models))
    return print_xml(root)
