"""Instantiating a registered BehaviorTree: XML elements -> configured nodes.

Every check that can be done before ticking is done here, with the file and line of the
offending element: unknown node IDs (with close matches), child counts, unknown ports,
unconvertible literals, scripts that do not parse, missing or recursive SubTrees.
"""

from __future__ import annotations

import difflib
import enum
import typing
from collections.abc import Callable, Iterable, Mapping
from typing import TYPE_CHECKING, Any

from ._blackboard import Blackboard
from ._config import (
    CONDITION_ATTRIBUTES,
    EXPLICIT_TAGS,
    NO_INPUTS,
    NO_OUTPUTS,
    Conditions,
    InputBinding,
    NodeConfig,
    TreeContext,
)
from ._convert import (
    converts_strings,
    make_converter,
    parse_bool,
    subtree_literal_number,
    type_name,
)
from ._errors import BehaviorTreeError, ScriptSyntaxError, TreeLoadError
from ._limits import shown
from ._manifest import NodeManifest
from ._plain_nodes import build_descendants, plain_entries
from ._ports import PortDirection, PortInfo, blackboard_pointer
from ._status import NodeType
from ._xml import MAX_DEPTH, XmlDocument

if TYPE_CHECKING:
    from xml.etree.ElementTree import Element

    from ._node import TreeNode

IGNORED_ATTRIBUTES = frozenset({"ID", "name", "_uid", "_fullpath", "_description"})
_SUBTREE = NodeType.SUBTREE
_CONDITIONS_BY_LOWER = {c.lower(): c for c in CONDITION_ATTRIBUTES}
_ALWAYS_ALLOWED = IGNORED_ATTRIBUTES | frozenset(CONDITION_ATTRIBUTES)


def close_matches(word: str, candidates: Iterable[str]) -> str:
    """A "did you mean 'X'?" suffix for spellings close to `word` (or starting with it)."""
    names = list(candidates)
    matches = difflib.get_close_matches(word, names, n=3, cutoff=0.6)
    if not matches and len(word) >= 3:
        lower = word.lower()
        matches = sorted(n for n in names if n.lower().startswith(lower))[:3]
    if not matches:
        return ""
    return "; did you mean " + " or ".join(f"'{m}'" for m in matches) + "?"


class TreeDefinition:
    """A registered <BehaviorTree>: its `element` in its `document`. `simple` when its
    document calls no SubTree and is too small to exceed the node limit: then `measure`
    has nothing to count."""

    __slots__ = ("document", "element", "id", "simple")

    def __init__(self, tree_id: str, element: Element, document: XmlDocument, simple: bool = False):
        self.id = tree_id
        self.element = element
        self.document = document
        self.simple = simple

    @property
    def file(self) -> str | None:
        return self.document.file


