"""TreeNodesModel as BehaviorTree.CPP 4.10 writes it (writeTreeNodesModelXML), and read back.

Written the way Groot2 receives it from BT.CPP: models sorted by ID, BT.CPP's C++ type
names (``int``, ``double``, ``std::string``, ``std::vector<double>``, ``BT::NodeStatus``,
``BT::AnyTypeAllowed``), built-in nodes left out unless asked for, the SubTree model with
its ``_autoremap`` port, a user node's description as ``<MetadataFields>``, printed as tinyxml2
prints (4-space indentation, empty elements closed with ``/>``).
"""

from __future__ import annotations

import enum
import typing
from collections.abc import Iterable
from types import GenericAlias
from typing import Any

from ._convert import type_from_name
from ._errors import TreeLoadError
from ._manifest import NodeManifest
from ._ports import NO_DEFAULT, PortDirection, PortInfo
from ._status import NodeStatus, NodeType
from ._xml import XmlElement

_KIND_TAGS = {t.value: t for t in NodeType}
_PORT_TAGS = {d.value: d for d in PortDirection}

ANY_TYPE = "BT::AnyTypeAllowed"
_SCALAR_NAMES: dict[Any, str] = {
    int: "int", float: "double", bool: "bool", str: "std::string",
    NodeStatus: "BT::NodeStatus", None: ANY_TYPE, Any: ANY_TYPE, object: ANY_TYPE,
}  # fmt: skip
_SEQUENCES = (list, tuple)

# Built-in ports that BT.CPP declares with another C++ type than the Python type implies
# (unsigned durations, the script port of ScriptCondition, BT::Any entries, the queues).
_BUILTIN_PORT_TYPES = {
    ("Delay", "delay_msec"): "unsigned int",
    ("Sleep", "msec"): "unsigned int",
    ("Timeout", "msec"): "unsigned int",
    ("ScriptCondition", "code"): ANY_TYPE,
    ("SkipUnlessUpdated", "entry"): "BT::Any",
    ("WaitValueUpdate", "entry"): "BT::Any",
    ("WasEntryUpdated", "entry"): "BT::Any",
    ("LoopBool", "queue"): ANY_TYPE,
    ("LoopDouble", "queue"): ANY_TYPE,
    ("LoopInt", "queue"): ANY_TYPE,
    ("LoopString", "queue"): ANY_TYPE,
}
# BT.CPP's SubTree model: the one port every SubTree node has.
SUBTREE_AUTOREMAP = PortInfo(
    "_autoremap", PortDirection.INPUT, bool, False,
    "If true, all the ports with the same name will be remapped",
)  # fmt: skip


def cxx_type_name(port_type: Any) -> str:
    """The name BT.CPP's demangle() gives the C++ equivalent of a Python port type."""
    name = _SCALAR_NAMES.get(port_type) if _hashable(port_type) else None
    if name is not None:
        return name
    origin = typing.get_origin(port_type)
    args = typing.get_args(port_type)
    if origin in _SEQUENCES:
        item = args[0] if args else None
        return f"std::vector<{cxx_type_name(item)}>"
    if origin is dict:
        key, value = args if len(args) == 2 else (str, None)
        return f"std::unordered_map<{cxx_type_name(key)}, {cxx_type_name(value)}>"
    if port_type in _SEQUENCES:
        return f"std::vector<{ANY_TYPE}>"
    if isinstance(port_type, type) and issubclass(port_type, enum.Enum):
        return port_type.__qualname__.replace(".", "::")
    return getattr(port_type, "__qualname__", None) or str(port_type)


def port_type_name(manifest: NodeManifest, port: PortInfo) -> str:
    if manifest.builtin:
        name = _BUILTIN_PORT_TYPES.get((manifest.id, port.name))
        if name is not None:
            return name
    return cxx_type_name(port.type)


def python_type(cxx_name: str) -> Any:
    """The Python port type of a type name read from a TreeNodesModel (C++ or Python)."""
    name = cxx_name.strip()
    for prefix in ("std::vector<", "std::deque<", "std::list<"):
        if name.startswith(prefix) and name.endswith(">"):
            item = python_type(name[len(prefix) : -1])
            return GenericAlias(list, (item,)) if item is not None else list
    if name.startswith("list[") and name.endswith("]"):
        item = python_type(name[5:-1])
        return GenericAlias(list, (item,)) if item is not None else list
    return type_from_name(name)


def model_ports(manifest: NodeManifest) -> list[PortInfo]:
    """The ports BT.CPP lists in a model (the SubTree node's `_autoremap` included)."""
    if manifest.builtin and manifest.type is NodeType.SUBTREE and manifest.id == "SubTree":
        return [SUBTREE_AUTOREMAP, *manifest.ports.values()]
    return list(manifest.ports.values())


