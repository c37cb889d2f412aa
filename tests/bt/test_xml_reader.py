"""The two XML readers give the same document: xml.etree's C parser (the fast one, lines
found when asked) and expat with a callback per element (the careful one, which also
reads what the fast one leaves to it: DOCTYPE, namespaces, malformed XML, deep nesting).

The line of every element must be the careful reader's (expat's line of the '<'), on
documents with comments, CDATA, processing instructions, multi-line start tags and
every kind of line ending, since load errors print `file:line`.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from clothbt.bt import BehaviorTreeFactory, ManualClock, TreeLoadError
from clothbt.bt._xml import MAX_DEPTH, XmlDocument, _parse_carefully, parse_document, parse_xml

REPO = Path(__file__).resolve().parents[2]
NEWLINES = st.sampled_from(["\n", "\r\n", "\r", "\n\n", " "])


def described(document: XmlDocument) -> list[tuple]:
    """Every element in document order: tag, attributes (in order), text, tail, line."""
    return [
        (e.tag, list(e.attrib.items()), e.text, e.tail, document.line(e))
        for e in document.root.iter()
    ]


def same_as_careful(text: str) -> XmlDocument:
    fast = parse_document(text, "t.xml")
    careful = _parse_carefully(text, "t.xml")
    assert described(fast) == described(careful)
    return fast


@st.composite
def markup(draw, depth: int = 0) -> str:
    """An element with attributes and children, broken over lines in random places, with
    comments, CDATA, processing instructions and text (with < and > escaped) around."""
    tag = draw(st.sampled_from(["Sequence", "Fallback", "Script", "a", "x-y", "n.1"]))
    nl = draw(NEWLINES)
    attributes = draw(st.dictionaries(
        st.sampled_from(["name", "ID", "code", "_skipIf", "b"]),
        st.sampled_from(["x", "{k}", "a &lt; b &amp;&amp; c &gt; d", "1;2", "", "l1&#10;l2"]),
        max_size=3,
    ))  # fmt: skip
    start = f"<{tag}" + "".join(f"{draw(NEWLINES)}{k}={v!r}" for k, v in attributes.items())
    start = start.replace("'", '"')
    extras = st.sampled_from([
        "", "<!-- a <comment> -->", "<![CDATA[ <not a tag> ]]>", "<?pi some <data>?>",
        "text &lt;", nl,
    ])  # fmt: skip
    children = draw(st.lists(markup(depth + 1), max_size=3)) if depth < 3 else []
    if not children and draw(st.booleans()):
        return f"{start}{draw(NEWLINES)}/>"
    inside = "".join(draw(extras) + child for child in children) + draw(extras)
    return f"{start}>{inside}</{tag}>"


@settings(max_examples=200, deadline=None)
@given(markup(), st.sampled_from(["", '<?xml version="1.0" encoding="UTF-8"?>\n', "\n\n"]))
def test_the_fast_reader_gives_the_careful_readers_elements_and_lines(body, prolog):
    same_as_careful(f"{prolog}<root>\n{body}\n<!-- end -->\n</root>\n")


@pytest.mark.parametrize("path", sorted((REPO / "trees").rglob("*.xml")), ids=lambda p: p.name)
def test_shipped_trees_read_the_same_either_way(path):
    same_as_careful(path.read_text(encoding="utf-8"))


def test_a_document_the_fast_reader_leaves_is_read_the_same():
    # Namespaces: xml.etree would resolve the prefix; the careful reader keeps the names
    # as written (as BT.CPP's tinyxml2 does).
    text = '<root xmlns:g="urn:x" xml:lang="en">\n<g:Node g:port="1"/>\n</root>'
    document = parse_document(text)
    assert [(e.tag, dict(e.attrib)) for e in document.root.iter()] == [
        ("root", {"xmlns:g": "urn:x", "xml:lang": "en"}), ("g:Node", {"g:port": "1"}),
    ]  # fmt: skip
    assert document.line(document.root[0]) == 2


def test_lines_are_found_only_when_asked():
    document = parse_document("<root>\n\n<a>\n<b/></a></root>")
    assert document._lines is None  # the fast reader took it: no line table yet
    a, b = document.root[0], document.root[0][0]
    assert (document.line(document.root), document.line(a), document.line(b)) == (1, 3, 4)


def test_loading_a_valid_tree_looks_up_no_line():
    factory = BehaviorTreeFactory()
    xml = (
        '<root BTCPP_format="4">\n<BehaviorTree ID="Main">\n<Sequence>\n'
        '<Script code="x := 1"/><SetBlackboard value="3" output_key="{y}"/>\n'
        '<Repeat num_cycles="2"><AlwaysSuccess/></Repeat>\n'
        "</Sequence>\n</BehaviorTree>\n</root>"
    )
    tree = factory.create_tree_from_text(xml, clock=ManualClock())
    document = factory._trees["Main"].document
    assert document._lines is None  # building the tree needed no line
    assert [n.config.line for n in tree.nodes] == [3, 4, 4, 5, 5]  # asked: found


def test_a_view_has_children_lines_and_all_its_text():
    view = parse_xml("<root>\n<port name='a'>one <b/> two</port>\n</root>")
    (port,) = view.children
    assert (port.tag, port.attrib, port.line, port.text) == ("port", {"name": "a"}, 2, "one  two")


@pytest.mark.parametrize(
    ("text", "message", "line"),
    [
        ("<root>\n<a>\n</root>", "malformed XML: mismatched tag at column 3", 3),
        ('<!DOCTYPE r>\n<root/>', "DOCTYPE declarations are not allowed in tree files", 1),
        ("<root>\n&nope;</root>", "malformed XML: undefined entity", 2),
        ("<root>" + "<a>" * MAX_DEPTH + "</a>" * MAX_DEPTH + "</root>",
         f"elements are nested deeper than {MAX_DEPTH} levels", 1),
    ],
    ids=["mismatched", "doctype", "entity", "deep"],
)  # fmt: skip
def test_what_the_fast_reader_refuses_gets_the_careful_readers_message(text, message, line):
    with pytest.raises(TreeLoadError) as info:
        parse_document(text, "t.xml")
    assert info.value.message.startswith(message)
    assert (info.value.file, info.value.line) == ("t.xml", line)
    assert info.value.describe().startswith(f"t.xml:{line}: {message}")


def test_nesting_at_the_bound_reads_either_way():
    text = "<root>" + "<a>" * (MAX_DEPTH - 1) + "</a>" * (MAX_DEPTH - 1) + "</root>"
    assert len(described(same_as_careful(text))) == MAX_DEPTH


def outcome(read, text: str) -> tuple:
    try:
        return ("read", described(read(text, "t.xml")))
    except TreeLoadError as exc:
        return ("refused", exc.describe())


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet='<>/="&;!?[]- \n\rabxmlns:DOCTYPEENTITYCDAT', max_size=120))
def test_on_markup_soup_both_readers_read_or_refuse_alike(text):
    for candidate in (text, f"<root>{text}</root>", f"<root a='1'>\n{text}\n<b/></root>"):
        assert outcome(parse_document, candidate) == outcome(_parse_carefully, candidate)
