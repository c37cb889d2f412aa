"""Safe XML reading (stdlib expat), with the line of any element found when asked.

No DTDs, no entity declarations, no external entities: a document that declares any is
rejected (this defeats "billion laughs" and external-entity attacks). Nesting depth is
bounded so a hostile file cannot exhaust the stack.

Two readers give the same elements (`xml.etree.ElementTree.Element`: `tag`, `attrib`,
the children by iterating). The fast one lets xml.etree's C parser build the tree, with
no Python call per element, and finds lines only when one is asked for (an error
message, `NodeConfig.line`): one more expat pass then records where every element
starts. It takes only plain documents: no DOCTYPE, no namespace (xml.etree resolves
prefixes, which BT.CPP's tinyxml2 does not), nesting within MAX_DEPTH. Everything else,
malformed XML included, goes to the careful reader (a Python callback per element, the
line of each kept as it goes), whose errors are the loader's messages.
"""

from __future__ import annotations

from xml.etree.ElementTree import Element, ParseError, TreeBuilder, XMLParser
from xml.parsers import expat

from ._errors import TreeLoadError

MAX_DEPTH = 200


class XmlDocument:
    """A parsed document: its `root` element, its `file`, and `line(element)`."""

    __slots__ = ("_lines", "_text", "file", "root")

    def __init__(self, root: Element, text: str, file: str | None, lines: dict | None):
        self.root = root
        self.file = file
        self._text = text
        self._lines = lines  # id(element) -> line of its start tag; None until needed

    def line(self, element: Element) -> int | None:
        """The line where `element` (one of this document's) starts."""
        lines = self._lines
        if lines is None:
            lines = self._lines = _start_lines(self._text, self.root)
        return lines.get(id(element))


class XmlElement:
    """A view of one element with `children`, `line` and `text` as attributes, for
    readers that want them (the TreeNodesModel reader, tests)."""

    __slots__ = ("_document", "element")

    def __init__(self, document: XmlDocument, element: Element):
        self._document = document
        self.element = element

    @property
    def tag(self) -> str:
        return self.element.tag

    @property
    def attrib(self) -> dict[str, str]:
        return self.element.attrib

    @property
    def line(self) -> int | None:
        return self._document.line(self.element)

    @property
    def children(self) -> list[XmlElement]:
        return [XmlElement(self._document, child) for child in self.element]

    @property
    def text(self) -> str:
        """All the character data directly inside the element (between its children too)."""
        element = self.element
        return (element.text or "") + "".join(child.tail or "" for child in element)

    def __repr__(self) -> str:
        return f"<XmlElement {self.tag} line {self.line}>"


def parse_xml(text: str, file: str | None = None) -> XmlElement:
    """The root element of `text`, as a view with lines (see `parse_document`)."""
    document = parse_document(text, file)
    return XmlElement(document, document.root)


def parse_document(text: str, file: str | None = None) -> XmlDocument:
    """`text` parsed; a TreeLoadError (with the file and line) when it is not a safe,
    well-formed document."""
    if "<!DOCTYPE" not in text and "xmlns" not in text and "xml:" not in text:
        parser = XMLParser()  # its target: xml.etree's C TreeBuilder
        try:
            parser.feed(text)
            root = parser.close()
        except ParseError:
            pass  # the careful reader says what is wrong, and where
        else:
            # Every element with children has an end tag: fewer "</" than MAX_DEPTH bound
            # the depth without a look at the tree.
            if text.count("</") < MAX_DEPTH or not _deeper_than(root, MAX_DEPTH):
                return XmlDocument(root, text, file, None)
    return _parse_carefully(text, file)


def _deeper_than(root: Element, limit: int) -> bool:
    level = [root]
    for _ in range(limit):
        level = [child for element in level for child in element]
        if not level:
            return False
    return True


def _expat_parser() -> expat.XMLParserType:
    parser = expat.ParserCreate()  # no namespace processing: names as written
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    return parser


def _start_lines(text: str, root: Element) -> dict[int, int]:
    """id(element) -> its line, for a document the fast reader took (so it parses)."""
    parser = _expat_parser()
    lines: list[int] = []
    add = lines.append
    parser.StartElementHandler = lambda _tag, _attrib: add(parser.CurrentLineNumber)
    parser.Parse(text, True)
    return {id(element): line for element, line in zip(root.iter(), lines, strict=True)}


class _Reject(Exception):
    pass


def _hint(text: str, exc: expat.ExpatError) -> str:
    """The fix for the usual mistake: a bare < or & inside an attribute (a script)."""
    lines = text.splitlines()
    if not exc.lineno or exc.lineno > len(lines):
        return ""
    line, column = lines[exc.lineno - 1], exc.offset or 0
    here = line[column : column + 1]
    before = line[column - 1 : column] if column else ""
    if here == "<":
        return f" at column {column + 1} (a '<'); inside an attribute value write &lt; for <"
    if "&" in (here, before):
        return (f" at column {column + 1} (a '&'); inside an attribute value write &amp; "
                "for & (a && b: a &amp;&amp; b)")  # fmt: skip
    return f" at column {column + 1}"


def _parse_carefully(text: str, file: str | None) -> XmlDocument:
    parser = _expat_parser()
    parser.buffer_text = True  # one call per text run, not per line of indentation
    builder = TreeBuilder()
    lines: list[int] = []
    depth = 0

    def start(tag: str, attrib: dict[str, str]) -> None:
        nonlocal depth
        lines.append(parser.CurrentLineNumber)
        builder.start(tag, attrib)
        depth += 1
        if depth > MAX_DEPTH:
            raise _Reject(f"elements are nested deeper than {MAX_DEPTH} levels")

    def end(tag: str) -> None:
        nonlocal depth
        builder.end(tag)
        depth -= 1

    def doctype(*_args) -> None:
        raise _Reject("DOCTYPE declarations are not allowed in tree files")

    def entity(*_args) -> None:
        raise _Reject("entity declarations are not allowed in tree files")

    def external(*_args) -> int:
        raise _Reject("external entities are not allowed in tree files")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = builder.data
    parser.StartDoctypeDeclHandler = doctype
    parser.EntityDeclHandler = entity
    parser.UnparsedEntityDeclHandler = entity
    parser.ExternalEntityRefHandler = external
    try:
        parser.Parse(text, True)
    except _Reject as exc:
        raise TreeLoadError(str(exc), file=file, line=parser.CurrentLineNumber) from None
    except expat.ExpatError as exc:
        message = expat.errors.messages.get(exc.code, str(exc)) if exc.code else str(exc)
        message += _hint(text, exc)
        raise TreeLoadError(f"malformed XML: {message}", file=file, line=exc.lineno) from None
    except (ValueError, RecursionError) as exc:
        raise TreeLoadError(f"malformed XML: {exc}", file=file) from None
    if not lines:
        raise TreeLoadError("the document has no root element", file=file)
    root = builder.close()
    by_element = {id(element): line for element, line in zip(root.iter(), lines, strict=True)}
    return XmlDocument(root, text, file, by_element)