# -- writing -----------------------------------------------------------------------------
class XmlNode:
    """An element to print the way tinyxml2's XMLPrinter does."""

    __slots__ = ("attributes", "children", "tag", "text")

    def __init__(self, tag: str, attributes: Iterable[tuple[str, str]] = (), text: str = ""):
        self.tag = tag
        self.attributes = list(attributes)
        self.children: list[XmlNode] = []
        self.text = text

    def add(self, child: XmlNode) -> XmlNode:
        self.children.append(child)
        return child


_ATTRIBUTE_ENTITIES = {"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&apos;"}
_TEXT_ENTITIES = {"&": "&amp;", "<": "&lt;", ">": "&gt;"}


def _escape(text: str, entities: dict[str, str]) -> str:
    if not any(c in text for c in entities):
        return text
    return "".join(entities.get(c, c) for c in text)


def print_xml(root: XmlNode) -> str:
    """tinyxml2's default printer: 4 spaces per level, one element per line."""
    out: list[str] = []

    def emit(node: XmlNode, depth: int) -> None:
        indent = "    " * depth
        attrs = "".join(
            f' {name}="{_escape(value, _ATTRIBUTE_ENTITIES)}"' for name, value in node.attributes
        )
        if node.children:
            out.append(f"{indent}<{node.tag}{attrs}>\n")
            for child in node.children:
                emit(child, depth + 1)
            out.append(f"{indent}</{node.tag}>\n")
        elif node.text:
            out.append(f"{indent}<{node.tag}{attrs}>{_escape(node.text, _TEXT_ENTITIES)}"
                       f"</{node.tag}>\n")  # fmt: skip
        else:
            out.append(f"{indent}<{node.tag}{attrs}/>\n")

    emit(root, 0)
    return "".join(out)


def model_element(manifest: NodeManifest) -> XmlNode:
    """One model, as BT.CPP's addNodeModelToXML writes it."""
    element = XmlNode(manifest.type.value, [("ID", manifest.id)])
    for port in model_ports(manifest):
        attributes = [("name", port.name), ("type", port_type_name(manifest, port))]
        default = port.default_as_text()
        if default is not None and default != "":
            attributes.append(("default", default))
        element.add(XmlNode(port.direction.value, attributes, port.description))
    if manifest.description and not manifest.builtin:  # BT.CPP's built-ins carry none
        fields = element.add(XmlNode("MetadataFields"))
        fields.add(XmlNode("Metadata", [("description", manifest.description)]))
    return element


def tree_nodes_model_element(manifests: Iterable[NodeManifest]) -> XmlNode:
    model = XmlNode("TreeNodesModel")
    for manifest in sorted(manifests, key=lambda m: m.id):
        model.add(model_element(manifest))
    return model


def write_tree_nodes_model(manifests: Iterable[NodeManifest], include_builtin: bool = False) -> str:
    """writeTreeNodesModelXML: the models of `manifests`, built-ins only if asked for."""
    root = XmlNode("root", [("BTCPP_format", "4")])
    root.add(tree_nodes_model_element(m for m in manifests if include_builtin or not m.builtin))
    return print_xml(root)


# -- reading -----------------------------------------------------------------------------
def read_tree_nodes_model(element: XmlElement, file: str | None) -> list[NodeManifest]:
    models = []
    for node in element.children:
        kind = _KIND_TAGS.get(node.tag)
        if kind is None:
            raise TreeLoadError(
                f"<TreeNodesModel> may contain Action, Condition, Control, Decorator or "
                f"SubTree elements, not <{node.tag}>", file=file, line=node.line,
            )  # fmt: skip
        node_id = node.attrib.get("ID")
        if not node_id:
            raise TreeLoadError(f"<{node.tag}> in <TreeNodesModel> needs an ID attribute",
                                file=file, line=node.line)  # fmt: skip
        ports: dict[str, PortInfo] = {}
        description = ""
        for port in node.children:
            if port.tag == "description":  # written by clothbt before it followed BT.CPP
                description = port.text.strip()
                continue
            if port.tag == "MetadataFields":
                for field in port.children:
                    description = field.attrib.get("description", description)
                continue
            direction = _PORT_TAGS.get(port.tag)
            name = port.attrib.get("name")
            if direction is None or not name:
                raise TreeLoadError(
                    f"model of '{node_id}': expected <input_port|output_port|inout_port "
                    f"name=...>, got <{port.tag}>", file=file, line=port.line,
                )  # fmt: skip
            if kind is NodeType.SUBTREE and name == SUBTREE_AUTOREMAP.name:
                continue  # every SubTree has it; not a port of the tree's own model
            default = port.attrib.get("default")
            ports[name] = PortInfo(
                name, direction, python_type(port.attrib.get("type", "")),
                default if default is not None else NO_DEFAULT,
                port.text.strip(),
            )  # fmt: skip
        models.append(NodeManifest(node_id, kind, ports, None, description, origin=file or "xml"))
    return models


def _hashable(value: Any) -> bool:
    try:
        hash(value)
    except TypeError:
        return False
    return True
