"""Safe XML reading with line numbers (stdlib expat).

No DTDs, no entity declarations, no external entities: a document that declares any is
rejected (this defeats "billion laughs" and external-entity attacks). Nesting depth is
bounded so a hostile file cannot exhaust the stack.
"""

from __future__ import annotations

from xml.parsers import expat

from ._errors import TreeLoadError

MAX_DEPTH = 200


_NO_CHILDREN: tuple = ()


class XmlElement:
    """One element: `tag`, `attrib`, `line`, `children` (a sequence), `text`."""

    __slots__ = ("_text", "attrib", "children", "line", "tag")

    def __init__(self, tag: str, attrib: dict[str, str], line: int):
        self.tag = tag
        self.attrib = attrib
        self.line = line
        # Most elements are leaves: they share one empty tuple until a child comes.
        self.children: list[XmlElement] | tuple = _NO_CHILDREN

    @property
    def text(self) -> str:
        """The element's character data (set only where there is some)."""
        return getattr(self, "_text", "")

    def __repr__(self) -> str:
        return f"<XmlElement {self.tag} line {self.line}>"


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


def parse_xml(text: str, file: str | None = None) -> XmlElement:
    parser = expat.ParserCreate()
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    parser.buffer_text = True  # one call per text run, not per line of indentation
    document = XmlElement("", {}, 0)  # holds the root element
    stack: list[XmlElement] = [document]
    push = stack.append
    limit = MAX_DEPTH + 1

    new = object.__new__

    def start(tag: str, attrib: dict[str, str]) -> None:
        element = new(XmlElement)  # XmlElement(tag, attrib, line), without the call
        element.tag = tag
        element.attrib = attrib
        element.line = parser.CurrentLineNumber
        element.children = _NO_CHILDREN
        parent = stack[-1]
        if parent.children:
            parent.children.append(element)
        else:
            parent.children = [element]
        push(element)
        if len(stack) > limit:
            raise _Reject(f"elements are nested deeper than {MAX_DEPTH} levels")

    end = _popper(stack)

    def characters(data: str) -> None:
        element = stack[-1]
        element._text = element.text + data

    def doctype(*_args) -> None:
        raise _Reject("DOCTYPE declarations are not allowed in tree files")

    def entity(*_args) -> None:
        raise _Reject("entity declarations are not allowed in tree files")

    def external(*_args) -> int:
        raise _Reject("external entities are not allowed in tree files")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = characters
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
    if not document.children:
        raise TreeLoadError("the document has no root element", file=file)
    return document.children[0]


def _popper(stack: list[XmlElement]):
    pop = stack.pop

    def end(tag: str) -> None:
        pop()

    return end