class TreeBuilder:
    """Builds one tree. `manifests`, `trees` and `subtree_models` come from the factory.

    With `problems` None the first problem raises a TreeLoadError; given a list, every
    problem found is appended to it and building goes on (what `validate` reports), so
    the first problem of the list is the error creating the tree raises.
    """

    def __init__(
        self,
        manifests: dict[str, NodeManifest],
        trees: dict[str, TreeDefinition],
        subtree_models: dict[str, NodeManifest],
        context: TreeContext,
        parse_script: Callable[[str], Any],
        problems: list[TreeLoadError] | None = None,
        plain: Mapping[str, tuple] | None = None,
    ):
        self.manifests = manifests
        # plain_entry() of the manifests that have one, by ID (the factory keeps it)
        self.plain = plain if plain is not None else plain_entries(manifests)
        self.trees = trees
        self.subtree_models = subtree_models
        self.context = context
        self.parse_script = parse_script
        self.problems = problems
        self.nodes: list[TreeNode] = []
        self._uid = 0

    def _report(self, message: str, doc: XmlDocument | None, element: Element | None) -> None:
        """A problem at `element` of `doc` (its line is looked up only now)."""
        file = line = None
        if doc is not None:
            file = doc.file
            line = doc.line(element) if element is not None else None
        error = TreeLoadError(message, file=file, line=line)
        if self.problems is None:
            raise error
        self.problems.append(error)

    # -- entry point -------------------------------------------------------------------
    def measure(self, tree_id: str) -> bool:
        """Check, before building, that the tree with every SubTree expanded stays within
        the context's limits (node count, nesting depth). False when it does not."""
        limits = self.context.limits
        definition = self.trees.get(tree_id)
        if definition is not None and definition.simple and limits.max_depth >= MAX_DEPTH:
            return True  # no SubTree to expand, fewer elements than max_nodes, XML depth-bound
        size, depth, chain = expanded_size(self.trees, tree_id)
        doc, element = (definition.document, definition.element) if definition else (None, None)
        if size > limits.max_nodes:
            self._report(
                f"BehaviorTree '{tree_id}' would have {size:,} nodes with its SubTrees expanded, "
                f"more than the limit of {limits.max_nodes:,} (LoadLimits.max_nodes); call "
                "fewer SubTrees (each call copies the whole SubTree)", doc, element,
            )  # fmt: skip
            return False
        if depth > limits.max_depth:
            self._report(
                f"BehaviorTree '{tree_id}' nests nodes {depth} deep with its SubTrees expanded "
                f"(SubTree chain {_chain_text(chain)}), more than the limit of "
                f"{limits.max_depth} (LoadLimits.max_depth); flatten the chain", doc, element,
            )  # fmt: skip
            return False
        return True

    def build(self, tree_id: str, blackboard: Blackboard) -> TreeNode | None:
        """The root of the tree (None only when problems are collected)."""
        return self._build_tree(tree_id, blackboard, tree_id, (), None, None)

    def _build_tree(
        self, tree_id: str, blackboard: Blackboard, parent: NodeConfig | str,
        stack: tuple[str, ...], doc: XmlDocument | None, at: Element | None,
    ) -> TreeNode | None:  # fmt: skip
        """The tree `tree_id`, called from the element `at` of `doc` (None: the root)."""
        definition = self.trees.get(tree_id)
        if definition is None:
            known = ", ".join(sorted(self.trees)) or "none"
            self._report(
                f"BehaviorTree '{tree_id}' is not defined (known trees: {known})"
                + (close_matches(tree_id, self.trees) or "; define it or include its file"),
                doc, at,
            )  # fmt: skip
            return None
        if tree_id in stack:
            cycle = " -> ".join((*stack, tree_id))
            self._report(f"recursive SubTree: {cycle}; a tree may not call itself", doc, at)
            return None
        element = definition.element
        document = definition.document
        if len(element) != 1:
            self._report(
                f"<BehaviorTree ID='{tree_id}'> must have exactly one child, found "
                f"{len(element)}; wrap the children in a <Sequence>", document, element,
            )  # fmt: skip
            self._detached(element, blackboard, parent, (*stack, tree_id), document)
            return None
        return self._build_node(element[0], blackboard, parent, None, (*stack, tree_id), document)

    # -- nodes -------------------------------------------------------------------------
    def _build_node(
        self, element: Element, blackboard: Blackboard, parent: NodeConfig | str,
        index: int | None, stack: tuple[str, ...], doc: XmlDocument | None,
    ) -> TreeNode | None:  # fmt: skip
        """The node of `element`, child number `index` of `parent` (None: a tree's root)."""
        tag = element.tag
        node_id = tag
        manifest = None
        if tag == "SubTree":
            manifest = self.manifests["SubTree"]
        elif tag not in EXPLICIT_TAGS:
            manifest = self.manifests.get(tag)
        if manifest is None:
            manifest, node_id = self._explicit_manifest(element, doc)
            if manifest is None:
                self._detached(element, blackboard, parent, stack, doc)
                return None
        attributes = element.attrib
        if tag == "SubTree":
            node_id = attributes.get("ID") or ""
        name = attributes.get("name", node_id) if attributes else node_id
        where = (parent, index, name, element)
        low, high = manifest.children_range
        count = len(element)
        children_ok = low <= count and (high is None or count <= high)
        if not children_ok:
            self._report_children(manifest, node_id, element, doc)
        node = None
        try:
            if manifest.type is _SUBTREE:
                return self._build_subtree(node_id, name, where, element, blackboard, stack, doc)
            if attributes or manifest.ports:
                config = self._config(manifest, name, where, element, blackboard, doc, ())
            else:  # the common node: nothing to bind
                self._uid += 1
                config = NodeConfig(blackboard, manifest, self.context, None, self._uid, doc,
                                    NO_INPUTS, NO_OUTPUTS, parent, index, name,
                                    element)  # fmt: skip
            builder = manifest.builder
            assert builder is not None  # only a SubTree model has none (built above)
            node = builder(name, config)
        except TreeLoadError:
            raise
        except BehaviorTreeError as exc:
            self._report(f"node '{name}' ({node_id}): {exc}", doc, element)
        except Exception as exc:  # a node class whose constructor fails
            self._report(
                f"node '{name}' ({node_id}): creating it raised {type(exc).__name__}: {exc}; "
                "fix the node class or its ports", doc, element,
            )  # fmt: skip
        if node is None or not children_ok:
            self._detached(element, blackboard, parent, stack, doc)
            return None
        self.nodes.append(node)
        if count:
            self._add_children(node, blackboard, stack, doc)
        return node

    def _add_children(
        self, node: TreeNode, blackboard: Blackboard, stack: tuple[str, ...],
        doc: XmlDocument | None,
    ) -> None:  # fmt: skip
        build_descendants(self, node, blackboard, stack, doc)

    def _explicit_manifest(
        self, element: Element, doc: XmlDocument | None
    ) -> tuple[NodeManifest | None, str]:
        """The manifest of `<Action ID="X">`-style elements and of unknown tags."""
        tag = element.tag
        node_id = tag
        if tag in EXPLICIT_TAGS:
            node_id = element.get("ID") or ""
            if not node_id:
                self._report(f'<{tag}> needs an ID attribute; write <{tag} ID="NodeName">',
                             doc, element)  # fmt: skip
                return None, node_id
        manifest = self.manifests.get(node_id)
        if manifest is None:
            self._report(
                f"node '{node_id}' is not registered"
                + (close_matches(node_id, self.manifests)
                   or "; check its spelling, or load the plugin that defines it (--plugins DIR)"),
                doc, element,
            )  # fmt: skip
        return manifest, node_id

    def _detached(
        self, children: Iterable[Element], blackboard: Blackboard, parent: NodeConfig | str,
        stack: tuple[str, ...], doc: XmlDocument | None,
    ) -> None:  # fmt: skip
        """Children of an element that could not be built: only checked, for validate."""
        if self.problems is None:
            return
        for child in children:
            self._build_node(child, blackboard, parent, None, stack, doc)

    def _report_children(
        self, manifest: NodeManifest, node_id: str, element: Element, doc: XmlDocument | None
    ) -> None:
        low, high = manifest.children_range
        count = len(element)
        kind = manifest.type.value
        if high == 0:
            expected = "no children"
        elif high == low:
            expected = f"exactly {low} child" + ("ren" if low != 1 else "")
        elif high is None:
            expected = f"at least {low} child" + ("ren" if low != 1 else "")
        else:
            expected = f"{low} to {high} children"
        fix = "wrap the children in a <Sequence>" if high is not None and count > high else (
            "remove its children" if high == 0 else "add the missing children")  # fmt: skip
        self._report(f"{kind} node '{node_id}' must have {expected}, found {count}; {fix}",
                     doc, element)  # fmt: skip

    # -- ports and conditions ----------------------------------------------------------
    def _config(
        self, manifest: NodeManifest, name: str, where: tuple, element: Element,
        blackboard: Blackboard, doc: XmlDocument | None, extra_allowed: Iterable[str],
    ) -> NodeConfig:  # fmt: skip
        ports = manifest.ports
        attributes = element.attrib
        self._uid += 1
        config = NodeConfig(blackboard, manifest, self.context, None, self._uid, doc, {}, {},
                            *where)  # fmt: skip
        for attribute in attributes:
            if attribute in ports or attribute in _ALWAYS_ALLOWED or attribute in extra_allowed:
                continue
            if not attribute[:1].isalpha():
                # BT.CPP ignores attributes that cannot be port names (Groot2 metadata...);
                # a misspelt condition is still worth an error.
                wanted = _CONDITIONS_BY_LOWER.get(attribute.lower())
                if wanted is not None:
                    self._report(
                        f"node '{name}': unknown attribute '{attribute}'; did you mean '{wanted}'?",
                        doc, element,
                    )  # fmt: skip
                continue
            valid = ", ".join(ports) or "none"
            self._report(
                f"node '{name}' ({manifest.id}) has no port '{attribute}' (its ports: {valid})"
                + (close_matches(attribute, ports) or "; remove the attribute"),
                doc, element,
            )  # fmt: skip
        for port in ports.values():
            raw = attributes.get(port.name)
            if raw is None:
                if not port.has_default:
                    if port.required:
                        self._report(
                            f"node '{name}' ({manifest.id}): input port '{port.name}' "
                            f"({port.type_name}) has no default and is not set; write "
                            f'{port.name}="..." (a value or a {{key}})', doc, element,
                        )  # fmt: skip
                    continue
                raw = port.default
            self._bind(config, port, raw, name, element, doc)
        config.conditions = self._conditions(element, blackboard, name, doc)
        return config

    def _bind(
        self, config: NodeConfig, port: PortInfo, raw: Any, name: str,
        element: Element, doc: XmlDocument | None,
    ) -> None:  # fmt: skip
        key = blackboard_pointer(raw) if isinstance(raw, str) else None
        if key == "=":
            key = port.name
        if key is not None and _types_entries(port.type):
            typed_by = _PortTyping(port.name, name, doc, element)
            try:
                config.blackboard.create_entry(key, port.type, typed_by)
            except BehaviorTreeError as exc:
                self._report(f"node '{name}' ({config.manifest.id}): {exc}", doc, element)
                return
        if port.direction is not PortDirection.INPUT:
            out_key = key if key is not None else (raw if isinstance(raw, str) else None)
            if out_key:
                config.outputs[port.name] = out_key
        if port.direction is PortDirection.OUTPUT:
            return
        check = port.violation if port.range is not None or port.choices is not None else None
        if key is not None:
            convert = make_converter(port.type) if converts_strings(port.type) else None
            config.inputs[port.name] = InputBinding(key, None, convert, check)
            return
        if port.script:
            value = self._script(raw, f"port '{port.name}' of node '{name}'", element, doc)
        elif isinstance(raw, str):
            value = self._literal(raw, port, name, element, doc)
        else:
            value = raw  # a typed default given in Python (checked at registration)
        if value is _INVALID:
            return
        if check is not None:
            problem = check(value)
            if problem is not None:
                self._report(
                    f"node '{name}' ({config.manifest.id}): port '{port.name}' {problem}; "
                    f"write a value {port.constraint}", doc, element,
                )  # fmt: skip
                return
        config.inputs[port.name] = InputBinding(None, value)

    def _literal(
        self, raw: str, port: PortInfo, name: str, element: Element, doc: XmlDocument | None
    ) -> Any:
        enums = self.context.enums
        if raw in enums and port.type in (int, float):
            return port.type(enums[raw])
        try:
            return make_converter(port.type)(raw)
        except (ValueError, TypeError, RecursionError) as exc:
            self._report(
                f"node '{name}': port '{port.name}' expects {port.type_name}, "
                f"cannot convert {shown(raw)}: {exc}; write {_example(port.type)}",
                doc, element,
            )  # fmt: skip
            return _INVALID

    def _script(self, source: str, what: str, element: Element, doc: XmlDocument | None) -> Any:
        try:
            return self.parse_script(source)
        except ScriptSyntaxError as exc:
            self._report(f"{what}: {exc}; fix the script", doc, element)
            return _INVALID

    def _conditions(
        self, element: Element, blackboard: Blackboard, name: str, doc: XmlDocument | None
    ) -> Conditions | None:
        if not any(attribute[:1] == "_" for attribute in element.attrib):
            return None
        scripts = {}
        for attribute, source in element.attrib.items():
            if attribute in CONDITION_ATTRIBUTES:
                script = self._script(source, f"{attribute} of node '{name}'", element, doc)
                if script is not _INVALID:
                    scripts[attribute] = script
        if not scripts:
            return None
        return Conditions(self.context.script_environment(blackboard), scripts)

    # -- SubTree -----------------------------------------------------------------------
    def _build_subtree(
        self, tree_id: str, name: str, where: tuple, element: Element,
        parent_blackboard: Blackboard, stack: tuple[str, ...], doc: XmlDocument | None,
    ) -> TreeNode | None:  # fmt: skip
        manifest = self.manifests["SubTree"]
        if not tree_id:
            self._report('<SubTree> needs an ID attribute: the ID of the tree to call; write '
                         '<SubTree ID="TreeName">', doc, element)  # fmt: skip
            return None
        model = self.subtree_models.get(tree_id)
        remap = {
            k: v for k, v in element.attrib.items()
            if k not in IGNORED_ATTRIBUTES and k not in CONDITION_ATTRIBUTES and k != "_autoremap"
        }  # fmt: skip
        autoremap = False
        try:
            autoremap = parse_bool(element.get("_autoremap", "false"))
        except ValueError as exc:
            self._report(f"SubTree '{name}': _autoremap: {exc}", doc, element)
        if model is not None:
            for port_name in remap:
                if port_name not in model.ports:
                    self._report(
                        f"SubTree '{tree_id}' has no port '{port_name}' in its TreeNodesModel"
                        + (close_matches(port_name, model.ports)
                           or "; declare it in the model or remove the attribute"),
                        doc, element,
                    )  # fmt: skip
            # BT.CPP xml_parsing.cpp: without _autoremap, a model port the XML does not set
            # takes its default, and one without a default is mandatory.
            for port in model.ports.values() if not autoremap else ():
                if port.name in remap:
                    continue
                default = port.default_as_text()
                if not default:  # BT.CPP: an empty default string is no default
                    self._report(
                        f"SubTree '{tree_id}': its TreeNodesModel declares the port "
                        f"'{port.name}' without a default, and this SubTree does not set it; "
                        f'write {port.name}="{{key}}" or a value, or give the port a default',
                        doc, element,
                    )  # fmt: skip
                    continue
                remap[port.name] = default
        child_blackboard = Blackboard(parent=parent_blackboard)
        child_blackboard.enable_autoremapping(autoremap)
        for internal, value in remap.items():
            key = blackboard_pointer(value)
            if key is not None:
                child_blackboard.add_subtree_remapping(internal, internal if key == "=" else key)
                continue
            self._subtree_literal(child_blackboard, internal, value, model, name, element, doc)
        config = self._config(manifest, name, where, element, parent_blackboard, doc,
                              extra_allowed=[*remap, "_autoremap"])  # fmt: skip
        assert manifest.builder is not None  # the built-in SubTree's: SubTreeNode
        node = manifest.builder(name, config)
        node.subtree_id = tree_id
        node.subtree_blackboard = child_blackboard
        self.nodes.append(node)
        root = self._build_tree(tree_id, child_blackboard, config, stack, doc, element)
        if root is not None:
            node.add_child(root)
        return node

    def _subtree_literal(
        self, blackboard: Blackboard, internal: str, text: str, model: NodeManifest | None,
        name: str, element: Element, doc: XmlDocument | None,
    ) -> None:  # fmt: skip
        """A literal SubTree port value goes into the SubTree's own blackboard (never
        remapped). As BT.CPP 4.10 does, a number is kept as a number: `5` an int entry,
        `2.5` a float (double) entry; other text stays text, converted by the port's type
        when the TreeNodesModel declares one."""
        port = model.ports.get(internal) if model is not None else None
        declared = port.type if port is not None else None
        number = subtree_literal_number(text)
        if number is None:
            value = text if port is None or declared is None else (
                self._literal(text, port, name, element, doc))  # fmt: skip
            if value is not _INVALID:
                blackboard.set_local(internal, value)
            return
        kind = type(number)
        if declared in (int, float) and declared is not kind:
            fix = f"write {text}.0" if kind is int else "write a whole number (no '.', no 'e')"
            self._report(
                f"SubTree '{name}': port '{internal}' is declared {type_name(declared)} in "
                f"its TreeNodesModel, but BT.CPP stores the literal '{text}' as "
                f"{'an int' if kind is int else 'a double'} (a port of the other type on "
                f"that entry is a load error there); {fix}", doc, element,
            )  # fmt: skip
            return
        typed_by = _LiteralTyping(internal, text, doc, element)
        blackboard.set_local(internal, number, kind, typed_by)


