"""Tokenizer of the BehaviorTree.CPP 4 scripting language.

A token is ``(kind, value, position)``: `kind` is ``"num"``, ``"str"``, ``"name"``,
``"bool"``, ``"end"`` or the operator's own text (``":="``, ``"&&"``, ``"("``...);
`position` is the 0-based character offset used in syntax error messages.
"""

from __future__ import annotations

import re

from .._errors import ScriptSyntaxError

Token = tuple[str, object, int]

INT64_MIN = -(2**63)
INT64_MAX = 2**63 - 1

_TOKEN_RE = re.compile(
    r"""
    (?P<ws>\s+)
   |(?P<hex>0[xX][0-9a-fA-F]+)
   |(?P<real>[0-9]+\.[0-9]+(?:[eE][+-]?[0-9]+)?|[0-9]+[eE][+-]?[0-9]+)
   |(?P<int>[0-9]+)
   |(?P<str>'[^']*'|"[^"]*")
   |(?P<name>@?[^\W\d]\w*)
   |(?P<op>:=|\+=|-=|\*=|/=|==|!=|<=|>=|&&|\|\||\.\.|[-+*/&|^~!<>=?:;()])
    """,
    re.VERBOSE,
)

# A number glued to a letter, digit or single dot ("3foo", "65.", "0x") is malformed.
_AFTER_NUMBER_RE = re.compile(r"\w|\.(?!\.)")
_WORD_RE = re.compile(r"[\w.]*")


def tokenize(source: str) -> list[Token]:
    tokens: list[Token] = []
    pos = 0
    end = len(source)
    match = _TOKEN_RE.match
    while pos < end:
        m = match(source, pos)
        if m is None:
            raise _bad_character(source, pos)
        kind = m.lastgroup
        text = m.group()
        if kind == "op":
            tokens.append((text, text, pos))
        elif kind == "name":
            if text == "true" or text == "false":
                tokens.append(("bool", text == "true", pos))
            else:
                tokens.append(("name", text, pos))
        elif kind == "str":
            tokens.append(("str", text[1:-1], pos))
        elif kind != "ws":
            tokens.append(("num", _number(source, m, kind, text, pos), pos))
        pos = m.end()
    tokens.append(("end", None, end))
    return tokens


def _number(source: str, m: re.Match[str], kind: str | None, text: str, pos: int) -> object:
    glued = _AFTER_NUMBER_RE.match(source, m.end())
    if glued is not None:
        word = _WORD_RE.match(source, m.end())
        bad = source[pos : word.end() if word is not None else glued.end()]
        raise ScriptSyntaxError(f"invalid number '{bad}'", source, pos)
    if kind == "real":
        return float(text)
    digits = text[2:] if kind == "hex" else text
    # Length first: Python refuses to convert decimal strings of more than 4300 digits.
    too_long = len(digits.lstrip("0")) > (16 if kind == "hex" else 19)
    if too_long or (int(text, 16) if kind == "hex" else int(text)) > INT64_MAX:
        raise ScriptSyntaxError(
            f"integer literal {_shortened(text)} does not fit in 64 bits (max {INT64_MAX})",
            source,
            pos,
        )
    return int(text, 16) if kind == "hex" else int(text)


def _shortened(text: str) -> str:
    return text if len(text) <= 30 else text[:27] + "..."


def _bad_character(source: str, pos: int) -> ScriptSyntaxError:
    char = source[pos]
    if char in "'\"":
        return ScriptSyntaxError(f"unterminated string: missing closing {char}", source, pos)
    if char == ".":
        return ScriptSyntaxError("unexpected '.' (string concatenation is '..')", source, pos)
    return ScriptSyntaxError(f"unexpected character {char!r}", source, pos)
