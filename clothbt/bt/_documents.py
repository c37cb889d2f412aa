"""Registering tree documents: <root>, <BehaviorTree>, <include>, <TreeNodesModel>.

`DocumentLoader` reads one document (text or file, with its includes) into the factory's
tree definitions and SubTree models. With `problems` None it raises at the first problem;
given a list it records every problem and goes on (what `validate` reports).

Includes: a relative path is relative to the including file; only regular files are read
(see `_files`), within the limits of `LoadLimits`, and, unless the limits allow it, only
inside the folder of the file that was loaded (or the current folder for text).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ._builder import TreeDefinition
from ._errors import TreeLoadError
from ._files import FileProblem, read_tree_file, resolve
from ._model_xml import read_tree_nodes_model
from ._status import NodeType
from ._xml import XmlDocument, XmlElement, parse_document

if TYPE_CHECKING:
    from xml.etree.ElementTree import Element

    from ._factory import BehaviorTreeFactory


@dataclass(frozen=True)
class MainTreeChoice:
    """Which tree `create_tree()` runs, and where the file said so (for its errors)."""

    tree_id: str | None
    document: XmlDocument | None = None  # the document whose <root> chose it
    named: bool = False  # main_tree_to_execute names it (else: the only tree)
    candidates: tuple[str, ...] = ()

    @property
    def file(self) -> str | None:
        return None if self.document is None else self.document.file

    @property
    def line(self) -> int | None:
        """The line of <root> (found when an error needs it)."""
        return None if self.document is None else self.document.line(self.document.root)


class DocumentLoader:
    def __init__(self, factory: BehaviorTreeFactory, problems: list[TreeLoadError] | None = None):
        self.factory = factory
        self.limits = factory.limits
        self.problems = problems
        self.includes = 0
        self.folder: Path | None = None  # includes stay inside it (unless allowed)

    def _report(self, message: str, file: str | None, line: int | None) -> None:
        error = TreeLoadError(message, file=file, line=line)
        if self.problems is None:
            raise error
        self.problems.append(error)

    # -- entry points ------------------------------------------------------------------
    def load_text(self, text: str) -> list[str]:
        self.folder = None  # the current folder, resolved at the first <include>
        return self._document(text, None, ())

    def load_file(self, path: Path) -> list[str]:
        try:
            resolved = resolve(path)
        except FileProblem as exc:
            self._report(str(exc), str(path), None)
            return []
        self.folder = resolved.parent
        return self._file(path, resolved, (), None)

    # -- files -------------------------------------------------------------------------
    def _file(
        self, path: Path, resolved: Path, chain: tuple[Path, ...],
        included_at: tuple[XmlDocument, Element] | None,
    ) -> list[str]:  # fmt: skip
        try:
            text = read_tree_file(path, self.limits.max_file_bytes)
        except FileProblem as exc:
            if included_at is None:
                self._report(str(exc), str(path), None)
            else:
                document, element = included_at
                self._report(str(exc), document.file, document.line(element))
            return []
        return self._document(text, str(path), (*chain, resolved))

    def _include(
        self, element: Element, document: XmlDocument, chain: tuple[Path, ...]
    ) -> list[str]:
        def report(message: str) -> None:
            self._report(message, document.file, document.line(element))

        include = element.get("path")
        if not include:
            report('<include> needs a path attribute; write <include path="other.xml"/>')
            return []
        self.includes += 1
        limits = self.limits
        if self.includes > limits.max_includes:
            report(f"more than {limits.max_includes} <include> elements in one load "
                   "(LoadLimits.max_includes); merge the included files")  # fmt: skip
            return []
        if len(chain) >= limits.max_include_depth:
            report(f"<include> nested deeper than {limits.max_include_depth} files "
                   "(LoadLimits.max_include_depth); include the files from one place")  # fmt: skip
            return []
        # Relative to the including file (text: to the current folder).
        path = (Path(document.file).parent if document.file else Path.cwd()) / include
        try:
            resolved = resolve(path)
            if self.folder is None:
                self.folder = resolve(Path.cwd())
        except FileProblem as exc:
            report(str(exc))
            return []
        if resolved in chain:
            cycle = " -> ".join(str(p) for p in (*chain, resolved))
            report(f"<include> cycle: {cycle}; remove one of the includes")
            return []
        folder = self.folder
        if not limits.includes_outside_folder and not resolved.is_relative_to(folder):
            report(
                f'<include path="{include}"> names {resolved}, outside {folder} (the folder '
                "of the tree file); move the file there, or allow includes outside the folder "
                "(clothbt: --allow-include-outside; LoadLimits.includes_outside_folder)"
            )
            return []
        return self._file(path, resolved, chain, (document, element))

    # -- documents ---------------------------------------------------------------------
    def _document(self, text: str, file: str | None, chain: tuple[Path, ...]) -> list[str]:
        try:
            document = parse_document(text, file)
        except TreeLoadError as exc:
            if self.problems is None:
                raise
            self.problems.append(exc)
            return []
        root = document.root
        if root.tag != "root":
            self._report(
                f"the root element must be <root>, not <{root.tag}>; write "
                '<root BTCPP_format="4"> ... </root>', file, document.line(root),
            )  # fmt: skip
            return []
        version = root.get("BTCPP_format", "4")
        if version != "4":
            self._report(
                f'BTCPP_format="{version}" is not supported: clothbt reads BehaviorTree.CPP 4 '
                'files; write <root BTCPP_format="4"> (and convert the file to version 4)',
                file, document.line(root),
            )  # fmt: skip
            return []
        factory = self.factory
        registered: list[str] = []
        pending: dict[str, TreeDefinition] = {}
        trees = [c for c in root if c.tag == "BehaviorTree"]
        # An element takes at least 4 characters ("<a/>"): a bound on the node count.
        simple = "SubTree" not in text and len(text) // 4 <= self.limits.max_nodes
        for element in root:
            if element.tag == "include":
                registered += self._include(element, document, chain)
            elif element.tag == "BehaviorTree":
                tree_id = self._tree_id(element, document, len(trees))
                if tree_id is None:
                    continue
                existing = pending.get(tree_id) or factory._trees.get(tree_id)
                # Loading the same file (or text) again replaces its trees.
                if tree_id in pending or (existing is not None and existing.file != file):
                    previous = (existing.file if existing else file) or "text"
                    self._report(
                        f"BehaviorTree '{tree_id}' is defined twice (first in {previous}); "
                        "rename one of them", file, document.line(element),
                    )  # fmt: skip
                    continue
                pending[tree_id] = TreeDefinition(tree_id, element, document, simple)
                registered.append(tree_id)
            elif element.tag == "TreeNodesModel":
                self._models(XmlElement(document, element), file)
            else:
                self._report(
                    f"unexpected element <{element.tag}> under <root>; expected <BehaviorTree>, "
                    "<include> or <TreeNodesModel>", file, document.line(element),
                )  # fmt: skip
        factory._trees.update(pending)
        if len(chain) <= 1:  # the document loaded, not one of its includes
            self._choose_main(document, list(pending))
        return registered

    def _tree_id(self, element: Element, document: XmlDocument, tree_count: int) -> str | None:
        file = document.file
        tree_id = element.get("ID")
        if not tree_id:
            if tree_count > 1:
                self._report('<BehaviorTree> needs an ID attribute when a file has several; '
                             'write <BehaviorTree ID="Name">', file,
                             document.line(element))  # fmt: skip
                return None
            return "MainTree"
        manifest = self.factory._manifests.get(tree_id)
        if manifest is not None and manifest.type is not NodeType.SUBTREE:
            # BT.CPP 4.6.2+: a tree may not take the name of a registered node
            self._report(
                f"BehaviorTree ID '{tree_id}' is the name of a registered node "
                f"({manifest.origin}); rename the tree", file, document.line(element),
            )  # fmt: skip
            return None
        return tree_id

    def _models(self, element: XmlElement, file: str | None) -> None:
        try:
            models = read_tree_nodes_model(element, file)
        except TreeLoadError as exc:
            if self.problems is None:
                raise
            self.problems.append(exc)
            return
        for model in models:
            if model.type is NodeType.SUBTREE:
                self.factory._subtree_models[model.id] = model

    def _choose_main(self, document: XmlDocument, own: list[str]) -> None:
        main = document.root.get("main_tree_to_execute")
        factory = self.factory
        if main:
            factory._main = MainTreeChoice(main, document, True, tuple(own))
        elif len(own) == 1:
            factory._main = MainTreeChoice(own[0], document, False, tuple(own))
        elif own:
            factory._main = MainTreeChoice(None, document, False, tuple(own))