def _chain_text(chain: tuple[str, ...]) -> str:
    if len(chain) <= 8:
        return " -> ".join(chain)
    return " -> ".join((*chain[:4], f"... {len(chain) - 6} more ...", *chain[-2:]))


_INVALID: Any = object()  # a value that could not be read (its problem was reported)


class _PortTyping:
    """What typed a blackboard entry, said only if a conflict needs it (with the line)."""

    __slots__ = ("doc", "element", "node", "port")

    def __init__(self, port: str, node: str, doc: XmlDocument | None, element: Element):
        self.port, self.node, self.doc, self.element = port, node, doc, element

    def __str__(self) -> str:
        line = self.doc.line(self.element) if self.doc is not None else None
        return f"port '{self.port}' of node '{self.node}' (line {line})"


class _LiteralTyping(_PortTyping):
    """A SubTree literal that typed its entry: `port` the SubTree port, `node` the text."""

    def __str__(self) -> str:
        line = self.doc.line(self.element) if self.doc is not None else None
        return f'the SubTree literal {self.port}="{self.node}" (line {line})'


def _example(port_type: Any) -> str:
    """How to write a literal of `port_type`, for the fix part of a message."""
    if port_type is int:
        return "an integer such as 3"
    if port_type is float:
        return "a number such as 0.5"
    if port_type is bool:
        return "true or false"
    if typing.get_origin(port_type) in (list, tuple):
        return "values separated by ';' such as 1;2;3"
    if isinstance(port_type, type) and issubclass(port_type, enum.Enum):
        return "one of " + ", ".join(port_type.__members__)
    return f"a {type_name(port_type)} value, or json:... (or a {{key}})"


