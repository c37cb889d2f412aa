"""Instantiating a registered BehaviorTree: XML elements -> configured nodes.

Every check that can be done before ticking is done here, with the file and line of the
offending element: unknown node IDs (with close matches), child counts, unknown ports,
unconvertible literals, scripts that do not parse, missing or recursive SubTrees.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Any

from ._blackboard import Blackboard
from ._config import CONDITION_ATTRIBUTES, Conditions, InputBinding, NodeConfig, TreeContext
from ._convert import converts_strings, make_converter, parse_bool
from ._errors import BehaviorTreeError, ScriptSyntaxError, TreeLoadError
from ._manifest import NodeManifest
from ._ports import PortDirection, PortInfo, blackboard_pointer
from ._status import NodeType
from ._xml import XmlElement

if TYPE_CHECKING:
    from ._node import TreeNode

EXPLICIT_TAGS = {"Action", "Condition", "Control", "Decorator", "SubTree"}
IGNORED_ATTRIBUTES = frozenset({"ID", "name", "_uid", "_fullpath", "_description"})
_SUBTREE = NodeType.SUBTREE
_CONDITIONS_BY_LOWER = {c.lower(): c for c in CONDITION_ATTRIBUTES}
_ALWAYS_ALLOWED = IGNORED_ATTRIBUTES | frozenset(CONDITION_ATTRIBUTES)


def close_matches(word: str, candidates: Iterable[str]) -> str:
    matches = difflib.get_close_matches(word, list(candidates), n=3, cutoff=0.6)
    if not matches:
        return ""
    return "; did you mean " + " or ".join(f"'{m}'" for m in matches) + "?"


class TreeDefinition:
    __slots__ = ("element", "file", "id")

    def __init__(self, tree_id: str, element: XmlElement, file: str | None):
        self.id = tree_id
        self.element = element
        self.file = file


class TreeBuilder:
    """Builds one tree. `manifests`, `trees` and `subtree_models` come from the factory."""

    def __init__(
        self,
        manifests: dict[str, NodeManifest],
        trees: dict[str, TreeDefinition],
        subtree_models: dict[str, NodeManifest],
        context: TreeContext,
        parse_script: Callable[[str], Any],
    ):
        self.manifests = manifests
        self.trees = trees
        self.subtree_models = subtree_models
        self.context = context
        self.parse_script = parse_script
        self.nodes: list[TreeNode] = []
        self._uid = 0

    # -- entry point -------------------------------------------------------------------
    def build(self, tree_id: str, blackboard: Blackboard) -> TreeNode:
        return self._build_tree(tree_id, blackboard, tree_id, (), None, None)

    def _build_tree(
        self, tree_id: str, blackboard: Blackboard, path: str, stack: tuple[str, ...],
        file: str | None, line: int | None,
    ) -> TreeNode:  # fmt: skip
        definition = self.trees.get(tree_id)
        if definition is None:
            known = ", ".join(sorted(self.trees)) or "none"
            raise TreeLoadError(
                f"BehaviorTree '{tree_id}' is not defined (known trees: {known})"
                + close_matches(tree_id, self.trees), file=file, line=line,
            )  # fmt: skip
        if tree_id in stack:
            cycle = " -> ".join((*stack, tree_id))
            raise TreeLoadError(f"recursive SubTree: {cycle}", file=file, line=line)
        element = definition.element
        if len(element.children) != 1:
            raise TreeLoadError(
                f"<BehaviorTree ID='{tree_id}'> must have exactly one child, "
                f"found {len(element.children)}", file=definition.file, line=element.line,
            )  # fmt: skip
        return self._build_node(
            element.children[0], blackboard, path, (*stack, tree_id), definition.file
        )

    # -- nodes -------------------------------------------------------------------------
    def _node_id(self, element: XmlElement, file: str | None) -> str:
        if element.tag in EXPLICIT_TAGS:
            node_id = element.attrib.get("ID")
            if not node_id:
                raise TreeLoadError(f"<{element.tag}> needs an ID attribute",
                                    file=file, line=element.line)  # fmt: skip
            return node_id
        return element.tag

    def _manifest(self, node_id: str, element: XmlElement, file: str | None) -> NodeManifest:
        if element.tag == "SubTree":
            return self.manifests["SubTree"]
        manifest = self.manifests.get(node_id)
        if manifest is None:
            raise TreeLoadError(
                f"node '{node_id}' is not registered" + close_matches(node_id, self.manifests),
                file=file, line=element.line,
            )  # fmt: skip
        return manifest

    def _build_node(
        self, element: XmlElement, blackboard: Blackboard, parent_path: str,
        stack: tuple[str, ...], file: str | None, segment: str | None = None,
    ) -> TreeNode:  # fmt: skip
        tag = element.tag
        node_id = self._node_id(element, file) if tag in EXPLICIT_TAGS else tag
        manifest = self.manifests.get(node_id) if tag != "SubTree" else None
        if manifest is None:
            manifest = self._manifest(node_id, element, file)
        name = element.attrib.get("name", node_id)
        path = f"{parent_path}/{segment or name}"
        low, high = manifest.children_range
        count = len(element.children)
        if count < low or (high is not None and count > high):
            self._check_children(manifest, node_id, element, file)
        try:
            if manifest.type is _SUBTREE:
                return self._build_subtree(node_id, name, path, element, blackboard, stack, file)
            config = self._config(manifest, name, path, element, blackboard, file, ())
            node = manifest.builder(name, config)
        except TreeLoadError:
            raise
        except BehaviorTreeError as exc:
            raise TreeLoadError(f"node '{name}' ({node_id}): {exc}",
                                file=file, line=element.line) from None  # fmt: skip
        self.nodes.append(node)
        children = element.children
        if children:
            add_child = node.add_child
            build = self._build_node
            for child, child_segment in zip(children, _segments(children), strict=True):
                add_child(build(child, blackboard, path, stack, file, child_segment))
        return node

    def _check_children(
        self, manifest: NodeManifest, node_id: str, element: XmlElement, file: str | None
    ) -> None:
        low, high = manifest.children_range
        count = len(element.children)
        if low <= count and (high is None or count <= high):
            return
        kind = manifest.type.value
        if high == 0:
            expected = "no children"
        elif high == low:
            expected = f"exactly {low} child" + ("ren" if low != 1 else "")
        elif high is None:
            expected = f"at least {low} child" + ("ren" if low != 1 else "")
        else:
            expected = f"{low} to {high} children"
        raise TreeLoadError(
            f"{kind} node '{node_id}' must have {expected}, found {count}",
            file=file, line=element.line,
        )  # fmt: skip

    # -- ports and conditions ----------------------------------------------------------
    def _config(
        self, manifest: NodeManifest, name: str, path: str, element: XmlElement,
        blackboard: Blackboard, file: str | None, extra_allowed: Iterable[str],
    ) -> NodeConfig:  # fmt: skip
        ports = manifest.ports
        attributes = element.attrib
        if not ports and not attributes:  # the common leaf: nothing to bind
            self._uid += 1
            return NodeConfig(blackboard, manifest, self.context, path, self._uid,
                              file=file, line=element.line)  # fmt: skip
        for attribute in attributes:
            if attribute in ports or attribute in _ALWAYS_ALLOWED or attribute in extra_allowed:
                continue
            if not attribute[:1].isalpha():
                # BT.CPP ignores attributes that cannot be port names (Groot2 metadata...);
                # a misspelt condition is still worth an error.
                wanted = _CONDITIONS_BY_LOWER.get(attribute.lower())
                if wanted is not None:
                    raise TreeLoadError(
                        f"node '{name}': unknown attribute '{attribute}'; did you mean '{wanted}'?",
                        file=file, line=element.line,
                    )  # fmt: skip
                continue
            valid = ", ".join(ports) or "none"
            raise TreeLoadError(
                f"node '{name}' ({manifest.id}) has no port '{attribute}' "
                f"(its ports: {valid})" + close_matches(attribute, ports),
                file=file, line=element.line,
            )  # fmt: skip
        self._uid += 1
        config = NodeConfig(blackboard, manifest, self.context, path, self._uid,
                            file=file, line=element.line)  # fmt: skip
        config.attributes = attributes
        for port in ports.values():
            raw = element.attrib.get(port.name)
            if raw is None:
                if not port.has_default:
                    continue
                raw = port.default
            self._bind(config, port, raw, name, element, file)
        config.conditions = self._conditions(element, blackboard, name, file)
        return config

    def _bind(
        self, config: NodeConfig, port: PortInfo, raw: Any, name: str,
        element: XmlElement, file: str | None,
    ) -> None:  # fmt: skip
        key = blackboard_pointer(raw) if isinstance(raw, str) else None
        if key == "=":
            key = port.name
        if port.direction is not PortDirection.INPUT:
            out_key = key if key is not None else (raw if isinstance(raw, str) else None)
            if out_key:
                config.outputs[port.name] = out_key
            if key is not None and _types_entries(port.type):
                config.blackboard.create_entry(key, port.type)
        if port.direction is PortDirection.OUTPUT:
            return
        if key is not None:
            convert = make_converter(port.type) if converts_strings(port.type) else None
            if _types_entries(port.type) and port.direction is PortDirection.INPUT:
                config.blackboard.create_entry(key, port.type)
            config.inputs[port.name] = InputBinding(key, None, convert)
            return
        if port.script:
            value = self._script(raw, f"port '{port.name}' of node '{name}'", element, file)
        elif isinstance(raw, str):
            value = self._literal(raw, port, name, element, file)
        else:
            value = raw  # a typed default given in Python
        config.inputs[port.name] = InputBinding(None, value)

    def _literal(
        self, raw: str, port: PortInfo, name: str, element: XmlElement, file: str | None
    ) -> Any:
        enums = self.context.enums
        if raw in enums and port.type in (int, float):
            return port.type(enums[raw])
        try:
            return make_converter(port.type)(raw)
        except (ValueError, TypeError) as exc:
            raise TreeLoadError(
                f"node '{name}': port '{port.name}' expects {port.type_name}, "
                f"cannot convert '{raw}': {exc}", file=file, line=element.line,
            ) from None  # fmt: skip

    def _script(self, source: str, what: str, element: XmlElement, file: str | None) -> Any:
        try:
            return self.parse_script(source)
        except ScriptSyntaxError as exc:
            raise TreeLoadError(f"{what}: {exc}", file=file, line=element.line) from None

    def _conditions(
        self, element: XmlElement, blackboard: Blackboard, name: str, file: str | None
    ) -> Conditions | None:
        if not any(attribute[:1] == "_" for attribute in element.attrib):
            return None
        scripts = {
            attribute: self._script(source, f"{attribute} of node '{name}'", element, file)
            for attribute, source in element.attrib.items()
            if attribute in CONDITION_ATTRIBUTES
        }
        if not scripts:
            return None
        return Conditions(self.context.script_environment(blackboard), scripts)

    # -- SubTree -----------------------------------------------------------------------
    def _build_subtree(
        self, tree_id: str, name: str, path: str, element: XmlElement,
        parent_blackboard: Blackboard, stack: tuple[str, ...], file: str | None,
    ) -> TreeNode:  # fmt: skip
        manifest = self.manifests["SubTree"]
        model = self.subtree_models.get(tree_id)
        remap = {
            k: v for k, v in element.attrib.items()
            if k not in IGNORED_ATTRIBUTES and k not in CONDITION_ATTRIBUTES and k != "_autoremap"
        }  # fmt: skip
        if model is not None:
            for port_name in remap:
                if port_name not in model.ports:
                    raise TreeLoadError(
                        f"SubTree '{tree_id}' has no port '{port_name}' in its TreeNodesModel"
                        + close_matches(port_name, model.ports), file=file, line=element.line,
                    )  # fmt: skip
            for port in model.ports.values():
                if port.name not in remap and port.has_default:
                    remap[port.name] = port.default_as_text()
        child_blackboard = Blackboard(parent=parent_blackboard)
        autoremap = element.attrib.get("_autoremap", "false")
        try:
            child_blackboard.enable_autoremapping(parse_bool(autoremap))
        except ValueError as exc:
            raise TreeLoadError(f"SubTree '{name}': _autoremap: {exc}",
                                file=file, line=element.line) from None  # fmt: skip
        for internal, value in remap.items():
            key = blackboard_pointer(value)
            if key is not None:
                child_blackboard.add_subtree_remapping(internal, internal if key == "=" else key)
                continue
            port = model.ports.get(internal) if model is not None else None
            if port is not None and port.type is not None:
                value = self._literal(value, port, name, element, file)
            child_blackboard.set(internal, value)
        config = self._config(manifest, name, path, element, parent_blackboard, file,
                              extra_allowed=[*remap, "_autoremap"])  # fmt: skip
        node = manifest.builder(name, config)
        node.subtree_id = tree_id
        node.subtree_blackboard = child_blackboard
        self.nodes.append(node)
        root = self._build_tree(tree_id, child_blackboard, path, stack, file, element.line)
        node.add_child(root)
        return node


def _types_entries(port_type: Any) -> bool:
    """Typed ports give their entries a type; str ports read any value (as text in BT.CPP)."""
    return port_type is not None and port_type is not str


def _segments(children: list[XmlElement]) -> list[str]:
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
