"""The builder's fast path: the descendants of a node that are plain elements.

A plain element is the compact tag of a registered node type without ports (not a
SubTree), with no attributes and a valid number of children: nothing to check, convert
or bind. Most elements of a tree are, and building them is most of a load, so here they
are built in one loop with no Python call per node. A node whose class keeps the
__init__ of TreeNode or ControlNode gets that __init__'s attributes set here, and no
NodeConfig: it keeps what one is made of, and `node.config` makes it when first asked
(`_ConfigWhenAsked` in _node.py; allocating a NodeConfig per node was a quarter of a
load). A class with its own __init__ (or construction) is called with a whole NodeConfig.
Every other element goes to `TreeBuilder._build_node`, which checks and reports
everything. tests/bt/test_plain_nodes.py checks that both paths give the same nodes.
"""

from __future__ import annotations

import types
from collections.abc import Callable, Iterator, Mapping
from typing import TYPE_CHECKING, Any

from ._config import NO_INPUTS, NO_OUTPUTS, NodeConfig
from ._node import ControlNode, TreeNode
from ._status import IDLE, NodeType

if TYPE_CHECKING:
    from xml.etree.ElementTree import Element

    from ._blackboard import Blackboard
    from ._builder import TreeBuilder
    from ._manifest import NodeManifest
    from ._xml import XmlDocument

_TREE_NODE_INIT = TreeNode.__init__
_CONTROL_NODE_INIT = ControlNode.__init__
_LEAF, _CONTROL = 1, 2  # how the loop makes a node: TreeNode's or ControlNode's __init__


def plain_entry(manifest: NodeManifest) -> tuple | None:
    """What the loop needs of a node type it builds: (manifest, class or builder, its
    __init__ or None, min and max children, the class's `_plain_kind`); None for a type
    it does not build (ports, SubTree)."""
    builder = manifest.builder
    if manifest.ports or manifest.type is NodeType.SUBTREE or builder is None:
        return None
    init = getattr(builder, "__init__", None)
    if not (
        isinstance(builder, type)
        and type(builder).__call__ is type.__call__  # calling it is __new__ then __init__
        and builder.__new__ is object.__new__
        and isinstance(init, types.FunctionType)
    ):
        init = None  # a factory function, or a class made in its own way: called as is
    low, high = manifest.children_range
    how = _CONTROL if init is _CONTROL_NODE_INIT else _LEAF if init is _TREE_NODE_INIT else 0
    return manifest, builder, init, low, high, getattr(builder, "_plain_kind", False), how


def plain_entries(manifests: Mapping[str, NodeManifest]) -> dict[str, tuple]:
    """plain_entry() of each manifest that has one, by ID."""
    entries = {node_id: plain_entry(manifest) for node_id, manifest in manifests.items()}
    return {node_id: entry for node_id, entry in entries.items() if entry is not None}


def build_descendants(
    builder: TreeBuilder, node: TreeNode, blackboard: Blackboard, stack: tuple[str, ...],
    doc: XmlDocument | None,
) -> None:  # fmt: skip
    """Build the descendants of `node`, depth first (`builder.nodes` in preorder, as
    BT.CPP creates them)."""
    plain = builder.plain
    context = builder.context
    append_node = builder.nodes.append
    new = object.__new__
    uid = builder._uid  # counted here, handed back around every call of _build_node
    # Each level: the parent (its NodeConfig, or a node of this loop whose config is made
    # when asked for), how to attach a child to it, its children still to build.
    pending: list[tuple[Any, Callable[[TreeNode], None], Iterator[tuple[int, Element]]]] = [
        (node.config, adder(node), enumerate(node.config.element))
    ]
    while pending:
        parent, add, children = pending[-1]
        for index, element in children:
            known = plain.get(element.tag)
            if known is not None and not element.keys():
                manifest, cls, init, low, high, plain_kind, how = known
                count = len(element)
                if low <= count and (high is None or count <= high):
                    uid += 1
                    name = element.tag
                    try:
                        if how:  # TreeNode.__init__'s attributes (ControlNode's: children)
                            child = new(cls)
                            child.name = name
                            child._status = IDLE
                            child._blackboard = blackboard
                            child._inputs = NO_INPUTS
                            child._observer = None
                            child._monitor = None
                            child._plain = plain_kind
                            # what its config is made of, when asked for (_ConfigWhenAsked)
                            child._config_parent = parent
                            child._config_index = index
                            child._config_element = element
                            child._config_uid = uid
                            child._config_manifest = manifest
                            if how is _CONTROL:
                                child.children = []
                        else:  # its own __init__ (or construction) gets a whole config
                            config = NodeConfig(blackboard, manifest, context, None, uid, doc,
                                                NO_INPUTS, NO_OUTPUTS, _config_of(parent),
                                                index, name, element)  # fmt: skip
                            if init is not None:
                                child = new(cls)
                                init(child, name, config)
                            else:
                                child = cls(name, config)
                    except Exception:  # reported by _build_node, which tries again
                        uid -= 1
                        child = _build(builder, uid, element, blackboard, parent, index, stack,
                                       doc)  # fmt: skip
                        uid = builder._uid
                        if child is not None:
                            add(child)
                        continue
                    append_node(child)
                    add(child)
                    if count:  # depth first: this child's children next
                        pending.append((child, adder(child), enumerate(element)))
                        break
                    continue
            child = _build(builder, uid, element, blackboard, parent, index, stack, doc)
            uid = builder._uid
            if child is not None:
                add(child)
        else:
            pending.pop()
    builder._uid = uid


def _config_of(parent: NodeConfig | TreeNode) -> NodeConfig:
    return parent if isinstance(parent, NodeConfig) else parent.config


def _build(
    builder: TreeBuilder, uid: int, element: Element, blackboard: Blackboard,
    parent: NodeConfig | TreeNode, index: int, stack: tuple[str, ...], doc: XmlDocument | None,
) -> TreeNode | None:  # fmt: skip
    """`TreeBuilder._build_node` (every check, every message), with the loop's uid."""
    builder._uid = uid
    return builder._build_node(element, blackboard, _config_of(parent), index, stack, doc)


def adder(node: TreeNode) -> Callable[[TreeNode], None]:
    """How to attach a child to `node` (a ControlNode's list append, without the call)."""
    if getattr(type(node), "add_child", None) is ControlNode.add_child:
        return node.children.append  # type: ignore[attr-defined]
    add_child: Callable[[TreeNode], None] = node.add_child  # type: ignore[attr-defined]
    return add_child