def expanded_size(
    trees: dict[str, TreeDefinition], tree_id: str
) -> tuple[int, int, tuple[str, ...]]:
    """(nodes, nesting depth, deepest SubTree chain) of `tree_id` with every SubTree
    expanded, computed per definition without expanding anything (a SubTree called ten
    times by seven levels is 10**7 nodes: counted, not built). Unknown or recursive
    SubTrees count as one node (the builder reports them)."""
    local: dict[str, tuple[int, int, list[tuple[str, int]]]] = {}
    result: dict[str, tuple[int, int, tuple[str, ...]]] = {}
    on_path: set[str] = set()
    stack: list[tuple[str, bool]] = [(tree_id, False)]
    while stack:
        current, done = stack.pop()
        if done:
            on_path.discard(current)
            count, deepest, calls = local[current]
            chain: tuple[str, ...] = (current,)
            for callee, at in calls:
                sub = result.get(callee)
                if sub is None:  # unknown or recursive: the builder reports it
                    continue
                count += sub[0]
                if at + sub[1] > deepest:
                    deepest, chain = at + sub[1], (current, *sub[2])
            result[current] = (count, deepest, chain)
            continue
        if current in result or current in on_path or current not in trees:
            continue
        on_path.add(current)
        if current not in local:
            local[current] = _local_size(trees[current].element)
        stack.append((current, True))
        stack.extend((callee, False) for callee, _ in local[current][2])
    return result.get(tree_id, (0, 0, (tree_id,)))


def _local_size(tree: Element) -> tuple[int, int, list[tuple[str, int]]]:
    """Elements of one <BehaviorTree>, its depth, and its SubTree calls with their depth."""
    count = deepest = 0
    calls: list[tuple[str, int]] = []
    pending = [(child, 1) for child in tree]
    while pending:
        element, depth = pending.pop()
        count += 1
        deepest = max(deepest, depth)
        if element.tag == "SubTree":
            calls.append((element.get("ID", ""), depth))
        pending.extend((child, depth + 1) for child in element)
    return count, deepest, calls


def _types_entries(port_type: Any) -> bool:
    """Typed ports give their entries a type; str ports read any value (as text in BT.CPP)."""
    return port_type is not None and port_type is not str
